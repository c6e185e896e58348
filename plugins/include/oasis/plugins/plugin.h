// Plugin: a component that consumes the backend's information snapshots (e.g. the active SLAM
// planner), with fuse's lifecycle without ROS:
//
//   Initialize(config) ──> Start() ──> OnSnapshot(snapshot) … ──> Stop() ──> (Start() again …)
//
// PluginHost (plugin_host.h) drives the lifecycle from one thread: it never calls OnSnapshot
// outside Start … Stop, and calls nothing more on a plugin that failed. A plugin reports failure
// by a non-OK Status or by throwing; the host disables that plugin only and the backend goes on.
// The destructor may run in any state (also after Initialize without Start) and must not throw.
//
// Plugins see the backend only through InformationSnapshot (Eigen only): no Ceres header is
// needed to write one. Register a plugin type with PluginRegistry (plugin_registry.h); a shared
// library of plugins exports the two functions of plugin_abi.h.
#pragma once

#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "oasis/core/information_snapshot.h"
#include "oasis/base/status.h"
#include "oasis/plugins/plugin_config.h"

namespace oasis {

class Plugin {
 public:
  virtual ~Plugin();

  // The instance's name, unique within a host (usually the name it was registered under).
  virtual std::string name() const = 0;

  // Reads the configuration; called once, before Start. Read every key here: the host refuses
  // the plugin when a key was not read (a typo) or when this returns an error.
  virtual Status Initialize(const PluginConfig& config) = 0;

  // Begins work (threads, files). An error disables the plugin.
  virtual Status Start() = 0;

  // Receives each new snapshot, never null, in the order the backend took them. The snapshot is
  // immutable and may be kept. An error or exception disables the plugin.
  virtual Status OnSnapshot(std::shared_ptr<const InformationSnapshot> snapshot) = 0;

  // Ends work begun by Start. An error disables the plugin.
  virtual Status Stop() = 0;
};

// Deletes a plugin, then drops its keep-alive: for a plugin created from a shared-library module,
// the module's handle, so the module's code stays mapped until its last plugin is deleted.
// Converts implicitly from std::default_delete, so std::unique_ptr<MyPlugin> converts to
// PluginPtr.
class PluginDeleter {
 public:
  PluginDeleter() = default;
  explicit PluginDeleter(std::shared_ptr<const void> keep_alive)
      : keep_alive_(std::move(keep_alive)) {}
  template <typename T, typename = std::enable_if_t<std::is_convertible_v<T*, Plugin*>>>
  PluginDeleter(const std::default_delete<T>&) {}  // NOLINT: implicit by design

  // Deletes `plugin`, then releases the keep-alive (which may unload the module).
  void operator()(Plugin* plugin);

 private:
  std::shared_ptr<const void> keep_alive_;
};

// An owned plugin; deleting it may unload the module it came from. Replace one by move
// assignment, never by reset(raw pointer): the deleter, and with it the module, belongs to the
// old plugin.
using PluginPtr = std::unique_ptr<Plugin, PluginDeleter>;

}  // namespace oasis
