// Test module: exports the ABI version but not oasis_register_plugins.
#include "oasis/plugins/plugin_abi.h"

extern "C" int oasis_plugin_abi_version() { return oasis::kOasisPluginAbiVersion; }
