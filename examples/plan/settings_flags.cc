#include "settings_flags.h"

#include <gflags/gflags.h>

#include <deque>
#include <memory>

namespace oasis::plan {
namespace {

// gflags keeps pointers to a flag's name, help and storage for the life of the program.
struct FlagStorage {
  std::string name, help, current, default_value;
};
std::deque<FlagStorage>& Storage() {
  static std::deque<FlagStorage> storage;
  return storage;
}

void Register(std::string name, std::string help, std::string default_value) {
  FlagStorage& flag = Storage().emplace_back();
  flag.name = std::move(name);
  flag.help = std::move(help);
  flag.current = flag.default_value = std::move(default_value);
  static std::deque<std::unique_ptr<gflags::FlagRegisterer>> registerers;
  registerers.push_back(std::make_unique<gflags::FlagRegisterer>(
      flag.name.c_str(), flag.help.c_str(), __FILE__, &flag.current, &flag.default_value));
}

}  // namespace

void RegisterSettingsFlags(const std::map<std::string, std::string>& program_defaults) {
  for (const ActiveSlamSettings::Key& key : ActiveSlamSettings::Keys()) {
    const auto program_default = program_defaults.find(key.name);
    Register(key.name, key.doc,
             program_default != program_defaults.end() ? program_default->second
                                                        : key.default_value);
  }
  for (const auto& [old_key, new_key] : ActiveSlamSettings::RenamedKeys()) {
    Register(old_key, std::string("deprecated: use --") + new_key, "");
  }
}

PluginConfig SettingsFlagsGiven(const std::map<std::string, std::string>& exclude) {
  PluginConfig config;
  for (const FlagStorage& flag : Storage()) {
    gflags::CommandLineFlagInfo info;
    if (exclude.count(flag.name) > 0 || !gflags::GetCommandLineFlagInfo(flag.name.c_str(), &info) ||
        info.is_default) {
      continue;
    }
    // Flag names are config keys; a value with a line break cannot come from one argument.
    if (!config.Set(flag.name, info.current_value).ok()) continue;
  }
  return config;
}

}  // namespace oasis::plan
