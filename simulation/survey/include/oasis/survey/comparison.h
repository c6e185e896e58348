// A comparison of strategies over seeds on one scenario (oasis_compare, the Python module's
// run_comparison): every strategy × seed run on a pool of threads, the medians per strategy, and
// the files: DIR/compare.json ({"scenario", "threshold_m_rad", "imagery", "iterations",
// "budget_ms", "evaluator_kernels", "seeds", "strategies": {NAME: {"median": {…}, "runs": […]}}})
// and each run's own files in DIR/<strategy>-seed<K>/ (survey_output.h, picture_data.h).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "oasis/survey/keyframe_imagery.h"
#include "oasis/survey/scenario.h"
#include "oasis/survey/strategy.h"
#include "oasis/survey/survey_result.h"
#include "oasis/survey/survey_simulator.h"

namespace oasis::survey {

struct ComparisonRun {
  Strategy strategy = Strategy::kOpenLoop;
  unsigned seed = 0;
  SurveyResult result;
  std::unique_ptr<SurveySimulator> simulator;  // after its run: the world and the final GP
};

// How compare.json names the synthetic imagery (no KeyframeImagery: the scenario's models).
inline constexpr const char* kSyntheticImageryDescription =
    "synthetic imagery (the scenario's saliency and registration models)";

// The imagery of one run, made for its seed; empty: the scenario's synthetic model.
using ImageryFactory = std::function<std::unique_ptr<KeyframeImagery>(unsigned seed)>;
// Told of each finished run (under a lock, from the thread that ran it): the run, its error (OK
// when it succeeded), how many runs have finished and how many there are.
using ComparisonProgress =
    std::function<void(const ComparisonRun& run, const Status& error, int finished, int total)>;

// Every strategy × seed, the proposed planner's runs first (they take longest, so the threads
// finish together), on `jobs` threads (≥ 1). The runs come back by strategy (in the order given)
// and seed. InvalidArgument for no strategy, no seed or jobs < 1; a failed run's error (an exception
// in a run becomes Internal) names its strategy and seed.
StatusOr<std::vector<ComparisonRun>> RunComparison(const Scenario& scenario, const std::vector<Strategy>& strategies,
                                                   const std::vector<unsigned>& seeds, int jobs,
                                                   const ImageryFactory& imagery = {},
                                                   const ComparisonProgress& progress = {});

// One strategy's medians over its runs: the summary keys, the median relative error of the
// predicted U (NaN without resolved events) and the wall time of one run.
struct StrategyMedians {
  Strategy strategy = Strategy::kOpenLoop;
  SurveySummary median;
  double median_uncertainty_relative_error = 0.0;
  double wall_seconds = 0.0;
};
std::vector<StrategyMedians> ComparisonMedians(const std::vector<ComparisonRun>& runs,
                                               const std::vector<Strategy>& strategies);

// compare.json's text (see above); `imagery` describes the runs' imagery.
std::string ComparisonJson(const Scenario& scenario, const std::string& imagery, const std::vector<unsigned>& seeds,
                           const std::vector<Strategy>& strategies, const std::vector<ComparisonRun>& runs);

// DIR/compare.json and every run's files (created if missing); errors name the file.
Status WriteComparisonFiles(const Scenario& scenario, const std::string& imagery, const std::vector<unsigned>& seeds,
                            const std::vector<Strategy>& strategies, const std::vector<ComparisonRun>& runs,
                            const std::string& directory);

}  // namespace oasis::survey
