// Settings across the binding: a dict of config keys to values (numbers, bools, strings, lists)
// as a PluginConfig, each value as text that reads back exactly.
#pragma once

#include <pybind11/pybind11.h>

#include "oasis/plugins/plugin_config.h"

namespace oasis::python {

// ValueError for a key PluginConfig refuses.
PluginConfig ConfigFromDict(const pybind11::dict& values);

}  // namespace oasis::python
