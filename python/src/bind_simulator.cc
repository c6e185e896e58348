#include <pybind11/stl.h>

#include <string>

#include "bindings.h"
#include "config_conversions.h"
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

py::dict RunSurvey(const std::string& scenario_name, const std::string& scenario_file, const std::string& strategy,
                   unsigned seed, const py::dict& planner, const std::string& out) {
  survey::Scenario scenario = ValueOrThrow(survey::ChooseScenario(scenario_name, scenario_file, "basin-band"));
  // Over the scenario's planner block, as a scenario file would set it (ActiveSlamSettings keys;
  // Validate refuses those the scenario derives).
  const PluginConfig config = ConfigFromDict(planner);
  ThrowIfError(scenario.active_slam.ReadFrom(config));
  ThrowIfError(config.CheckAllKeysUsed());
  ThrowIfError(scenario.Validate());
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
}

}  // namespace oasis::python
