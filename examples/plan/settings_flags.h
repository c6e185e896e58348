// One command-line flag per ActiveSlamSettings key: the flags are made from the settings' own key
// table (ActiveSlamSettings::Keys()), so a program's flags have the settings' names, help texts and
// defaults, and a new setting is a new flag with nothing else written.
#pragma once

#include <map>
#include <string>

#include "oasis/base/status.h"
#include "oasis/plugins/active_slam_settings.h"

namespace oasis::plan {

// Registers a string flag per settings key (help: its documentation; default: its default, or
// `program_defaults[key]` where the program has its own), and one per key of earlier releases
// (ActiveSlamSettings::RenamedKeys). Call once, before gflags::ParseCommandLineFlags.
void RegisterSettingsFlags(const std::map<std::string, std::string>& program_defaults = {});

// The flags given on the command line (those not at their registered default), as config
// values. InvalidArgument naming the flag for a value a config cannot hold (a line break).
StatusOr<PluginConfig> SettingsFlagsGiven();

}  // namespace oasis::plan
