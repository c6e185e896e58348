#include "oasis/survey/scenario_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

#include <glog/logging.h>

#include "oasis/base/key_value_text.h"
#include "oasis/base/number_text.h"

namespace oasis::survey {
namespace {

enum class KeyType {
  kBase, kName, kKind, kHullTracklines, kDouble, kInt, kSensorSigma, kOdometrySigma,
  kRegistrationSigma, kPatch, kPatches, kPlanner, kHorizon
};

// One key of the format. The table's order is the order FormatScenario writes them in, each
// `section` (if any) as a comment before its key.
struct Key {
  const char* key;
  KeyType type;
  double Scenario::*real = nullptr;
  int Scenario::*integer = nullptr;
  const char* section = nullptr;
  double SensorModel::*sensor = nullptr;
};

Key Real(const char* key, double Scenario::*member, const char* section = nullptr) {
  return {key, KeyType::kDouble, member, nullptr, section};
}
Key Integer(const char* key, int Scenario::*member, const char* section = nullptr) {
  return {key, KeyType::kInt, nullptr, member, section};
}
Key Special(const char* key, KeyType type, const char* section = nullptr) {
  return {key, type, nullptr, nullptr, section};
}
Key Sensor(const char* key, double SensorModel::*member) {
  return {key, KeyType::kSensorSigma, nullptr, nullptr, nullptr, member};
}

const std::vector<Key>& Keys() {
  static const std::vector<Key> keys = {
      Special("base", KeyType::kBase),
      Special("name", KeyType::kName),
      Special("kind", KeyType::kKind),
      Real("length_u", &Scenario::length_u, "Area and nominal policy"),
      Real("length_v", &Scenario::length_v),
      Real("trackline_spacing", &Scenario::trackline_spacing),
      Real("keyframe_spacing", &Scenario::keyframe_spacing),
      Real("depth", &Scenario::depth),
      Real("standoff", &Scenario::standoff),
      Real("altitude", &Scenario::altitude),
      Special("hull_tracklines", KeyType::kHullTracklines),
      Real("speed", &Scenario::speed),
      Real("background_saliency", &Scenario::background_saliency, "Imagery"),
      Special("patch", KeyType::kPatch),
      Special("patches", KeyType::kPatches),
      Real("saliency_noise", &Scenario::saliency_noise),
      Real("footprint", &Scenario::footprint, "True registration model"),
      Real("registration_max", &Scenario::registration_max),
      Real("registration_midpoint", &Scenario::registration_midpoint),
      Real("registration_steepness", &Scenario::registration_steepness),
      Integer("links_per_keyframe", &Scenario::links_per_keyframe),
      Real("false_registration_rate", &Scenario::false_registration_rate),
      Integer("screen_registrations", &Scenario::screen_registrations, "SLAM"),
      Special("odometry_sigma", KeyType::kOdometrySigma, "Sensor noise (1 sigma)"),
      Sensor("depth_sigma", &SensorModel::depth_sigma),
      Sensor("attitude_sigma", &SensorModel::attitude_sigma),
      Special("registration_sigma", KeyType::kRegistrationSigma),
      Real("uncertainty_threshold", &Scenario::uncertainty_threshold, "Mission"),
      Real("plan_every", &Scenario::plan_every),
      Real("lookahead", &Scenario::lookahead),
      Integer("det_every", &Scenario::det_every),
      Real("pdn_trigger", &Scenario::pdn_trigger),
      // Every ActiveSlamSettings key but those the simulator derives (ScenarioPlannerKeys).
      Special("planner", KeyType::kPlanner, "Planner (ActiveSlamSettings)"),
      Special("horizon_length", KeyType::kHorizon),
      Integer("link_oracle", &Scenario::link_oracle),
  };
  return keys;
}

const Key* FindKey(std::string_view name) {
  for (const Key& key : Keys()) {
    if (name == key.key && key.type != KeyType::kPlanner) return &key;
  }
  return nullptr;
}

// The ActiveSlamSettings keys a scenario file gives: all but those the simulator sets from the
// scenario (ScenarioDerivedPlannerKeys), in the settings' order.
const std::vector<std::string>& ScenarioPlannerKeys() {
  static const std::vector<std::string> keys = [] {
    const std::vector<std::string>& derived = ScenarioDerivedPlannerKeys();
    std::vector<std::string> given;
    for (const ActiveSlamSettings::Key& key : ActiveSlamSettings::Keys()) {
      if (std::find(derived.begin(), derived.end(), key.name) == derived.end()) given.push_back(key.name);
    }
    return given;
  }();
  return keys;
}

bool Contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The keys of earlier releases: the scenario's own, then the settings' (but for the world's keys
// of the same name, such as `speed`).
std::optional<std::string> RenamedKey(const std::string& key) {
  static const std::pair<const char*, const char*> kScenarioRenames[] = {
      {"threshold", "uncertainty_threshold"}, {"horizon", "horizon_length"},
      {"gp_refit_every", "fit_gp_every"}};
  for (const auto& [old_key, new_key] : kScenarioRenames) {
    if (key == old_key) return std::string(new_key);
  }
  if (FindKey(key) != nullptr) return std::nullopt;
  for (const auto& [old_key, new_key] : ActiveSlamSettings::RenamedKeys()) {
    if (key == old_key) return new_key;
  }
  return std::nullopt;
}


// The whole of `text` as a finite number (or an int): nullptr, or what is wrong with the text.
const char* ParseReal(std::string_view text, double* value) {
  const std::optional<double> number = ParseNumber(text);
  if (!number.has_value()) return "is not a number in the range of double";
  *value = *number;
  return std::isfinite(*value) ? nullptr : "is not a finite number";
}

const char* ParseInt(std::string_view text, int* value) {
  const std::optional<int> number = oasis::ParseInteger(text);
  if (!number.has_value()) return "is not an integer in the range of int";
  *value = *number;
  return nullptr;
}

// Parses `text` as exactly `count` comma-separated numbers; returns "" on success, otherwise
// what is wrong with it.
std::string ParseList(std::string_view text, size_t count, const char* what, std::vector<double>* values) {
  const std::vector<std::string_view> items = SplitList(text);
  if (items.size() != count) {
    return "has " + std::to_string(items.size()) + (items.size() == 1 ? " item" : " items") +
           ", expected " + std::to_string(count) + " comma-separated numbers (" + what + ")";
  }
  values->assign(count, 0.0);
  for (size_t i = 0; i < count; ++i) {
    if (items[i].empty()) return "has an empty item " + std::to_string(i + 1);
    if (const char* problem = ParseReal(items[i], &(*values)[i])) {
      return "has item " + std::to_string(i + 1) + " '" + std::string(items[i]) + "' that " + problem;
    }
  }
  return "";
}

class LineContext {
 public:
  LineContext(const std::string& source, int line) : source_(source), line_(line) {}
  std::string Where() const { return source_ + ": line " + std::to_string(line_); }
  Status Error(std::string_view key, std::string_view text, const std::string& reason) const {
    return InvalidArgumentError(Where() + ": key '" + std::string(key) + "': '" + std::string(text) +
                                "' " + reason);
  }

 private:
  const std::string& source_;
  int line_;
};

}  // namespace

StatusOr<Scenario> ParseScenario(std::istream& in, const std::string& source_name) {
  Scenario scenario;
  std::map<std::string, int> first_line;  // key -> the line it was first given on
  std::map<std::string, int> planner_lines;  // planner key -> its line
  int first_key_line = 0;
  std::string first_key;
  bool patches_replaced = false;
  std::string contents;
  int lines_read = 0;
  for (std::string line; std::getline(in, line); ++lines_read) contents += line + '\n';
  if (in.bad()) {
    return UnavailableError(source_name + ": read error after line " + std::to_string(lines_read));
  }
  KeyValueOptions options;
  options.trailing_comments = true;
  options.source = source_name;
  const Status read = ForEachKeyValue(contents, options, [&](const KeyValueLine& kv) -> Status {
    const int line_number = kv.line;
    const std::string_view line = kv.text;
    const std::string_view value = kv.value;
    const LineContext at(source_name, line_number);
    std::string key(kv.key);
    const std::string as_written = key;
    const std::optional<std::string> renamed = RenamedKey(key);
    if (renamed.has_value()) key = *renamed;
    const Key* entry = FindKey(key);
    static const Key kPlannerKey = Special("planner", KeyType::kPlanner);
    if (entry == nullptr && Contains(ScenarioPlannerKeys(), key)) entry = &kPlannerKey;
    if (entry == nullptr && Contains(ScenarioDerivedPlannerKeys(), key)) {
      return InvalidArgumentError(
          at.Where() + ": key '" + as_written + "'" +
          (renamed.has_value() ? " (the planner's '" + key + "')" : std::string()) +
          " is a planner setting the simulator takes from the scenario itself "
          "(docs/scenario_file.md lists which key of the scenario gives it)");
    }
    if (renamed.has_value()) {
      LOG(WARNING) << at.Where() << ": key '" << as_written << "' is deprecated: use '" << key << "'";
    }
    if (entry == nullptr) {
      return InvalidArgumentError(at.Where() + ": unknown key '" + key + "' in '" + std::string(line) +
                                  "' (docs/scenario_file.md lists the keys)");
    }
    if (value.empty()) {
      return InvalidArgumentError(at.Where() + ": key '" + key + "': empty value (expected a value after '=')");
    }

    const auto seen = first_line.find(key);
    if (seen != first_line.end() && entry->type != KeyType::kPatch) {
      return at.Error(key, value,
                      "repeats the key (given on lines " + std::to_string(seen->second) + " and " +
                          std::to_string(line_number) + ")");
    }
    if (seen == first_line.end()) first_line.emplace(key, line_number);
    if (first_key_line == 0) {
      first_key_line = line_number;
      first_key = key;
    }

    switch (entry->type) {
      case KeyType::kBase: {
        if (first_key_line != line_number) {
          return at.Error(key, value,
                          "comes too late: 'base' must be the first key (line " +
                              std::to_string(first_key_line) + " has '" + first_key + "')");
        }
        StatusOr<Scenario> base = BuiltinScenario(std::string(value));
        if (!base.ok()) return at.Error(key, value, "is not a built-in scenario: " + base.status().message());
        scenario = std::move(base).value();
        break;
      }
      case KeyType::kName:
        scenario.name = std::string(value);
        break;
      case KeyType::kKind: {
        StatusOr<SurveyKind> kind = ParseSurveyKind(std::string(value));
        if (!kind.ok()) return at.Error(key, value, "is not a survey kind (seafloor or hull)");
        scenario.kind = *kind;
        break;
      }
      case KeyType::kHullTracklines: {
        StatusOr<HullTracklines> tracklines = ParseHullTracklines(std::string(value));
        if (!tracklines.ok()) return at.Error(key, value, "is not horizontal or vertical");
        scenario.hull_tracklines = *tracklines;
        break;
      }
      case KeyType::kHorizon: {
        if (value == "trackline") {
          scenario.horizon.reset();
          break;
        }
        double metres = 0.0;
        if (const char* problem = ParseReal(value, &metres)) {
          return at.Error(key, value, std::string(problem) + " (nor 'trackline')");
        }
        scenario.horizon = metres;
        break;
      }
      case KeyType::kDouble:
        if (const char* problem = ParseReal(value, &(scenario.*entry->real))) return at.Error(key, value, problem);
        break;
      case KeyType::kInt:
        if (const char* problem = ParseInt(value, &(scenario.*entry->integer))) return at.Error(key, value, problem);
        break;
      case KeyType::kSensorSigma:
        if (const char* problem = ParseReal(value, &(scenario.sensors.*entry->sensor))) {
          return at.Error(key, value, problem);
        }
        break;
      case KeyType::kPlanner: {
        planner_lines.emplace(key, line_number);
        PluginConfig one;
        OASIS_RETURN_IF_ERROR(one.Set(key, std::string(value)).WithContext(at.Where()));
        const std::string where =
            at.Where() + (as_written != key ? ": key '" + as_written + "'" : std::string());
        OASIS_RETURN_IF_ERROR(scenario.active_slam.ReadFrom(one).WithContext(where));
        break;
      }
      case KeyType::kOdometrySigma:
      case KeyType::kRegistrationSigma: {
        const bool odometry = entry->type == KeyType::kOdometrySigma;
        std::vector<double> values;
        const std::string problem =
            odometry ? ParseList(value, 6, "x, y, z, roll, pitch, yaw", &values)
                     : ParseList(value, 3, "azimuth, elevation, rotation", &values);
        if (!problem.empty()) return at.Error(key, value, problem);
        if (odometry) {
          std::copy(values.begin(), values.end(), scenario.sensors.odometry_sigma.begin());
        } else {
          std::copy(values.begin(), values.end(), scenario.sensors.registration_sigma.begin());
        }
        break;
      }
      case KeyType::kPatch: {
        if (const auto none = first_line.find("patches"); none != first_line.end()) {
          return at.Error(key, value,
                          "conflicts with 'patches = none' on line " + std::to_string(none->second));
        }
        std::vector<double> v;
        const std::string problem = ParseList(value, 5, "u_min, v_min, u_max, v_max, saliency", &v);
        if (!problem.empty()) return at.Error(key, value, problem);
        if (!patches_replaced) {
          scenario.patches.clear();
          patches_replaced = true;
        }
        scenario.patches.push_back({v[0], v[1], v[2], v[3], v[4]});
        break;
      }
      case KeyType::kPatches: {
        if (value != "none") return at.Error(key, value, "is not 'none' (give each patch on a 'patch' line)");
        if (const auto patch = first_line.find("patch"); patch != first_line.end()) {
          return at.Error(key, value, "conflicts with the 'patch' line " + std::to_string(patch->second));
        }
        scenario.patches.clear();
        break;
      }
    }
    return Status::Ok();
  });
  OASIS_RETURN_IF_ERROR(read);
  // A planner setting out of range is named with the line that gave it.
  const Status planner = scenario.active_slam.Validate();
  if (!planner.ok()) {
    for (const auto& [key, line] : planner_lines) {
      const std::string& message = planner.message();
      const std::size_t at = message.find(key);
      const bool whole = at != std::string::npos &&
                         (at + key.size() == message.size() ||
                          !(std::isalnum(static_cast<unsigned char>(message[at + key.size()])) ||
                            message[at + key.size()] == '_'));
      if (whole) return planner.WithContext(LineContext(source_name, line).Where() + ": key '" + key + "'");
    }
  }
  OASIS_RETURN_IF_ERROR(scenario.Validate().WithContext(source_name));
  return scenario;
}

StatusOr<Scenario> ReadScenarioFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    return NotFoundError("cannot open scenario file '" + path + "': it is a directory");
  }
  std::ifstream in(path);
  if (!in.is_open()) return NotFoundError("cannot open scenario file '" + path + "'");
  return ParseScenario(in, path);
}

