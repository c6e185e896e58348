#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "oasis/plugins/active_slam_plugin.h"
#include "oasis/plugins/active_slam_settings.h"
#include "oasis/plugins/plugin_host.h"
#include "oasis/plugins/plugin_registry.h"
#include "config_conversions.h"
#include "snapshot_holder.h"
#include "status_errors.h"

namespace py = pybind11;

namespace oasis::python {
namespace {

// A config value's text: bools as true/false, integers in decimal, other numbers as the shortest
// text that reads back exactly (Python's repr of the float), strings as they are, and a list or
// tuple of those as comma-separated items. ValueError for anything else (nested lists too).
std::string ScalarText(const py::handle& value, const std::string& key) {
  static const py::object numpy_bool = py::module_::import("numpy").attr("bool_");
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, numpy_bool)) {
    return value.cast<bool>() ? "true" : "false";
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__index__")) return py::str(py::int_(py::reinterpret_borrow<py::object>(value)));
  if (py::hasattr(value, "__float__")) return py::repr(py::float_(py::reinterpret_borrow<py::object>(value)));
  throw py::value_error("config key '" + key + "': a value must be a number, a bool, a string or a flat list of "
                        "them, got " + py::repr(value).cast<std::string>());
}

std::string ConfigText(const py::handle& value, const std::string& key) {
  if (!py::isinstance<py::list>(value) && !py::isinstance<py::tuple>(value)) return ScalarText(value, key);
  std::string text;
  for (const py::handle item : value) {
    if (py::isinstance<py::list>(item) || py::isinstance<py::tuple>(item)) {
      throw py::value_error("config key '" + key + "': a list of lists is not a setting");
    }
    text += (text.empty() ? "" : ",") + ScalarText(item, key);
  }
  return text;
}

py::dict DictFromConfig(const PluginConfig& config) {
  py::dict values;
  for (const auto& [key, value] : config.values()) values[py::str(key)] = value;
  return values;
}

// `base` with the keys of `values` read over it; ValueError names a bad value or an unknown key.
ActiveSlamSettings SettingsFrom(const py::dict& values, const ActiveSlamSettings& base) {
  const PluginConfig config = ConfigFromDict(values);
  ActiveSlamSettings settings = ValueOrThrow(ActiveSlamSettings::FromConfig(config, base));
  ThrowIfError(config.CheckAllKeysUsed());
  return settings;
}


}  // namespace

PluginConfig ConfigFromDict(const py::dict& values) {
  PluginConfig config;
  for (const auto& [key, value] : values) {
    const std::string name = py::str(key).cast<std::string>();
    ThrowIfError(config.Set(name, ConfigText(value, name)));
  }
  return config;
}

