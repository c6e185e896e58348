// oasis_compare: every strategy (or --strategies) over several seeds on one scenario (METHOD §7–8).
//
//   oasis_compare [--scenario=NAME | --scenario_file=F] [--seeds=1,2,3] [--out=DIR] [--jobs=N]
//                 [--imagery=synthetic|rendered [--texture=IMG|generated] [--lighting_change=L]]
//
// Prints a table of medians (path length, mean and max U/U_upper while exploring, final U/U_upper,
// loop closures, revisits) and writes DIR/compare.json ({"strategies": {NAME: {"median": {…},
// "runs": […]}}}) and each run's own files in DIR/<strategy>-seed<K>/ (as oasis_survey --out);
// `scripts/draw_pictures.py compare DIR` draws every run's pictures and the first seed's
// uncertainty curves of every strategy in one (DIR/uncertainty_comparison.png). Runs go on
// --jobs threads. With --imagery=rendered every run takes its saliency and registrations from
// rendered images (imagery_flags.h); DIR/texture.png is then the surface they are rendered from,
// and a second table gives the image costs and the loop closures' errors against the truth.
// Exit codes: 0 ok, 1 bad input, 2 simulation failure.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "oasis/support/flag_lists.h"
#include "oasis/planning/reduced_path_evaluator.h"
#include "oasis/rendered_survey/imagery_flags.h"
#include "oasis/survey/comparison.h"
#include "oasis/survey/scenario_choice.h"
#include "oasis/survey/survey_output.h"
#include "oasis/survey/survey_simulator.h"
#include "oasis/support/program.h"

DEFINE_string(scenario, "", "built-in scenario: basin-alternating, basin-band (default), hull-patches, hull-large");
DEFINE_string(scenario_file, "", "a scenario file (docs/scenario_file.md) instead of --scenario");
DEFINE_string(seeds, "1,2,3", "comma-separated seeds");
DEFINE_string(strategies, "open-loop,det,pdn,proposed", "comma-separated strategies to run");
DEFINE_string(out, "", "write compare.json and every run's files (with the pictures' data) here");
DEFINE_int32(jobs, 0, "runs in parallel (0: one per core)");
DEFINE_int32(iterations, -1, "RRG iterations per planning event at most (default: the scenario's)");
DEFINE_double(budget_ms, -1.0,
              "time cap per planning event, ms (default: the scenario's; 0: none, so the "
              "iterations alone bound an event and the comparison is the same on every machine "
              "that runs the same build of the evaluator's kernels)");

