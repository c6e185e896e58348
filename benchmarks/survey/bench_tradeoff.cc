// bench_tradeoff: the honest comparison of the strategies. Each strategy's own knob is swept (the
// proposed planner's α, PDN's trigger, DET's retrace period; open-loop is one point), every point
// is the median over paired seeds under a deterministic iteration budget, and the CPU time of
// every point is reported beside it.
//
//   bench_tradeoff (--scenario=NAME | --scenario_file=F) [--seeds=1,2,3] [--alphas=0.5,0.75,0.9,1]
//                  [--pdn_triggers=0.8,1,1.2] [--det_every=1,2] [--iterations=40] [--budget_ms=0]
//                  [--jobs=N] [--imagery=synthetic|rendered] [--shard=K/N] --out=DIR [--json=OUT]
//   bench_tradeoff --merge DIR... [--out=DIR] [--json=OUT]
//
// Each strategy also runs the scenario's own setting (its "default" point) whether or not the
// lists hold it. Prints the table of points and how the proposed front compares with PDN's and
// DET's defaults; writes the JSON (--json, else DIR/tradeoff.json), which
// `scripts/draw_pictures.py tradeoff FILE` draws, and DIR/runs-K-of-N.csv, the runs themselves. With --shard=K/N only every N-th run is made (those
// with index K−1 modulo N) and only the run file is written; --merge joins the run files of all
// N shards (found in the DIRs given) into the report the unsharded sweep makes: equal to it but
// for the measured CPU seconds (tests/benchmarks/bench_tradeoff_test.cc). docs/tradeoff.md shows
// the shards as a Slurm job array. Exit codes: 0 ok, 1 bad input, 2 a run failed.
#include <gflags/gflags.h>
#include <glog/logging.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "oasis/base/atomic_file.h"
#include "oasis/support/flag_lists.h"
#include "oasis/rendered_survey/imagery_flags.h"
#include "oasis/survey/scenario_choice.h"
#include "oasis/survey/survey_simulator.h"
#include "oasis/support/program.h"
#include "tradeoff_report.h"
#include "tradeoff_sweep.h"

DEFINE_string(scenario, "", "built-in scenario (default basin-band)");
DEFINE_string(scenario_file, "", "a scenario file instead of --scenario");
DEFINE_string(seeds, "1,2,3", "paired seeds: every point runs on each");
DEFINE_string(alphas, "0.5,0.75,0.9,1", "the proposed planner's alpha values");
DEFINE_string(pdn_triggers, "0.8,1,1.2", "PDN's trigger, fractions of U_upper");
DEFINE_string(det_every, "1,2", "DET's retrace periods (every k-th trackline)");
DEFINE_int32(iterations, 40, "RRG iterations per planning event (the deterministic budget)");
DEFINE_double(budget_ms, 0.0, "time cap per planning event, ms (0: none, deterministic)");
DEFINE_int32(jobs, 0, "runs in parallel (0: one per core)");
DEFINE_string(shard, "1/1", "K/N: make only the runs with index K-1 modulo N");
DEFINE_bool(merge, false, "join the run files of the directories given after the flags");
DEFINE_string(out, "", "directory for the run file and (without --json) tradeoff.json");
DEFINE_string(json, "", "write the report's JSON here (default DIR/tradeoff.json)");