std::string FormatScenario(const Scenario& scenario) {
  std::ostringstream out;
  out << "# oasis scenario file (docs/scenario_file.md)\n";
  for (const Key& key : Keys()) {
    if (key.section != nullptr) out << "\n# " << key.section << "\n";
    switch (key.type) {
      case KeyType::kBase:
      case KeyType::kPatches:
        break;
      case KeyType::kName:
        out << "name = " << scenario.name << "\n";
        break;
      case KeyType::kKind:
        out << "kind = " << ToString(scenario.kind) << "\n";
        break;
      case KeyType::kHullTracklines:
        out << "hull_tracklines = " << ToString(scenario.hull_tracklines) << "\n";
        break;
      case KeyType::kHorizon:
        out << "horizon_length = "
            << (scenario.horizon ? ExactNumber(*scenario.horizon) : "trackline") << "\n";
        break;
      case KeyType::kPlanner: {
        const PluginConfig planner = scenario.active_slam.ToConfig();
        for (const std::string& name : ScenarioPlannerKeys()) {
          if (planner.Has(name)) out << name << " = " << *planner.GetString(name) << "\n";
        }
        break;
      }
      case KeyType::kDouble:
        out << key.key << " = " << ExactNumber(scenario.*key.real) << "\n";
        break;
      case KeyType::kInt:
        out << key.key << " = " << scenario.*key.integer << "\n";
        break;
      case KeyType::kSensorSigma:
        out << key.key << " = " << ExactNumber(scenario.sensors.*key.sensor) << "\n";
        break;
      case KeyType::kOdometrySigma:
        out << key.key << " = " << ExactNumberList(scenario.sensors.odometry_sigma.data(), 6, ", ") << "\n";
        break;
      case KeyType::kRegistrationSigma:
        out << key.key << " = " << ExactNumberList(scenario.sensors.registration_sigma.data(), 3, ", ") << "\n";
        break;
      case KeyType::kPatch:
        if (scenario.patches.empty()) out << "patches = none\n";
        for (const SaliencyPatch& p : scenario.patches) {
          const double values[5] = {p.u_min, p.v_min, p.u_max, p.v_max, p.saliency};
          out << "patch = " << ExactNumberList(values, 5, ", ") << "\n";
        }
        break;
    }
  }
  return out.str();
}

}  // namespace oasis::survey
