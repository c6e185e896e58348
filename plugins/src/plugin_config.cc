#include "oasis/plugins/plugin_config.h"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "oasis/base/key_value_text.h"
#include "oasis/base/number_text.h"

namespace oasis {
namespace {

bool IsValidKey(const std::string& key) {
  if (key.empty()) return false;
  for (const char c : key) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') {
      return false;
    }
  }
  return true;
}

Status BadValue(const std::string& key, const std::string& value, const char* expected) {
  return InvalidArgumentError("config key '" + key + "': '" + value + "' is not " + expected);
}

Status MissingKey(const std::string& key) {
  return NotFoundError("missing config key '" + key + "'");
}

StatusOr<double> ParseDouble(const std::string& key, const std::string& value) {
  const std::optional<double> result = ParseNumber(value);
  if (!result.has_value() || !std::isfinite(*result)) return BadValue(key, value, "a finite number");
  return *result;
}

StatusOr<int> ParseInt(const std::string& key, const std::string& value) {
  const std::optional<int> result = ParseInteger(value);
  if (!result.has_value()) return BadValue(key, value, "an integer in the range of int");
  return *result;
}

StatusOr<bool> ParseBool(const std::string& key, const std::string& value) {
  std::string lower = value;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "true" || lower == "1" || lower == "yes") return true;
  if (lower == "false" || lower == "0" || lower == "no") return false;
  return BadValue(key, value, "a bool (true, false, 1, 0, yes, no)");
}

}  // namespace

StatusOr<PluginConfig> PluginConfig::Parse(const std::string& text) {
  PluginConfig config;
  std::map<std::string, int> first_line;
  OASIS_RETURN_IF_ERROR(ForEachKeyValue(text, KeyValueOptions{}, [&](const KeyValueLine& line) {
    const std::string where = "line " + std::to_string(line.line) + ": ";
    std::string key(line.key);
    if (key.compare(0, 2, "--") == 0) key.erase(0, 2);
    if (!IsValidKey(key)) return InvalidArgumentError(where + "bad key '" + key + "'");
    const auto [it, inserted] = first_line.emplace(key, line.line);
    if (!inserted) {
      return InvalidArgumentError(where + "key '" + key + "' repeated (first on line " +
                                  std::to_string(it->second) + ")");
    }
    config.values_[key] = std::string(line.value);
    return Status::Ok();
  }));
  return config;
}

StatusOr<PluginConfig> PluginConfig::FromFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) return NotFoundError("cannot open config file '" + path + "'");
  std::ostringstream text;
  text << file.rdbuf();
  StatusOr<PluginConfig> config = Parse(text.str());
  if (!config.ok()) return config.status().WithContext(path);
  return config;
}

Status PluginConfig::Set(const std::string& key, const std::string& value) {
  if (!IsValidKey(key)) {
    return InvalidArgumentError("bad config key '" + key + "' (allowed: [A-Za-z0-9_.-]+)");
  }
  if (value.find_first_of("\r\n") != std::string::npos) {
    return InvalidArgumentError("config key '" + key + "': value has a line break");
  }
  values_[key] = value;
  return Status::Ok();
}

const std::string* PluginConfig::Find(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) return nullptr;
  used_keys_.insert(key);
  return &it->second;
}

StatusOr<std::string> PluginConfig::GetString(const std::string& key) const {
  const std::string* value = Find(key);
  if (value == nullptr) return MissingKey(key);
  return *value;
}

StatusOr<std::string> PluginConfig::GetString(const std::string& key,
                                              const std::string& default_value) const {
  const std::string* value = Find(key);
  return value == nullptr ? default_value : *value;
}

StatusOr<double> PluginConfig::GetDouble(const std::string& key) const {
  const std::string* value = Find(key);
  if (value == nullptr) return MissingKey(key);
  return ParseDouble(key, *value);
}

StatusOr<double> PluginConfig::GetDouble(const std::string& key, double default_value) const {
  const std::string* value = Find(key);
  if (value == nullptr) return default_value;
  return ParseDouble(key, *value);
}

StatusOr<int> PluginConfig::GetInt(const std::string& key) const {
  const std::string* value = Find(key);
  if (value == nullptr) return MissingKey(key);
  return ParseInt(key, *value);
}

StatusOr<int> PluginConfig::GetInt(const std::string& key, int default_value) const {
  const std::string* value = Find(key);
  if (value == nullptr) return default_value;
  return ParseInt(key, *value);
}

StatusOr<bool> PluginConfig::GetBool(const std::string& key) const {
  const std::string* value = Find(key);
  if (value == nullptr) return MissingKey(key);
  return ParseBool(key, *value);
}

StatusOr<bool> PluginConfig::GetBool(const std::string& key, bool default_value) const {
  const std::string* value = Find(key);
  if (value == nullptr) return default_value;
  return ParseBool(key, *value);
}

std::vector<std::string> PluginConfig::UnusedKeys() const {
  std::vector<std::string> unused;
  for (const auto& [key, value] : values_) {
    if (used_keys_.count(key) == 0) unused.push_back(key);
  }
  return unused;
}

Status PluginConfig::CheckAllKeysUsed() const {
  const std::vector<std::string> unused = UnusedKeys();
  if (unused.empty()) return Status::Ok();
  std::string message = "unknown config keys (never read):";
  for (std::size_t k = 0; k < unused.size(); ++k) {
    message += (k == 0 ? " '" : ", '") + unused[k] + "'";
  }
  return InvalidArgumentError(message);
}

std::string PluginConfig::ToString() const {
  std::string text;
  for (const auto& [key, value] : values_) text += key + "=" + value + "\n";
  return text;
}

}  // namespace oasis
