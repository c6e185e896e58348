// The binary interface between oasis and a shared library of plugins (a "plugin module").
//
// A module exports two C functions, found by PluginLoader with dlsym:
//
//   int oasis_plugin_abi_version();
//       returns kOasisPluginAbiVersion as compiled into the module; the loader refuses a module
//       whose number differs from its own, before calling anything else in it.
//   const char* oasis_register_plugins(oasis::PluginRegistry* registry);
//       registers the module's plugins; returns nullptr on success, or an error message that
//       stays valid while the module is loaded.
//
// OASIS_DECLARE_PLUGIN_MODULE defines both from a registration function:
//
//   oasis::Status RegisterMyPlugins(oasis::PluginRegistry* registry) {
//     return registry->Register("my_plugin", [] { return std::make_unique<MyPlugin>(); });
//   }
//   OASIS_DECLARE_PLUGIN_MODULE(RegisterMyPlugins)
//
// The C names avoid C++ name mangling only: the module and oasis still share C++ types
// (Plugin, PluginRegistry, InformationSnapshot, std::string), so build the module with the same
// compiler and standard library as oasis. kOasisPluginAbiVersion changes whenever those types'
// layout or virtual functions change.
#pragma once

#include <string>

#include "oasis/base/status.h"
#include "oasis/plugins/plugin_registry.h"

namespace oasis {

inline constexpr int kOasisPluginAbiVersion = 1;

}  // namespace oasis

// Keeps the two functions visible when the module is built with -fvisibility=hidden.
#define OASIS_PLUGIN_EXPORT __attribute__((visibility("default")))

extern "C" {
OASIS_PLUGIN_EXPORT int oasis_plugin_abi_version();
OASIS_PLUGIN_EXPORT const char* oasis_register_plugins(oasis::PluginRegistry* registry);
}

// Defines oasis_plugin_abi_version and oasis_register_plugins; `register_function` is callable
// as oasis::Status(oasis::PluginRegistry*). Use once per module, at global scope.
#define OASIS_DECLARE_PLUGIN_MODULE(register_function)                           \
  extern "C" OASIS_PLUGIN_EXPORT int oasis_plugin_abi_version() {                \
    return ::oasis::kOasisPluginAbiVersion;                                      \
  }                                                                              \
  extern "C" OASIS_PLUGIN_EXPORT const char* oasis_register_plugins(             \
      ::oasis::PluginRegistry* registry) {                                       \
    static std::string oasis_register_error;                                     \
    const ::oasis::Status oasis_register_status = (register_function)(registry); \
    if (oasis_register_status.ok()) return nullptr;                              \
    oasis_register_error = oasis_register_status.ToString();                     \
    return oasis_register_error.c_str();                                         \
  }