void BindPlanner(py::module_& m) {
  py::class_<ActiveSlamSettings>(
      m, "ActiveSlamSettings",
      "Every setting of the active SLAM planner, by its config key (ActiveSlamSettings.keys() lists them with "
      "their documentation and defaults). Values may be given as numbers, bools, strings or lists.")
      .def(py::init([](const py::dict& values) { return SettingsFrom(values, ActiveSlamSettings{}); }),
           py::arg("values") = py::dict(), "The defaults with `values` read over them; ValueError names a bad key.")
      .def("with_values", [](const ActiveSlamSettings& base, const py::dict& values) { return SettingsFrom(values, base); },
           py::arg("values"), "A copy with `values` read over it.")
      .def("to_config", [](const ActiveSlamSettings& s) { return DictFromConfig(s.ToConfig()); },
           "Every key with its value's text; ActiveSlamSettings(s.to_config()) == s.")
      .def("__getitem__",
           [](const ActiveSlamSettings& s, const std::string& key) {
             const PluginConfig config = s.ToConfig();
             const auto found = config.values().find(key);
             if (found == config.values().end()) throw py::key_error("no setting '" + key + "'");
             return found->second;
           },
           py::arg("key"))
      .def("validate", [](const ActiveSlamSettings& s) { ThrowIfError(s.Validate()); })
      .def_static("keys",
                  [] {
                    py::list keys;
                    for (const ActiveSlamSettings::Key& key : ActiveSlamSettings::Keys()) {
                      keys.append(py::dict(py::arg("name") = key.name, py::arg("doc") = key.doc,
                                           py::arg("default") = key.default_value, py::arg("is_bool") = key.is_bool));
                    }
                    return keys;
                  },
                  "Every key: name, doc (units, range, the paper's symbol), default, is_bool.")
      .def("__eq__", [](const ActiveSlamSettings& a, const ActiveSlamSettings& b) { return a == b; }, py::is_operator())
      .def("__repr__", [](const ActiveSlamSettings& s) { return "ActiveSlamSettings(\n" + s.ToConfig().ToString() + ")"; });

  py::class_<PlannerStats>(m, "PlannerStats", "Table 3 statistics of a planning event.")
      .def_readonly("candidates_propagated", &PlannerStats::candidates_propagated)
      .def_readonly("candidates_processed", &PlannerStats::candidates_processed)
      .def_readonly("iterations", &PlannerStats::iterations)
      .def_readonly("vertices", &PlannerStats::vertices)
      .def_readonly("edges", &PlannerStats::edges)
      .def_readonly("total_seconds", &PlannerStats::total_seconds)
      .def_readonly("seconds_to_best", &PlannerStats::seconds_to_best)
      .def_readonly("iterations_to_best", &PlannerStats::iterations_to_best)
      .def_readonly("setup_seconds", &PlannerStats::setup_seconds)
      .def("__str__", &PlannerStats::ToString);

  py::class_<PlanResult>(m, "PlanResult", "One planning event's decision and predictions.")
      .def_property_readonly("action", [](const PlanResult& r) { return std::string(ToString(r.action)); },
                             "'explore' or 'revisit'")
      .def_property_readonly("status", [](const PlanResult& r) { return std::string(ToString(r.status)); })
      .def_readonly("path", &PlanResult::path, "the selected path's poses after the current pose")
      .def_readonly("revisit_path", &PlanResult::revisit_path, "its off-policy part (empty when exploring)")
      .def_readonly("predicted_uncertainty", &PlanResult::predicted_uncertainty, "E[U] at the path's end")
      .def_readonly("weighted_uncertainty", &PlanResult::weighted_uncertainty)
      .def_readonly("predicted_cost", &PlanResult::predicted_cost)
      .def_readonly("predicted_length", &PlanResult::predicted_length, "metres")
      .def_readonly("revisit_distance", &PlanResult::revisit_distance, "d(P), metres")
      .def_readonly("explore_uncertainty", &PlanResult::explore_uncertainty)
      .def_readonly("explore_cost", &PlanResult::explore_cost)
      .def_readonly("expected_registrations", &PlanResult::expected_registrations, "Σ P_L along the path")
      .def_readonly("horizon_uncertainty", &PlanResult::horizon_uncertainty)
      .def_readonly("explore_horizon_uncertainty", &PlanResult::explore_horizon_uncertainty)
      .def_readonly("stats", &PlanResult::stats);

  py::class_<PluginRegistry>(m, "PluginRegistry", "Plugin factories by name.")
      .def(py::init<>())
      .def("register_builtin_plugins", [](PluginRegistry& r) { ThrowIfError(RegisterBuiltinPlugins(&r)); },
           "Registers the plugins linked into oasis (active_slam).")
      .def("names", &PluginRegistry::names)
      .def("__contains__", &PluginRegistry::Contains);

  py::class_<PluginState>(m, "PluginState")
      .def_readonly("name", &PluginState::name)
      .def_readonly("enabled", &PluginState::enabled)
      .def_readonly("running", &PluginState::running)
      .def_readonly("failure", &PluginState::failure)
      .def_readonly("snapshots_delivered", &PluginState::snapshots_delivered)
      .def("__str__", &PluginState::ToString);

  // Plugins live in their host; Python holds references that keep the host alive.
  py::class_<ActiveSlamPlugin, std::unique_ptr<ActiveSlamPlugin, py::nodelete>>(
      m, "ActiveSlamPlugin",
      "The active SLAM planner, as PluginHost.active_slam() returns it: plan at a planning event, and report each "
      "registration attempt so that it learns the link model.")
      .def("plan",
           [](ActiveSlamPlugin& plugin, NodeId current, const std::vector<Pose3>& lookahead,
              const std::optional<std::vector<Pose3>>& after_lookahead) {
             return ValueOrThrow(plugin.Plan(current, lookahead, after_lookahead));
           },
           py::arg("current"), py::arg("lookahead"), py::arg("after_lookahead") = py::none(),
           "Plans one event on the latest snapshot from node `current` along the nominal policy's look-ahead poses "
           "(after_lookahead: its poses beyond, for the horizon objective).")
      .def("record_registration_attempt",
           [](ActiveSlamPlugin& plugin, double target_saliency, double virtual_saliency, bool success,
              const std::optional<Eigen::Vector3d>& position) {
             ActiveSlamPlugin::RegistrationAttempt attempt;
             attempt.target_saliency = target_saliency;
             attempt.virtual_saliency = virtual_saliency;
             attempt.success = success;
             if (position) attempt.position = *position;
             ThrowIfError(plugin.RecordRegistrationAttempt(attempt));
           },
           py::arg("target_saliency"), py::arg("virtual_saliency"), py::arg("success"), py::arg("position") = py::none(),
           "One registration SLAM attempted: the two images' saliency, the outcome, and where the new keyframe was "
           "taken (then the attempt also scores the planner's prediction).")
      .def("predict_saliency",
           [](const ActiveSlamPlugin& plugin, const Eigen::Vector3d& position) {
             double relative_variance = std::nan("");
             const SaliencyPrediction prediction = ValueOrThrow(plugin.PredictSaliency(position, &relative_variance));
             return py::make_tuple(prediction.mean, prediction.variance, relative_variance);
           },
           py::arg("position"), "(mean, variance, relative variance) of the GP's saliency at a position.")
      .def_property_readonly("settings", &ActiveSlamPlugin::settings)
      .def_property_readonly("snapshot", [](const ActiveSlamPlugin& p) { return MutableSnapshot(p.snapshot()); });

  py::class_<PluginHost>(m, "PluginHost",
                         "Owns plugins, drives their lifecycle and hands them each snapshot; a failing plugin is "
                         "disabled (states() says why) and the others go on.")
      .def(py::init<>())
      .def("add",
           [](PluginHost& host, const PluginRegistry& registry, const std::string& name, const py::object& config) {
             PluginConfig values = py::isinstance<ActiveSlamSettings>(config)
                                       ? config.cast<const ActiveSlamSettings&>().ToConfig()
                                       : ConfigFromDict(config.is_none() ? py::dict() : py::dict(config));
             ThrowIfError(host.Add(ValueOrThrow(registry.Create(name)), values));
           },
           py::arg("registry"), py::arg("name"), py::arg("config") = py::none(),
           "Creates plugin `name` from the registry and initializes it with `config` (a dict or ActiveSlamSettings).")
      .def("start_all", [](PluginHost& host) { ThrowIfError(host.StartAll()); })
      .def("dispatch",
           [](PluginHost& host, const SnapshotHolder& snapshot) { host.Dispatch(snapshot); },
           py::arg("snapshot"))
      .def("stop_all", [](PluginHost& host) { ThrowIfError(host.StopAll()); })
      .def("states", &PluginHost::states)
      .def_property_readonly("num_plugins", &PluginHost::num_plugins)
      .def("active_slam",
           [](PluginHost& host, const std::string& name) {
             ActiveSlamPlugin* plugin = host.Find<ActiveSlamPlugin>(name);
             if (plugin == nullptr) throw py::key_error("no active SLAM plugin '" + name + "' in the host");
             return plugin;
           },
           py::arg("name") = ActiveSlamPlugin::kName, py::return_value_policy::reference_internal);
}

}  // namespace oasis::python
