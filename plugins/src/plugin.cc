#include "oasis/plugins/plugin.h"

namespace oasis {

// Out of line: Plugin's vtable and type_info live in oasis::plugins, shared by all modules.
Plugin::~Plugin() = default;

void PluginDeleter::operator()(Plugin* plugin) {
  delete plugin;  // runs the module's destructor while the module is still mapped
  keep_alive_.reset();
}

}  // namespace oasis