namespace oasis::benchmarks {
namespace {

namespace fs = std::filesystem;


double ThreadCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

std::string RunFileName(const Shard& shard) {
  return "runs-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv";
}

// The table and the JSON of a whole sweep.
int Report(const SweepHeader& header, const std::vector<TradeoffRun>& runs, const std::string& out) {
  const auto points = SummarizePoints(header, runs);
  if (!points.ok()) return FailProgram(1, points.status());
  std::printf("%s: %zu points x %zu seeds, %d iterations per event, budget %g ms, %s\n", header.scenario.c_str(),
              points->size(), header.seeds.size(), header.iterations, header.budget_ms, header.imagery.c_str());
  std::printf("%s", TradeoffTable(*points).c_str());
  const std::string json_path = FLAGS_json.empty() ? (fs::path(out) / "tradeoff.json").string() : FLAGS_json;
  if (const Status written = WriteFileAtomically(json_path, TradeoffJson(header, *points)); !written.ok()) {
    return FailProgram(1, written);
  }
  std::printf("wrote %s; draw the fronts with: python3 scripts/draw_pictures.py tradeoff %s\n", json_path.c_str(),
              json_path.c_str());
  return 0;
}

int Merge(int argc, char** argv) {
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::error_code error;
    if (!fs::is_directory(argv[i], error)) {
      return FailProgram(1, InvalidArgumentError(std::string("--merge: '") + argv[i] + "' is not a directory"));
    }
    for (const fs::directory_entry& entry : fs::directory_iterator(argv[i], error)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("runs-", 0) == 0 && entry.path().extension() == ".csv") files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  SweepHeader header;
  std::vector<TradeoffRun> runs;
  if (const Status merged = MergeRunFiles(files, &header, &runs); !merged.ok()) return FailProgram(1, merged);
  const std::string out = FLAGS_out.empty() ? argv[1] : FLAGS_out;
  std::error_code error;
  fs::create_directories(out, error);
  std::printf("merged %zu run files, %zu runs\n", files.size(), runs.size());
  return Report(header, runs, out);
}

int Main(int argc, char** argv) {
  if (FLAGS_merge) {
    if (argc < 2) return FailProgram(1, InvalidArgumentError("--merge: give the shards' directories after the flags"));
    return Merge(argc, argv);
  }
  if (argc > 1) return FailProgram(1, InvalidArgumentError(std::string("unexpected argument '") + argv[1] + "'"));
  if (FLAGS_out.empty()) return FailProgram(1, InvalidArgumentError("--out=DIR is required"));
  auto scenario = survey::ChooseScenario(FLAGS_scenario, FLAGS_scenario_file, "basin-band");
  if (!scenario.ok()) return FailProgram(1, scenario.status());
  const auto seeds = ParseSeedList(FLAGS_seeds, "seeds");
  if (!seeds.ok()) return FailProgram(1, seeds.status());
  if (seeds->empty()) return FailProgram(1, InvalidArgumentError("--seeds is empty"));
  SweepLists lists;
  const auto alphas = ParseNumberListFlag(FLAGS_alphas, "alphas");
  if (!alphas.ok()) return FailProgram(1, alphas.status());
  lists.alphas = *alphas;
  const auto triggers = ParseNumberListFlag(FLAGS_pdn_triggers, "pdn_triggers");
  if (!triggers.ok()) return FailProgram(1, triggers.status());
  lists.pdn_triggers = *triggers;
  const auto periods = ParseNumberListFlag(FLAGS_det_every, "det_every");
  if (!periods.ok()) return FailProgram(1, periods.status());
  for (double period : *periods) {
    if (period != static_cast<int>(period)) {
      return FailProgram(1, InvalidArgumentError("--det_every: " + std::to_string(period) + " is not an integer"));
    }
    lists.det_every.push_back(static_cast<int>(period));
  }
  const auto shard = ParseShard(FLAGS_shard);
  if (!shard.ok()) return FailProgram(1, shard.status());
  scenario->active_slam.iterations = FLAGS_iterations;
  scenario->active_slam.budget_ms = FLAGS_budget_ms;
  if (const Status valid = scenario->Validate(); !valid.ok()) return FailProgram(1, valid);
  const auto imagery = rendered_survey::ImageryFromFlags(&*scenario);
  if (!imagery.ok()) return FailProgram(1, imagery.status());
  const auto points = SweepPoints(*scenario, lists);
  if (!points.ok()) return FailProgram(1, points.status());
  std::error_code error;
  fs::create_directories(FLAGS_out, error);
  if (error) return FailProgram(1, InvalidArgumentError("--out: cannot create '" + FLAGS_out + "': " + error.message()));

  SweepHeader header;
  header.scenario = scenario->name;
  header.threshold_m_rad = scenario->uncertainty_threshold;
  header.iterations = FLAGS_iterations;
  header.budget_ms = FLAGS_budget_ms;
  header.imagery = imagery->description;
  header.seeds = *seeds;
  header.total_runs = static_cast<int>(points->size() * seeds->size());
  header.shard = *shard;
  std::vector<int> mine;
  for (int i = 0; i < header.total_runs; ++i) {
    if (shard->Holds(i)) mine.push_back(i);
  }

  const int jobs = FLAGS_jobs > 0 ? FLAGS_jobs : std::max(1u, std::thread::hardware_concurrency());
  rendered_survey::ShareCoresWithParallelRuns(std::min<int>(jobs, static_cast<int>(mine.size())));
  std::fprintf(stderr, "bench_tradeoff: %s, %zu points x %zu seeds = %d runs, shard %d/%d makes %zu on %d threads\n",
               scenario->name.c_str(), points->size(), seeds->size(), header.total_runs, shard->index, shard->count,
               mine.size(), jobs);
  std::vector<TradeoffRun> runs(mine.size());
  std::vector<Status> failures(mine.size(), Status::Ok());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex print;
  const auto start = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (size_t k = next++; k < mine.size(); k = next++) {
      const int index = mine[k];
      const int p = index / static_cast<int>(seeds->size());
      const unsigned seed = (*seeds)[index % seeds->size()];
      const TradeoffPoint& point = (*points)[p];
      const double cpu_start = ThreadCpuSeconds();
      auto simulator = survey::SurveySimulator::Create(point.scenario, point.strategy, seed, imagery->Make(seed));
      StatusOr<survey::SurveyResult> result = simulator.ok() ? (*simulator)->Run()
                                                            : StatusOr<survey::SurveyResult>(simulator.status());
      TradeoffRun& run = runs[k];
      run.index = index;
      run.point = p;
      run.strategy = survey::ToString(point.strategy);
      run.setting = point.setting;
      run.is_default = point.is_default;
      run.seed = seed;
      run.cpu_seconds = ThreadCpuSeconds() - cpu_start;
      if (result.ok()) {
        const survey::SurveySummary s = result->Summarize();
        run.path_length_m = s.path_length_m;
        run.exploration_mean_uncertainty_fraction = s.exploration_mean_uncertainty_fraction;
        run.exploration_max_uncertainty_fraction = s.exploration_max_uncertainty_fraction;
        run.final_uncertainty_fraction = s.final_uncertainty_fraction;
        run.final_rmse_m = s.final_rmse_m;
      } else {
        failures[k] = result.status().WithContext(run.strategy + " " + run.setting + " seed " + std::to_string(seed));
      }
      std::lock_guard<std::mutex> lock(print);
      std::fprintf(stderr, "  [%d/%zu] %s %s seed %u: %s (%.1f s CPU)\n", ++done, mine.size(), run.strategy.c_str(),
                   run.setting.c_str(), seed, result.ok() ? "done" : "FAILED", run.cpu_seconds);
    }
  };
  std::vector<std::thread> threads;
  for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const Status& failure : failures) {
    if (!failure.ok()) return FailProgram(2, failure);
  }
  double cpu = 0.0;
  for (const TradeoffRun& run : runs) cpu += run.cpu_seconds;
  const std::string run_file = (fs::path(FLAGS_out) / RunFileName(*shard)).string();
  if (const Status written = WriteFileAtomically(run_file, RunFileText(header, runs)); !written.ok()) {
    return FailProgram(1, written);
  }
  std::printf("shard %d/%d: %zu runs, %.1f s CPU, %.1f s wall on %d threads; wrote %s\n", shard->index, shard->count,
              runs.size(), cpu, wall, jobs, run_file.c_str());
  if (shard->count > 1) {
    std::printf("merge the %d shards' directories with: bench_tradeoff --merge DIR...\n", shard->count);
    return 0;
  }
  return Report(header, runs, FLAGS_out);
}

}  // namespace
}  // namespace oasis::benchmarks

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv,
      "bench_tradeoff --scenario=NAME --out=DIR [--seeds=1,2,3] [--alphas=...] [--pdn_triggers=...] "
      "[--det_every=...] [--shard=K/N]\n  bench_tradeoff --merge DIR...");
  return oasis::benchmarks::Main(argc, argv);
}