namespace {

using namespace oasis::survey;

// Rendered imagery: what the images cost and how good the loop closures were, per strategy.
void PrintImageryCosts(const std::vector<ComparisonRun>& runs, const std::vector<Strategy>& strategies) {
  std::printf("\nrendered imagery, all seeds: %-10s %8s %12s %10s %12s %12s %12s %8s\n", "strategy", "images",
              "ms/image", "register", "ms/register", "bearing err", "rot. err", "off>3/1");
  for (Strategy strategy : strategies) {
    ImageryTimings total;
    std::vector<double> bearing, rotation;
    int false_matches = 0;
    for (const ComparisonRun& run : runs) {
      if (run.strategy != strategy) continue;
      total += run.result.imagery_timings;
      const SurveySummary s = run.result.Summarize();
      bearing.push_back(s.median_bearing_error);
      rotation.push_back(s.median_rotation_error);
      false_matches += s.false_loop_closures;
    }
    std::printf("%28s %-10s %8d %12.2f %10d %12.2f %10.3f deg %8.3f deg %6d\n", "", ToString(strategy), total.images,
                1e3 * total.capture_seconds / std::max(total.images, 1), total.registrations,
                1e3 * total.registration_seconds / std::max(total.registrations, 1),
                Median(bearing) * 180.0 / M_PI, Median(rotation) * 180.0 / M_PI, false_matches);
  }
  std::printf("(ms/image: rendering, saliency and features; errors: medians over the runs of each run's median "
              "loop-closure error against the truth; off>3/1: closures whose bearing is off by > 3 deg or rotation by > 1 deg)\n");
}

}  // namespace

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "all strategies over seeds: oasis_compare --scenario=basin-band --seeds=1,2,3 --out=DIR");

  auto scenario = ChooseScenario(FLAGS_scenario, FLAGS_scenario_file, "basin-band");
  if (!scenario.ok()) return FailProgram(1, scenario.status());
  if (FLAGS_iterations >= 0) scenario->active_slam.iterations = FLAGS_iterations;
  if (FLAGS_budget_ms >= 0.0) scenario->active_slam.budget_ms = FLAGS_budget_ms;
  if (auto valid = scenario->Validate(); !valid.ok()) return FailProgram(1, valid);
  std::vector<Strategy> strategies;
  for (const std::string& name : oasis::SplitCommaList(FLAGS_strategies)) {
    const auto strategy = ParseStrategy(name);
    if (!strategy.ok()) return FailProgram(1, strategy.status().WithContext("--strategies"));
    strategies.push_back(*strategy);
  }
  const auto parsed_seeds = oasis::ParseSeedList(FLAGS_seeds, "seeds");
  if (!parsed_seeds.ok()) return FailProgram(1, parsed_seeds.status());
  const std::vector<unsigned>& seeds = *parsed_seeds;
  if (strategies.empty() || seeds.empty()) {
    return FailProgram(1, oasis::InvalidArgumentError("--strategies and --seeds must name at least one each"));
  }

  const auto imagery = oasis::rendered_survey::ImageryFromFlags(&*scenario);
  if (!imagery.ok()) return FailProgram(1, imagery.status());

  const int jobs = FLAGS_jobs > 0 ? FLAGS_jobs : std::max(1u, std::thread::hardware_concurrency());
  const int total_runs = static_cast<int>(strategies.size() * seeds.size());
  oasis::rendered_survey::ShareCoresWithParallelRuns(std::min(jobs, total_runs));
  std::fprintf(stderr, "oasis_compare: %s, %s, %d runs on %d threads\n", scenario->name.c_str(),
               imagery->description.c_str(), total_runs, jobs);
  const auto runs_or = RunComparison(
      *scenario, strategies, seeds, jobs, [&](unsigned seed) { return imagery->Make(seed); },
      [](const ComparisonRun& run, const oasis::Status& error, int finished, int total) {
        if (!error.ok()) {
          std::fprintf(stderr, "  [%d/%d] %s seed %u: failed\n", finished, total, ToString(run.strategy), run.seed);
          return;
        }
        const SurveySummary s = run.result.Summarize();
        std::fprintf(stderr, "  [%d/%d] %s seed %u: path %.1f m, mean U/U_upper %.2f, %.1f s\n", finished, total,
                     ToString(run.strategy), run.seed, s.path_length_m, s.exploration_mean_uncertainty_fraction,
                     run.result.wall_seconds);
      });
  if (!runs_or.ok()) return FailProgram(2, runs_or.status());
  const std::vector<ComparisonRun>& runs = *runs_or;

  const std::string cap = scenario->active_slam.budget_ms > 0.0
                              ? "capped at " + std::to_string(std::lround(scenario->active_slam.budget_ms)) + " ms"
                              : "no time cap";
  std::printf("\n%s (U_upper = %.3g m-rad), medians over seeds %s; planning events: at most %d "
              "iterations, %s (evaluator kernels: %s)\n",
              scenario->name.c_str(), scenario->uncertainty_threshold, FLAGS_seeds.c_str(), scenario->active_slam.iterations,
              cap.c_str(), oasis::ReducedPathEvaluator::KernelName());
  std::printf("%-10s %10s %10s %10s %10s %8s %8s %12s %8s\n", "strategy", "path (m)", "mean U/Uu",
              "max U/Uu", "final U/Uu", "loops", "revisits", "pred. U err", "wall s");
  for (const StrategyMedians& row : ComparisonMedians(runs, strategies)) {
    const SurveySummary& median = row.median;
    const double prediction = row.median_uncertainty_relative_error;  // NaN without resolved events
    std::printf("%-10s %10.1f %10.2f %10.2f %10.2f %8d %8d %12s %8.1f\n", ToString(row.strategy),
                median.path_length_m, median.exploration_mean_uncertainty_fraction,
                median.exploration_max_uncertainty_fraction, median.final_uncertainty_fraction,
                median.loop_closures, median.revisits,
                std::isfinite(prediction) ? std::to_string(prediction).substr(0, 5).c_str() : "-", row.wall_seconds);
  }
  if (imagery->renderer != nullptr) PrintImageryCosts(runs, strategies);

  if (!FLAGS_out.empty()) {
    oasis::Status written = WriteComparisonFiles(*scenario, imagery->description, seeds, strategies, runs, FLAGS_out);
    if (written.ok() && imagery->renderer != nullptr) {
      written = oasis::rendered_survey::WriteTexturePicture(
          *imagery->renderer, (std::filesystem::path(FLAGS_out) / "texture.png").string());
    }
    if (!written.ok()) return FailProgram(2, written);
    std::printf("\nwrote %s/compare.json and each run's files in %s/<strategy>-seed<K>/; draw the pictures with: "
                "python3 scripts/draw_pictures.py compare %s\n",
                FLAGS_out.c_str(), FLAGS_out.c_str(), FLAGS_out.c_str());
  }
  return 0;
}
