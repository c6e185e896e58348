// Test module: claims the next plugin ABI version; its registration must never run.
#include <cstdlib>

#include "oasis/plugins/plugin_abi.h"

extern "C" int oasis_plugin_abi_version() { return oasis::kOasisPluginAbiVersion + 1; }

extern "C" const char* oasis_register_plugins(oasis::PluginRegistry*) {
  std::abort();  // the loader must refuse the module before calling this
}
