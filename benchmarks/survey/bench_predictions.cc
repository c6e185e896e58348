// bench_predictions: do the proposed planner's predictions come true? Runs the proposed strategy
// with a deterministic budget and compares, over the planning events whose look-ahead end was
// reached ("executed"), the predicted U (E[U] over the registrations' outcomes) with the U the
// vehicle then had, and the expected registrations (Σ P_L) with the loop closures made (all, and
// those with keyframes the map had at the event: the planner predicts only those); and,
// over every registration attempt, the predicted P_L (binned) against the observed frequency.
//
//   bench_predictions [--scenario=basin-band | --scenario_file=F] [--seeds=1,2,3]
//                     [--iterations=40] [--budget_ms=0] [--jobs=N] [--imagery=synthetic|rendered]
//                     [--json=OUT]
//
// Prints a line per seed and the pooled figures: the median of |predicted/actual − 1| and of
// predicted/actual − 1 over all executed events, Σ expected and made registrations and their
// ratio, the reliability diagram pooled over the seeds with the largest |observed − predicted|
// among bins of ≥ 20 attempts, the probability that calibrated predictions would leave all of
// those bins within 0.10 (CalibratedChanceWithin: how much of a miss is noise), and the wall time.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "oasis/support/flag_lists.h"
#include "oasis/support/json_writer.h"
#include "oasis/planning/link_calibration.h"
#include "oasis/rendered_survey/imagery_flags.h"
#include "oasis/survey/scenario_choice.h"
#include "oasis/survey/survey_output.h"
#include "oasis/survey/picture_data.h"
#include "oasis/survey/survey_simulator.h"
#include "oasis/support/program.h"

DEFINE_string(scenario, "", "built-in scenario (default basin-band)");
DEFINE_string(scenario_file, "", "a scenario file instead of --scenario");
DEFINE_string(seeds, "1,2,3", "seeds");
DEFINE_int32(iterations, 40, "RRG iterations per planning event (the deterministic budget)");
DEFINE_double(budget_ms, 0.0, "time cap per planning event, ms (0: none, deterministic)");
DEFINE_int32(jobs, 0, "parallel runs (0: one per core)");
DEFINE_string(json, "", "write the figures here (JSON)");

namespace oasis::benchmarks {
namespace {

using survey::SurveyResult;

// The bound issue 13 sets on every reliability bin of >= kReliabilityMinAttempts attempts.
constexpr double kReliabilityTolerance = 0.10;


double Ratio(double a, int b) { return b > 0 ? a / b : std::nan(""); }

void PrintFigures(const std::string& label, const survey::PredictionErrors& f) {
  std::printf("%-10s %6d %10.3f %+10.3f %10.1f %6d %8.2f %6d %8.2f\n", label.c_str(), f.events,
              f.median_uncertainty_relative_error, f.median_uncertainty_bias, f.expected_registrations,
              f.actual_registrations, Ratio(f.expected_registrations, f.actual_registrations),
              f.actual_registrations_to_map, Ratio(f.expected_registrations, f.actual_registrations_to_map));
}

int Main() {
  auto scenario = survey::ChooseScenario(FLAGS_scenario, FLAGS_scenario_file, "basin-band");
  if (!scenario.ok()) return FailProgram(1, scenario.status());
  const auto seeds = ParseSeedList(FLAGS_seeds, "seeds");
  if (!seeds.ok()) return FailProgram(1, seeds.status());
  if (seeds->empty()) return FailProgram(1, InvalidArgumentError("--seeds is empty"));
  scenario->active_slam.iterations = FLAGS_iterations;
  scenario->active_slam.budget_ms = FLAGS_budget_ms;
  if (const Status valid = scenario->Validate(); !valid.ok()) return FailProgram(1, valid);
  const auto imagery = rendered_survey::ImageryFromFlags(&*scenario);
  if (!imagery.ok()) return FailProgram(1, imagery.status());

  const int jobs = FLAGS_jobs > 0 ? FLAGS_jobs : std::max(1u, std::thread::hardware_concurrency());
  rendered_survey::ShareCoresWithParallelRuns(std::min<int>(jobs, static_cast<int>(seeds->size())));
  std::vector<StatusOr<SurveyResult>> results(seeds->size(), InternalError("not run"));
  std::atomic<size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (size_t i = next++; i < seeds->size(); i = next++) {
      auto simulator = survey::SurveySimulator::Create(*scenario, survey::Strategy::kProposed, (*seeds)[i],
                                                       imagery->Make((*seeds)[i]));
      results[i] = simulator.ok() ? (*simulator)->Run() : StatusOr<SurveyResult>(simulator.status());
      std::lock_guard<std::mutex> lock(print);
      std::fprintf(stderr, "  seed %u done%s\n", (*seeds)[i], results[i].ok() ? "" : " (failed)");
    }
  };
  std::fprintf(stderr, "bench_predictions: %s, %s, proposed, %d iterations, budget %g ms, %zu seeds on %d threads\n",
               scenario->name.c_str(), imagery->description.c_str(), FLAGS_iterations, FLAGS_budget_ms,
               seeds->size(), jobs);
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();

