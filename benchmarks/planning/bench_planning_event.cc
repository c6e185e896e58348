// bench_planning_event: the proposed strategy's planning events over one simulated survey, as the
// paper's Table 3 — candidates propagated and processed, total time, time to the best path, the
// action and the predicted uncertainty — with the time budget as a flag.
//
//   bench_planning_event [--scenario=basin-band | --scenario_file=F] [--budget_ms=1000]
//                        [--iterations=N] [--warm_start=0|1] [--seed=1] [--json=OUT]
//
// The survey is the one oasis_survey --strategy=proposed runs (examples/survey), so the events
// are real: the snapshot, GP and link model of that moment of the mission. Time to best is when
// the selected revisit was found (an event that keeps exploring has none). Pin
// OPENBLAS_NUM_THREADS=1 (CHOLMOD calls BLAS); scripts/bench_planning does.
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <cstdio>
#include <string>
#include <vector>

#include "oasis/support/json_writer.h"
#include "oasis/survey/scenario_choice.h"
#include "oasis/survey/survey_output.h"
#include "oasis/survey/survey_simulator.h"
#include "oasis/support/program.h"

DEFINE_string(scenario, "", "built-in scenario (default basin-band)");
DEFINE_string(scenario_file, "", "a scenario file instead of --scenario");
DEFINE_double(budget_ms, -1.0, "time budget per planning event, ms (default: the scenario's; 0: none)");
DEFINE_int32(iterations, -1, "RRG iterations per event at most (default: the scenario's)");
DEFINE_int32(warm_start, -1, "1: each event samples the previous event's best revisit first, 0: "
             "not (default: the scenario's)");
DEFINE_uint32(seed, 1, "seed of the survey and of the planner");
DEFINE_int32(busy_threads, 0, "threads kept spinning during the survey (loads the other cores)");
DEFINE_string(json, "", "write the events and the medians here (JSON)");

