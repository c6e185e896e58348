// PluginLoader: loads plugin modules (shared libraries, plugin_abi.h) and registers their
// plugins.
//
// Load opens the module with dlopen(RTLD_NOW | RTLD_LOCAL), checks its ABI version, then calls
// its oasis_register_plugins on a scratch registry and moves the factories into the caller's
// registry, all or none.
//
// Lifetime: a module stays mapped while anything that runs its code exists. The loader holds
// every module it loaded for its own lifetime; each factory it put into a registry, and each
// plugin created from such a factory (through PluginPtr's deleter), holds its module too. So
// loader, registry, host and plugins may be destroyed in any order; the module is closed when
// the last of them goes. One rule remains for module authors: a module must not hand out other
// objects with code in it (e.g. a std::function) that outlive its plugins and factories.
// Not thread-safe.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "oasis/base/status.h"
#include "oasis/plugins/plugin_registry.h"

namespace oasis {

class PluginLoader {
 public:
  PluginLoader() = default;
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;

  // Loads the module at `path` (a path with a '/' is a file; a bare name is searched as dlopen
  // does) and registers its plugins into `registry`. Errors, each naming the path; on any of them
  // the module is closed and `registry` is unchanged:
  //   InvalidArgument  null registry;
  //   NotFound         the file does not exist;
  //   Unavailable      dlopen fails (not a shared library, unresolved symbols; dlerror's text),
  //                    a required function is not exported (named), or the module's ABI version
  //                    differs ("... ABI version 2, but this oasis has ABI version 1");
  //   Internal         oasis_register_plugins reports an error or throws (its message);
  //   AlreadyExists    a plugin name the module registers is already in `registry`.
  Status Load(const std::string& path, PluginRegistry* registry);

  // Paths of the modules loaded so far, in load order.
  const std::vector<std::string>& module_paths() const { return module_paths_; }

 private:
  std::vector<std::string> module_paths_;
  // Handles of the loaded modules (type-erased; closed when the last holder releases them).
  std::vector<std::shared_ptr<const void>> modules_;
};

}  // namespace oasis
