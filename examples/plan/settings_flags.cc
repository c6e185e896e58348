#include "settings_flags.h"

#include <gflags/gflags.h>

#include <deque>
#include <memory>

namespace oasis::plan {
namespace {

// gflags keeps pointers to a flag's name, help and storage for the life of the program. A
// setting is a string flag, so numbers reach the settings as typed (exactly), or a bool flag.
struct FlagStorage {
  std::string name, help, current, default_value;
  bool bool_current = false, bool_default = false;
};
std::deque<FlagStorage>& Storage() {
  static std::deque<FlagStorage> storage;
  return storage;
}

void Register(std::string name, std::string help, std::string default_value, bool is_bool) {
  FlagStorage& flag = Storage().emplace_back();
  flag.name = std::move(name);
  flag.help = std::move(help);
  flag.current = flag.default_value = std::move(default_value);
  static std::deque<std::unique_ptr<gflags::FlagRegisterer>> registerers;
  if (is_bool) {
    flag.bool_current = flag.bool_default = flag.default_value == "true";
    registerers.push_back(std::make_unique<gflags::FlagRegisterer>(
        flag.name.c_str(), flag.help.c_str(), __FILE__, &flag.bool_current, &flag.bool_default));
  } else {
    registerers.push_back(std::make_unique<gflags::FlagRegisterer>(
        flag.name.c_str(), flag.help.c_str(), __FILE__, &flag.current, &flag.default_value));
  }
}

}  // namespace

void RegisterSettingsFlags(const std::map<std::string, std::string>& program_defaults) {
  for (const ActiveSlamSettings::Key& key : ActiveSlamSettings::Keys()) {
    const auto program_default = program_defaults.find(key.name);
    Register(key.name, key.doc,
             program_default != program_defaults.end() ? program_default->second
                                                        : key.default_value,
             key.is_bool);
  }
  for (const auto& [old_key, new_key] : ActiveSlamSettings::RenamedKeys()) {
    Register(old_key, std::string("deprecated: use --") + new_key, "", false);
  }
}

StatusOr<PluginConfig> SettingsFlagsGiven() {
  PluginConfig config;
  for (const FlagStorage& flag : Storage()) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(flag.name.c_str(), &info) || info.is_default) continue;
    const Status set = config.Set(flag.name, info.current_value);
    if (!set.ok()) return set.WithContext("--" + flag.name);
  }
  return config;
}

}  // namespace oasis::plan
