#include "oasis/survey/comparison.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "oasis/base/atomic_file.h"
#include "oasis/planning/reduced_path_evaluator.h"
#include "oasis/support/json_writer.h"
#include "oasis/survey/picture_data.h"
#include "oasis/survey/survey_output.h"

namespace oasis::survey {

StatusOr<std::vector<ComparisonRun>> RunComparison(const Scenario& scenario, const std::vector<Strategy>& strategies,
                                                   const std::vector<unsigned>& seeds, int jobs,
                                                   const ImageryFactory& imagery,
                                                   const ComparisonProgress& progress) {
  if (strategies.empty() || seeds.empty()) {
    return InvalidArgumentError("a comparison needs at least one strategy and one seed");
  }
  if (jobs < 1) return InvalidArgumentError("a comparison needs jobs >= 1, got " + std::to_string(jobs));
  // Run order: the strategies from last to first (the proposed planner, last by default, first).
  std::vector<ComparisonRun> runs;
  for (auto it = strategies.rbegin(); it != strategies.rend(); ++it) {
    for (unsigned seed : seeds) runs.push_back({*it, seed, {}, nullptr});
  }
  std::vector<Status> errors(runs.size());
  std::atomic<size_t> next{0};
  int finished = 0;
  std::mutex lock;
  // One run; an exception (e.g. std::bad_alloc) becomes its error instead of ending the process.
  const auto run_one = [&](ComparisonRun& run) -> Status {
    try {
      OASIS_ASSIGN_OR_RETURN(run.simulator, SurveySimulator::Create(scenario, run.strategy, run.seed,
                                                                    imagery ? imagery(run.seed) : nullptr));
      OASIS_ASSIGN_OR_RETURN(run.result, run.simulator->Run());
      return Status::Ok();
    } catch (const std::exception& error) {
      return InternalError(std::string("exception: ") + error.what());
    } catch (...) {
      return InternalError("unknown exception");
    }
  };
  const auto worker = [&] {
    for (size_t i = next++; i < runs.size(); i = next++) {
      ComparisonRun& run = runs[i];
      const Status status = run_one(run);
      if (!status.ok()) {
        errors[i] = status.WithContext(std::string(ToString(run.strategy)) + " seed " + std::to_string(run.seed));
      }
      std::lock_guard<std::mutex> guard(lock);
      ++finished;
      if (progress) progress(run, errors[i], finished, static_cast<int>(runs.size()));
    }
  };
  std::vector<std::thread> threads;
  Status spawned = Status::Ok();
  try {
    for (int j = 0; j < std::min<int>(jobs, static_cast<int>(runs.size())); ++j) threads.emplace_back(worker);
  } catch (const std::system_error& error) {  // no thread could be made: the started ones finish the runs
    if (threads.empty()) spawned = InternalError(std::string("cannot start a thread: ") + error.what());
  }
  for (std::thread& thread : threads) thread.join();
  OASIS_RETURN_IF_ERROR(spawned);
  for (const Status& error : errors) OASIS_RETURN_IF_ERROR(error);
  // By strategy in the order given, then seed.
  std::stable_sort(runs.begin(), runs.end(), [&](const ComparisonRun& a, const ComparisonRun& b) {
    const auto rank = [&](Strategy s) { return std::find(strategies.begin(), strategies.end(), s) - strategies.begin(); };
    return rank(a.strategy) < rank(b.strategy);
  });
  return runs;
}

std::vector<StrategyMedians> ComparisonMedians(const std::vector<ComparisonRun>& runs,
                                               const std::vector<Strategy>& strategies) {
  std::vector<StrategyMedians> medians;
  for (Strategy strategy : strategies) {
    std::vector<SurveySummary> summaries;
    std::vector<double> prediction_errors, wall_seconds;
    for (const ComparisonRun& run : runs) {
      if (run.strategy != strategy) continue;
      summaries.push_back(run.result.Summarize());
      prediction_errors.push_back(ComputePredictionErrors(run.result).median_uncertainty_relative_error);
      wall_seconds.push_back(run.result.wall_seconds);
    }
    // The wall time is one run's, while the others shared the machine.
    medians.push_back({strategy, MedianSummary(summaries), Median(prediction_errors), Median(wall_seconds)});
  }
  return medians;
}

std::string ComparisonJson(const Scenario& scenario, const std::string& imagery, const std::vector<unsigned>& seeds,
                           const std::vector<Strategy>& strategies, const std::vector<ComparisonRun>& runs) {
  JsonWriter json;
  json.BeginObject().Key("scenario").String(scenario.name).Key("threshold_m_rad").Double(scenario.uncertainty_threshold);
  json.Key("imagery").String(imagery);
  json.Key("iterations").Int(scenario.active_slam.iterations).Key("budget_ms").Double(scenario.active_slam.budget_ms);
  json.Key("evaluator_kernels").String(ReducedPathEvaluator::KernelName());
  json.Key("seeds").BeginArray();
  for (unsigned seed : seeds) json.Int(seed);
  json.EndArray().Key("strategies").BeginObject();
  for (const StrategyMedians& medians : ComparisonMedians(runs, strategies)) {
    json.Key(ToString(medians.strategy)).BeginObject().Key("median").BeginObject();
    WriteSummaryFields(medians.median, &json);
    json.Key("median_uncertainty_relative_error").Double(medians.median_uncertainty_relative_error);
    json.Key("wall_seconds").Double(medians.wall_seconds);
    json.EndObject().Key("runs").BeginArray();
    for (const ComparisonRun& run : runs) {
      if (run.strategy != medians.strategy) continue;
      const PredictionErrors errors = ComputePredictionErrors(run.result);
      json.BeginObject().Key("seed").Int(run.seed);
      WriteSummaryFields(run.result.Summarize(), &json);
      json.Key("planning_events").Int(static_cast<long>(run.result.planning_events.size()));
      json.Key("median_uncertainty_relative_error").Double(errors.median_uncertainty_relative_error);
      json.Key("median_length_relative_error").Double(errors.median_length_relative_error);
      json.Key("wall_seconds").Double(run.result.wall_seconds);
      WriteImageryField(run.result, &json);
      json.EndObject();
    }
    json.EndArray().EndObject();
  }
  json.EndObject().EndObject();
  return json.str() + "\n";
}

Status WriteComparisonFiles(const Scenario& scenario, const std::string& imagery, const std::vector<unsigned>& seeds,
                            const std::vector<Strategy>& strategies, const std::vector<ComparisonRun>& runs,
                            const std::string& directory) {
  const std::filesystem::path dir(directory);
  for (const ComparisonRun& run : runs) {
    const std::string run_directory = (dir / (std::string(ToString(run.strategy)) + "-seed" + std::to_string(run.seed))).string();
    OASIS_RETURN_IF_ERROR(WriteSurveyFiles(run.result, run_directory));
    OASIS_RETURN_IF_ERROR(
        WritePictureData(run.result, run.simulator->world(), *run.simulator->final_saliency(), run_directory));
  }
  return WriteFileAtomically((dir / "compare.json").string(), ComparisonJson(scenario, imagery, seeds, strategies, runs));
}

}  // namespace oasis::survey
