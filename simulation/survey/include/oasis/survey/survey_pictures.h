// The pictures of a simulated survey (PNG, in chart coordinates u along-track, v across):
//   trajectory_top.png    true and final estimated trajectories over the true saliency map, with
//                         the loop-closure links
//   trajectory_time.png   cross-track position against time (revisits show as excursions), links
//   uncertainty.png       U/U_upper against path length, exploring and revisiting, the threshold
//   saliency.png          the GP's predicted saliency map beside the true one
//   link_reliability.png  (proposed strategy) the reliability diagram: per bin of predicted P_L,
//                         the observed frequency of loop closures against the mean prediction
// and, for oasis_compare, the uncertainty curves of several runs in one figure.
#pragma once

#include <string>
#include <vector>

#include "oasis/planning/saliency_gp.h"
#include "oasis/survey/survey_result.h"
#include "oasis/survey/world.h"

namespace oasis::survey {

// Bins of the reliability diagram with fewer attempts than this are drawn apart (too few to
// judge calibration by).
inline constexpr int kReliabilityMinAttempts = 20;

// Writes the four pictures into `directory` (which must exist); errors name the file.
Status WriteSurveyPictures(const SurveyResult& result, const World& world, const SaliencyGp& saliency,
                           const std::string& directory);

// U/U_upper against path length, one curve per run (labelled by its strategy), in one PNG.
Status WriteUncertaintyComparison(const std::vector<const SurveyResult*>& runs, const std::string& title,
                                  const std::string& path);

}  // namespace oasis::survey
