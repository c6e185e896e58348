#include "oasis/plugins/plugin_registry.h"

#include "oasis/plugins/active_slam_plugin.h"

namespace oasis {

Status RegisterBuiltinPlugins(PluginRegistry* registry) {
  if (registry == nullptr) return InvalidArgumentError("RegisterBuiltinPlugins: null registry");
  return registry->Register(ActiveSlamPlugin::kName,
                            [] { return std::make_unique<ActiveSlamPlugin>(); });
}

}  // namespace oasis
