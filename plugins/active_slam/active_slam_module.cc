// The active SLAM plugin as a loadable module (liboasis_active_slam_plugin.so) for PluginLoader;
// the same plugin is also linked into oasis::plugins and registered by RegisterBuiltinPlugins.
#include "oasis/plugins/active_slam_plugin.h"
#include "oasis/plugins/plugin_abi.h"

namespace {

oasis::Status RegisterActiveSlam(oasis::PluginRegistry* registry) {
  return registry->Register(oasis::ActiveSlamPlugin::kName,
                            [] { return std::make_unique<oasis::ActiveSlamPlugin>(); });
}

}  // namespace

OASIS_DECLARE_PLUGIN_MODULE(RegisterActiveSlam)