namespace oasis::benchmarks {
namespace {

using survey::PlanningEventRecord;


int Main() {
  auto scenario = survey::ChooseScenario(FLAGS_scenario, FLAGS_scenario_file, "basin-band");
  if (!scenario.ok()) return FailProgram(1, scenario.status());
  if (FLAGS_budget_ms >= 0.0) scenario->active_slam.budget_ms = FLAGS_budget_ms;
  if (FLAGS_iterations >= 0) scenario->active_slam.iterations = FLAGS_iterations;
  if (FLAGS_warm_start >= 0) scenario->active_slam.warm_start = FLAGS_warm_start == 1;
  auto simulator = survey::SurveySimulator::Create(*scenario, survey::Strategy::kProposed, FLAGS_seed);
  if (!simulator.ok()) return FailProgram(1, simulator.status());
  std::fprintf(stderr, "%s, seed %u: budget %.0f ms, at most %d iterations per event\n",
               scenario->name.c_str(), FLAGS_seed, scenario->active_slam.budget_ms, scenario->active_slam.iterations);
  std::atomic<bool> done{false};
  std::vector<std::thread> busy;
  for (int t = 0; t < FLAGS_busy_threads; ++t) {
    busy.emplace_back([&done] {
      volatile double sink = 0.0;
      while (!done.load(std::memory_order_relaxed)) sink = sink + 1.0;
    });
  }
  int last_decile = -1;
  const auto result = (*simulator)->Run([&](double fraction, int keyframes) {
    const int decile = static_cast<int>(fraction * 10.0);
    if (decile == last_decile) return;
    last_decile = decile;
    std::fprintf(stderr, "  %3d%% of the tracklines, %d keyframes\n", 10 * decile, keyframes);
  });
  done = true;
  for (std::thread& thread : busy) thread.join();
  if (!result.ok()) return FailProgram(2, result.status());

  const std::vector<PlanningEventRecord>& events = result->planning_events;
  std::printf("%5s %8s %8s %11s %10s %6s %8s %8s %9s %8s %12s %12s\n", "event", "keyframe",
              "path_m", "propagated", "processed", "iters", "total_s", "best_s", "best_iter",
              "action", "predicted_U", "actual_U");
  std::vector<double> total, to_best, iterations_to_best, rates, overruns, iteration_seconds;
  int timed_out = 0;
  for (size_t e = 0; e < events.size(); ++e) {
    const PlanningEventRecord& event = events[e];
    const bool revisit = event.action == "revisit";
    char to_best_text[32] = "-";
    char iteration_text[32] = "-";
    if (revisit) {
      std::snprintf(to_best_text, sizeof(to_best_text), "%.3f", event.seconds_to_best);
      std::snprintf(iteration_text, sizeof(iteration_text), "%d", event.iterations_to_best);
    }
    std::printf("%5zu %8lld %8.1f %11ld %10ld %6d %8.3f %8s %9s %8s %12.4e %12.4e\n", e + 1,
                static_cast<long long>(event.keyframe), event.path_length,
                event.candidates_propagated, event.candidates_processed, event.iterations,
                event.total_seconds, to_best_text, iteration_text, event.action.c_str(),
                event.predicted_uncertainty, event.actual_uncertainty);
    total.push_back(event.total_seconds);
    if (revisit) {
      to_best.push_back(event.seconds_to_best);
      iterations_to_best.push_back(event.iterations_to_best);
    }
    if (event.total_seconds > 0.0) rates.push_back(event.candidates_propagated / event.total_seconds);
    timed_out += event.timed_out ? 1 : 0;
    if (event.timed_out) overruns.push_back(event.total_seconds - 1e-3 * scenario->active_slam.budget_ms);
    if (event.iterations > 0) iteration_seconds.push_back(event.total_seconds / event.iterations);
  }
  const double median_total = survey::Median(total);
  const double median_to_best = survey::Median(to_best);
  const double median_iterations_to_best = survey::Median(iterations_to_best);
  const double median_rate = survey::Median(rates);
  std::printf("%zu events (%d ended by the time budget, %zu revisits): median total %.3f s, "
              "median time to best (revisits) %.3f s at iteration %.1f, median %.0f candidates "
              "propagated per s\n",
              events.size(), timed_out, to_best.size(), median_total, median_to_best,
              median_iterations_to_best, median_rate);

  std::sort(overruns.begin(), overruns.end());
  if (!overruns.empty()) {
    std::printf("overrun of the %.0f ms budget over the %zu events it ended (%d busy threads): "
                "min %.1f ms, median %.1f, p90 %.1f, p99 %.1f, max %.1f; median iteration %.1f ms\n",
                scenario->active_slam.budget_ms, overruns.size(), FLAGS_busy_threads, 1e3 * overruns.front(),
                1e3 * survey::Quantile(overruns, 0.5), 1e3 * survey::Quantile(overruns, 0.9),
                1e3 * survey::Quantile(overruns, 0.99),
                1e3 * overruns.back(), 1e3 * survey::Median(iteration_seconds));
  }

  if (!FLAGS_json.empty()) {
    JsonWriter json;
    json.BeginObject()
        .Key("scenario").String(scenario->name)
        .Key("seed").Int(FLAGS_seed)
        .Key("budget_ms").Double(scenario->active_slam.budget_ms)
        .Key("iterations").Int(scenario->active_slam.iterations)
        .Key("median_total_seconds").Double(median_total)
        .Key("median_seconds_to_best").Double(median_to_best)
        .Key("median_iterations_to_best").Double(median_iterations_to_best)
        .Key("warm_start").Int(scenario->active_slam.warm_start ? 1 : 0)
        .Key("median_candidates_per_second").Double(median_rate)
        .Key("timed_out").Int(timed_out)
        .Key("busy_threads").Int(FLAGS_busy_threads)
        .Key("overrun_seconds").BeginArray();
    for (double overrun : overruns) json.Double(overrun);
    json.EndArray()
        .Key("events").BeginArray();
    for (const PlanningEventRecord& event : events) {
      json.BeginObject()
          .Key("keyframe").Int(event.keyframe)
          .Key("path_length_m").Double(event.path_length)
          .Key("candidates_propagated").Int(event.candidates_propagated)
          .Key("candidates_processed").Int(event.candidates_processed)
          .Key("iterations").Int(event.iterations)
          .Key("total_seconds").Double(event.total_seconds)
          .Key("seconds_to_best").Double(event.action == "revisit" ? event.seconds_to_best : NAN)
          .Key("iterations_to_best").Int(event.iterations_to_best)
          .Key("action").String(event.action)
          .Key("predicted_uncertainty").Double(event.predicted_uncertainty)
          .Key("actual_uncertainty").Double(event.actual_uncertainty)
          .EndObject();
    }
    json.EndArray().EndObject();
    const Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) return FailProgram(1, written);
  }
  return 0;
}

}  // namespace
}  // namespace oasis::benchmarks

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "bench_planning_event --scenario=basin-band [--budget_ms=1000] [--json=F]");
  return oasis::benchmarks::Main();
}
