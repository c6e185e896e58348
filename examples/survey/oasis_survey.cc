// oasis_survey: one simulated inspection survey with one strategy (METHOD §7–8).
//
//   oasis_survey [--scenario=NAME | --scenario_file=F] [--strategy=proposed] [--seed=1] [--out=DIR]
//                [--imagery=synthetic|rendered [--texture=IMG|generated] [--lighting_change=L]]
//
// Prints the summary; --out writes DIR/summary.json, trajectory.csv, uncertainty.csv and the
// pictures' data (picture_data.h), which `scripts/draw_pictures.py survey DIR` draws. Exit codes:
// 0 ok, 1 bad input, 2 simulation failure. README.md in this folder describes the scenarios.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>
#include <filesystem>

#include "oasis/rendered_survey/imagery_flags.h"
#include "oasis/survey/scenario_choice.h"
#include "oasis/survey/survey_output.h"
#include "oasis/survey/picture_data.h"
#include "oasis/survey/survey_simulator.h"
#include "oasis/support/program.h"

DEFINE_string(scenario, "", "built-in scenario: basin-alternating, basin-band (default), hull-patches, hull-large");
DEFINE_string(scenario_file, "", "a scenario file (docs/scenario_file.md) instead of --scenario");
DEFINE_string(strategy, "proposed", "open-loop, det, pdn or proposed");
DEFINE_uint32(seed, 1, "seed of the simulated noise and of the planner");
DEFINE_string(out, "", "write summary.json, trajectory.csv, uncertainty.csv and pictures here");
DEFINE_bool(progress, true, "print progress to stderr");

namespace {


}  // namespace

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "one simulated survey: oasis_survey --scenario=basin-band --strategy=proposed --out=DIR");
  using namespace oasis::survey;

  auto scenario = ChooseScenario(FLAGS_scenario, FLAGS_scenario_file, "basin-band");
  if (!scenario.ok()) return FailProgram(1, scenario.status());
  const auto strategy = ParseStrategy(FLAGS_strategy);
  if (!strategy.ok()) return FailProgram(1, strategy.status().WithContext("--strategy"));
  const auto imagery = oasis::rendered_survey::ImageryFromFlags(&*scenario);
  if (!imagery.ok()) return FailProgram(1, imagery.status());
  auto simulator = SurveySimulator::Create(*scenario, *strategy, FLAGS_seed, imagery->Make(FLAGS_seed));
  if (!simulator.ok()) return FailProgram(1, simulator.status());

  int last_percent = -1;
  const auto progress = [&](double fraction, int keyframes) {
    const int percent = static_cast<int>(fraction * 100.0);
    if (!FLAGS_progress || percent / 10 == last_percent / 10) return;
    last_percent = percent;
    std::fprintf(stderr, "  %s %s: %3d%% of the tracklines, %d keyframes\n", scenario->name.c_str(),
                 ToString(*strategy), percent, keyframes);
  };
  const auto result = (*simulator)->Run(progress);
  if (!result.ok()) return FailProgram(2, result.status());

  const SurveySummary summary = result->Summarize();
  const PredictionErrors errors = ComputePredictionErrors(*result);
  std::printf("%s, %s, seed %u: path %.1f m, U/U_upper mean %.2f max %.2f final %.2f, %d loop closures, "
              "%d revisits, %zu planning events, %.1f s\n",
              scenario->name.c_str(), ToString(*strategy), FLAGS_seed, summary.path_length_m,
              summary.exploration_mean_uncertainty_fraction, summary.exploration_max_uncertainty_fraction,
              summary.final_uncertainty_fraction, summary.loop_closures, summary.revisits,
              result->planning_events.size(), result->wall_seconds);
  if (errors.events > 0) {
    std::printf("prediction vs outcome over %d events: median relative error U %.3f (bias %+.3f), length %.3f; "
                "%.1f registrations expected, %d made\n",
                errors.events, errors.median_uncertainty_relative_error, errors.median_uncertainty_bias,
                errors.median_length_relative_error, errors.expected_registrations, errors.actual_registrations);
  }
  if (!FLAGS_out.empty()) {
    oasis::Status written = WriteSurveyFiles(*result, FLAGS_out);
    if (written.ok()) written = WritePictureData(*result, (*simulator)->world(), *(*simulator)->final_saliency(), FLAGS_out);
    if (!written.ok()) return FailProgram(2, written);
    std::printf("wrote %s/{summary.json,trajectory.csv,uncertainty.csv} and the pictures' data; draw the pictures "
                "with: python3 scripts/draw_pictures.py survey %s\n", FLAGS_out.c_str(), FLAGS_out.c_str());
  }
  return 0;
}
