// PluginRegistry: plugin factories by name, registered explicitly.
//
//   PluginRegistry registry;
//   OASIS_RETURN_IF_ERROR(RegisterBuiltinPlugins(&registry));
//   OASIS_RETURN_IF_ERROR(loader.Load("libmy_plugins.so", &registry));   // plugin_loader.h
//   OASIS_ASSIGN_OR_RETURN(PluginPtr plugin, registry.Create("active_slam"));
//
// No static initializers: they are dropped when a library is linked statically, so every
// plugin is registered by a call (RegisterBuiltinPlugins for the built-in ones, a module's
// oasis_register_plugins for shared-library ones). A factory registered by a loaded module keeps
// that module mapped while the registry holds it, and so does every plugin it creates.
// Not thread-safe.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "oasis/base/status.h"
#include "oasis/plugins/plugin.h"

namespace oasis {

// Makes a new plugin instance; may throw (Create reports it).
using PluginFactory = std::function<std::unique_ptr<Plugin>()>;

class PluginRegistry {
 public:
  PluginRegistry() = default;
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;
  PluginRegistry(PluginRegistry&&) = default;
  PluginRegistry& operator=(PluginRegistry&&) = default;

  // InvalidArgument for an empty name or an empty factory; AlreadyExists "plugin 'x' is already
  // registered" for a repeated name.
  Status Register(const std::string& name, PluginFactory factory);

  // A new instance of the plugin registered as `name`. NotFound "no plugin 'x' (registered: a,
  // b)"; Internal when the factory throws (with the exception's text) or returns null.
  StatusOr<PluginPtr> Create(const std::string& name) const;

  bool Contains(const std::string& name) const { return entries_.count(name) > 0; }
  // Registered names, sorted.
  std::vector<std::string> names() const;
  int size() const { return static_cast<int>(entries_.size()); }

 private:
  friend class PluginLoader;

  struct Entry {
    // Declared first so it is destroyed last: the factory's code may live in the module.
    std::shared_ptr<const void> keep_alive;
    PluginFactory factory;
  };

  // Register, keeping `keep_alive` (a module handle) while the entry and its plugins live.
  Status RegisterWithKeepAlive(const std::string& name, PluginFactory factory,
                               std::shared_ptr<const void> keep_alive);

  std::map<std::string, Entry> entries_;
};

// Registers the plugins linked into oasis::plugins (the active SLAM plugin). InvalidArgument for
// a null registry; AlreadyExists when one of them is already registered.
Status RegisterBuiltinPlugins(PluginRegistry* registry);

}  // namespace oasis
