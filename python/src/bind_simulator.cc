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

// A JSON text the programs write (summary.json, compare.json) as the Python value it reads as.
py::object FromJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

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

py::object RunSurvey(const std::string& scenario_name, const std::string& scenario_file, const std::string& strategy,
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
  return FromJson(survey::SummaryJson(result));  // summary.json's content
}

py::object RunComparison(const std::string& scenario_name, const std::string& scenario_file,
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
  return FromJson(survey::ComparisonJson(scenario, survey::kSyntheticImageryDescription, seeds, strategies, runs));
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
        "scripts/draw_pictures.py survey OUT draws them). Returns summary.json's content.");
  m.def("run_comparison", &RunComparison, py::arg("scenario") = "", py::arg("scenario_file") = "",
        py::arg("strategies") = std::vector<std::string>{"open-loop", "det", "pdn", "proposed"},
        py::arg("seeds") = std::vector<unsigned>{1, 2, 3}, py::arg("planner") = py::dict(), py::arg("out") = "",
        py::arg("jobs") = 0,
        "Every strategy over the seeds, as oasis_compare runs it (synthetic imagery), on `jobs` threads (0: one "
        "per core). With `out`, writes oasis_compare's files there (compare.json and each run's; "
        "scripts/draw_pictures.py compare OUT draws them). Returns compare.json's content (each strategy's medians "
        "and runs).");
}

}  // namespace oasis::python