  std::vector<const SurveyResult*> runs;
  for (size_t i = 0; i < results.size(); ++i) {
    if (!results[i].ok()) return FailProgram(2, results[i].status().WithContext("seed " + std::to_string((*seeds)[i])));
    runs.push_back(&*results[i]);
  }
  std::printf("%s (%s), proposed, %d iterations per event, budget %g ms\n", scenario->name.c_str(),
              imagery->description.c_str(), FLAGS_iterations, FLAGS_budget_ms);
  std::printf("%-10s %6s %10s %10s %10s %6s %8s %6s %8s\n", "seed", "events", "med|r-1|", "med(r-1)",
              "expected", "made", "exp/made", "to_map", "exp/map");
  double wall = 0.0;
  for (size_t i = 0; i < runs.size(); ++i) {
    PrintFigures("seed " + std::to_string((*seeds)[i]), survey::ComputePredictionErrors(*runs[i]));
    wall += runs[i]->wall_seconds;
  }
  const survey::PredictionErrors pooled = survey::ComputePredictionErrors(runs);
  PrintFigures("all", pooled);
  std::printf("(r = predicted/actual U at the end of each executed event's look-ahead; to_map: the loop "
              "closures made with keyframes the map had at the event, which the planner predicts)\n");

  // The reliability diagram pooled over the seeds.
  std::vector<ProbabilityBins::Bin> bins = runs.front()->link_reliability;
  for (size_t i = 1; i < runs.size(); ++i) {
    for (size_t k = 0; k < bins.size() && k < runs[i]->link_reliability.size(); ++k) {
      bins[k] += runs[i]->link_reliability[k];
    }
  }
  // z: the gap in standard errors of the observed frequency, were the predictions calibrated
  // (sqrt(p (1 − p)/n) at the bin's mean prediction p): how much of a gap is noise.
  std::printf("\nreliability (all attempts, all seeds)\n%-12s %9s %10s %9s %8s %6s\n", "P_L bin", "attempts",
              "predicted", "observed", "|o-p|", "z");
  double worst = 0.0;
  int counted = 0, beyond_two = 0;
  for (const ProbabilityBins::Bin& bin : bins) {
    if (bin.predictions == 0) continue;
    const double p = bin.mean_predicted();
    const double gap = std::abs(bin.observed() - p);
    const double z = gap / std::sqrt(std::max(p * (1.0 - p), 1e-12) / bin.predictions);
    const bool enough = bin.predictions >= survey::kReliabilityMinAttempts;
    if (enough) {
      worst = std::max(worst, gap);
      ++counted;
      beyond_two += z > 2.0;
    }
    std::printf("[%.1f, %.1f)  %9d %10.3f %9.3f %8.3f %6.1f%s\n", bin.low, bin.high, bin.predictions, p,
                bin.observed(), gap, z, enough ? "" : "  (few)");
  }
  std::printf("largest |observed - predicted| over bins with >= %d attempts: %.3f; %d of those %d bins "
              "are more than 2 standard errors off\n",
              survey::kReliabilityMinAttempts, worst, beyond_two, counted);
  // How demanding "every such bin within 0.10" is for bins of these sizes.
  const double calibrated_chance =
      CalibratedChanceWithin(bins, survey::kReliabilityMinAttempts, kReliabilityTolerance);
  std::printf("calibrated predictions would leave every one of those bins within %.2f with probability %.2f\n",
              kReliabilityTolerance, calibrated_chance);
  std::printf("wall time: %.1f s summed over the runs\n", wall);

  if (!FLAGS_json.empty()) {
    JsonWriter json;
    json.BeginObject().Key("scenario").String(scenario->name).Key("imagery").String(imagery->description);
    json.Key("iterations").Int(FLAGS_iterations).Key("budget_ms").Double(FLAGS_budget_ms);
    json.Key("events").Int(pooled.events);
    json.Key("median_uncertainty_relative_error").Double(pooled.median_uncertainty_relative_error);
    json.Key("median_uncertainty_bias").Double(pooled.median_uncertainty_bias);
    json.Key("expected_registrations").Double(pooled.expected_registrations);
    json.Key("actual_registrations").Int(pooled.actual_registrations);
    json.Key("actual_registrations_to_map").Int(pooled.actual_registrations_to_map);
    json.Key("largest_reliability_gap").Double(worst);
    json.Key("reliability_bins_counted").Int(counted);
    json.Key("reliability_bins_beyond_two_standard_errors").Int(beyond_two);
    json.Key("calibrated_chance_within_tolerance").Double(calibrated_chance);
    json.Key("wall_seconds").Double(wall);
    json.EndObject();
    const Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) return FailProgram(1, written);
  }
  return 0;
}

}  // namespace
}  // namespace oasis::benchmarks

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "bench_predictions [--scenario=basin-band] [--seeds=1,2,3] [--iterations=40]");
  return oasis::benchmarks::Main();
}
