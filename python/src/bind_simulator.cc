#include <pybind11/stl.h>

#include <string>
#include <thread>
#include <vector>

#include "bindings.h"
#include "config_conversions.h"
#include "oasis/survey/comparison.h"
#include "oasis/survey/picture_data.h"
#include "oasis/survey/scenario_choice.h"
#include "oasis/survey/strategy.h"
#include "oasis/survey/survey_output.h"
#include "oasis/survey/survey_simulator.h"
#include "status_errors.h"

namespace py = pybind11;

namespace oasis::python {
namespace {

py::dict SummaryDict(const survey::SurveyResult& result) {
  const survey::SurveySummary s = result.Summarize();
  return py::dict(py::arg("scenario") = result.scenario, py::arg("strategy") = survey::ToString(result.strategy),
                  py::arg("seed") = result.seed, py::arg("path_length_m") = s.path_length_m,
                  py::arg("exploration_mean_uncertainty_fraction") = s.exploration_mean_uncertainty_fraction,
                  py::arg("exploration_max_uncertainty_fraction") = s.exploration_max_uncertainty_fraction,
                  py::arg("final_uncertainty_fraction") = s.final_uncertainty_fraction,
                  py::arg("loop_closures") = s.loop_closures, py::arg("false_loop_closures") = s.false_loop_closures,
                  py::arg("rejected_registrations") = s.rejected_registrations, py::arg("revisits") = s.revisits,
                  py::arg("keyframes") = s.keyframes, py::arg("threshold_m_rad") = s.threshold,
                  py::arg("final_rmse_m") = s.final_rmse_m,
                  py::arg("planning_events") = result.planning_events.size(),
                  py::arg("wall_seconds") = result.wall_seconds);
}

// The scenario a call names (default basin-band) with `planner` read over its planner block, as a
// scenario file would set it (ActiveSlamSettings keys; Validate refuses those the scenario derives).
survey::Scenario ChosenScenario(const std::string& name, const std::string& file, const py::dict& planner) {
  survey::Scenario scenario = ValueOrThrow(survey::ChooseScenario(name, file, "basin-band"));
  const PluginConfig config = ConfigFromDict(planner);
  ThrowIfError(scenario.active_slam.ReadFrom(config));
  ThrowIfError(config.CheckAllKeysUsed());
  ThrowIfError(scenario.Validate());
  return scenario;
}

py::dict RunSurvey(const std::string& scenario_name, const std::string& scenario_file, const std::string& strategy,
                   unsigned seed, const py::dict& planner, const std::string& out) {
  const survey::Scenario scenario = ChosenScenario(scenario_name, scenario_file, planner);
  const survey::Strategy chosen = ValueOrThrow(survey::ParseStrategy(strategy));
  std::unique_ptr<survey::SurveySimulator> simulator = ValueOrThrow(survey::SurveySimulator::Create(scenario, chosen, seed));
  survey::SurveyResult result;
  {
    py::gil_scoped_release release;
    result = ValueOrThrow(simulator->Run());
  }
  if (!out.empty()) {
    ThrowIfError(survey::WriteSurveyFiles(result, out));
    ThrowIfError(survey::WritePictureData(result, simulator->world(), *simulator->final_saliency(), out));
  }
  return SummaryDict(result);
}

py::dict RunComparison(const std::string& scenario_name, const std::string& scenario_file,
                       const std::vector<std::string>& strategy_names, const std::vector<unsigned>& seeds,
                       const py::dict& planner, const std::string& out, int jobs) {
  const survey::Scenario scenario = ChosenScenario(scenario_name, scenario_file, planner);
  std::vector<survey::Strategy> strategies;
  for (const std::string& name : strategy_names) strategies.push_back(ValueOrThrow(survey::ParseStrategy(name)));
  if (jobs < 0) throw py::value_error("jobs must be >= 0 (0: one per core), got " + std::to_string(jobs));
  if (jobs == 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<survey::ComparisonRun> runs;
  {
    py::gil_scoped_release release;
    runs = ValueOrThrow(survey::RunComparison(scenario, strategies, seeds, jobs));
  }
  if (!out.empty()) {
    ThrowIfError(survey::WriteComparisonFiles(scenario, survey::kSyntheticImageryDescription, seeds, strategies, runs, out));
  }
  py::dict medians;
  for (const survey::StrategyMedians& row : survey::ComparisonMedians(runs, strategies)) {
    const survey::SurveySummary& m = row.median;
    medians[survey::ToString(row.strategy)] = py::dict(
        py::arg("path_length_m") = m.path_length_m,
        py::arg("exploration_mean_uncertainty_fraction") = m.exploration_mean_uncertainty_fraction,
        py::arg("exploration_max_uncertainty_fraction") = m.exploration_max_uncertainty_fraction,
        py::arg("final_uncertainty_fraction") = m.final_uncertainty_fraction, py::arg("loop_closures") = m.loop_closures,
        py::arg("revisits") = m.revisits, py::arg("final_rmse_m") = m.final_rmse_m,
        py::arg("median_uncertainty_relative_error") = row.median_uncertainty_relative_error,
        py::arg("wall_seconds") = row.wall_seconds);
  }
  return medians;
}

}  // namespace

void BindSimulator(py::module_& m) {
  m.def("builtin_scenarios", &survey::BuiltinScenarioNames, "The built-in survey scenarios' names.");
  m.def("run_survey", &RunSurvey, py::arg("scenario") = "", py::arg("scenario_file") = "",
        py::arg("strategy") = "proposed", py::arg("seed") = 1, py::arg("planner") = py::dict(), py::arg("out") = "",
        "One simulated survey, as oasis_survey runs it: a built-in scenario by name or a scenario file (default "
        "basin-band), a strategy (open-loop, det, pdn, proposed), a seed, planner settings over the scenario's "
        "(ActiveSlamSettings keys, e.g. {'iterations': 40, 'budget_ms': 0}). With `out`, writes oasis_survey's "
        "files there (summary.json, trajectory.csv, uncertainty.csv and the pictures' data; "
        "scripts/draw_pictures.py survey OUT draws them). Returns the summary.");
  m.def("run_comparison", &RunComparison, py::arg("scenario") = "", py::arg("scenario_file") = "",
        py::arg("strategies") = std::vector<std::string>{"open-loop", "det", "pdn", "proposed"},
        py::arg("seeds") = std::vector<unsigned>{1, 2, 3}, py::arg("planner") = py::dict(), py::arg("out") = "",
        py::arg("jobs") = 0,
        "Every strategy over the seeds, as oasis_compare runs it (synthetic imagery), on `jobs` threads (0: one "
        "per core). With `out`, writes oasis_compare's files there (compare.json and each run's; "
        "scripts/draw_pictures.py compare OUT draws them). Returns each strategy's medians.");
}

}  // namespace oasis::python
