// SurveySimulator: one simulated inspection survey (METHOD §1, §7, §8). A vehicle follows the
// nominal policy (boustrophedon tracklines) and the revisits its strategy decides on, stepping one
// keyframe (Δd) at a time. Each step:
//   1. the vehicle is commanded toward the next point of its route, as its SLAM estimate sees it;
//      it really moves by that command perturbed by odometry noise in all six degrees of freedom
//      (depth, roll and pitch are then held by their sensors; x, y and heading drift);
//   2. depth, roll and pitch are measured around the truth; the keyframe image's local saliency
//      is the true map's value plus noise;
//   3. SLAM (SlamSession) adds the keyframe, proposes registrations with overlapping past
//      keyframes by its estimate; each succeeds with the world's true probability (and only if the
//      images really overlap), and a success adds a 5-DOF measurement from the true poses plus
//      noise; the graph is re-optimized after a success;
//   4. the keyframe's uncertainty U is recovered from the snapshot.
// With a KeyframeImagery (rendered images), step 2's saliency is the image's S_L and step 3's
// outcome and measurement are those of the two images' registration.
// Strategies decide at keyframes while exploring:
//   open-loop  never revisits;
//   det        at the end of every det_every-th trackline, goes back along it to its start and
//              returns along it;
//   pdn        at every exploring keyframe where U > U_upper (and at least plan_every metres of
//              exploration after its last revisit), goes straight to the best PDN target
//              (pdn_planner.h), if any, and straight back;
//   proposed   at every trackline end and every plan_every metres, hands the snapshot to the
//              active SLAM plugin through a PluginHost (as an embedding robot does) and asks it to
//              Plan; follows its revisit path when it chooses one.
// The registration outcomes teach the plugin's (and PDN's) link model; nobody reads the world's
// true model. The same scenario, strategy and seed give the same survey when the planner's time
// cap does not bind (scenario.budget_ms = 0 makes that certain).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "oasis/planning/saliency_gp.h"
#include "oasis/survey/keyframe_imagery.h"
#include "oasis/survey/scenario.h"
#include "oasis/survey/slam_session.h"
#include "oasis/survey/strategy.h"
#include "oasis/survey/survey_result.h"
#include "oasis/survey/world.h"

namespace oasis::survey {

// Called after each keyframe: the fraction of the nominal policy done and the keyframe count.
using ProgressCallback = std::function<void(double fraction_done, int keyframes)>;

class SurveySimulator {
 public:
  // InvalidArgument when the scenario is invalid (Scenario::Validate's message). With `imagery`
  // the keyframes' saliency and registrations come from its images (step 2 and 3 above use no
  // model or noise of the scenario's); without it, from the synthetic model.
  static StatusOr<std::unique_ptr<SurveySimulator>> Create(
      const Scenario& scenario, Strategy strategy, unsigned seed,
      std::unique_ptr<KeyframeImagery> imagery = nullptr);
  ~SurveySimulator();

  // Runs the whole survey (once). Errors of the backend or the planner end it (they name the
  // keyframe); nothing partial is returned.
  StatusOr<SurveyResult> Run(const ProgressCallback& progress = {});

  const World& world() const;
  // A saliency GP fitted to the final map's keyframes (after Run), for pictures.
  std::shared_ptr<const SaliencyGp> final_saliency() const;

 private:
  class Impl;
  explicit SurveySimulator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace oasis::survey
