// PluginHost: owns plugin instances, drives their lifecycle (plugin.h) and hands them each new
// snapshot; a failing plugin is disabled and the others go on.
//
//   PluginHost host;
//   OASIS_RETURN_IF_ERROR(host.Add(std::move(plugin), config));   // Initialize
//   OASIS_RETURN_IF_ERROR(host.StartAll());
//   for (each optimization) host.Dispatch(*graph.TakeSnapshot());  // OnSnapshot
//   OASIS_RETURN_IF_ERROR(host.StopAll());
//
// Isolation: every call into a plugin is guarded; a non-OK Status, a std::exception or any other
// exception disables that plugin, records "<call>: <reason>" as its failure, logs it (glog,
// ERROR) and continues with the next plugin. A disabled plugin receives no further calls and is
// destroyed with the host. Plugins are called in the order they were added (Stop in reverse).
// Not thread-safe: call from one thread (the one that dispatches snapshots).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "oasis/core/information_snapshot.h"
#include "oasis/base/status.h"
#include "oasis/plugins/plugin.h"
#include "oasis/plugins/plugin_config.h"

namespace oasis {

// What the host knows of one plugin.
struct PluginState {
  std::string name;
  // False once a call failed; `failure` then says which call and why.
  bool enabled = true;
  // Between a successful Start and Stop.
  bool running = false;
  std::string failure;
  // Snapshots whose OnSnapshot returned OK.
  std::int64_t snapshots_delivered = 0;

  // One line: "counter: running, 12 snapshots" or "counter: disabled (OnSnapshot: boom), 3
  // snapshots".
  std::string ToString() const;
};

class PluginHost {
 public:
  PluginHost() = default;
  // Stops the running plugins (as StopAll, errors logged), then destroys all plugins in reverse
  // order of adding.
  ~PluginHost();
  PluginHost(const PluginHost&) = delete;
  PluginHost& operator=(const PluginHost&) = delete;

  // Initializes the plugin with a copy of `config` and keeps it. Refused (the plugin is
  // destroyed) with: InvalidArgument for a null plugin or an empty name(), or when Initialize
  // left a config key unread ("plugin 'x': unknown config keys (never read): 'rat'");
  // AlreadyExists for a name already in the host; FailedPrecondition after StartAll (add
  // plugins first); the plugin's own error, prefixed "plugin 'x': Initialize: ", when Initialize
  // fails or throws (Internal with the exception's text).
  Status Add(PluginPtr plugin, const PluginConfig& config);

  // Starts every enabled plugin that is not running. A plugin whose Start fails is disabled and
  // the others are still started; returns the first such failure ("plugin 'x': Start: ..."), or
  // OK.
  Status StartAll();

  // Calls OnSnapshot of every enabled, running plugin; failures disable the plugin (see above).
  // A null snapshot is not delivered (logged as a warning).
  void Dispatch(std::shared_ptr<const InformationSnapshot> snapshot);

  // Stops every running plugin, in reverse order of adding. A plugin whose Stop fails is
  // disabled; returns the first failure, or OK. StartAll may be called again afterwards.
  Status StopAll();

  int num_plugins() const { return static_cast<int>(entries_.size()); }
  int num_enabled() const;
  // In order of adding.
  std::vector<PluginState> states() const;

  // The plugin named `name` (enabled or not), or nullptr. Owned by the host.
  Plugin* FindPlugin(const std::string& name);
  const Plugin* FindPlugin(const std::string& name) const;
  // The plugin named `name` as a T (dynamic_cast), or nullptr when absent or of another type.
  template <typename T>
  T* Find(const std::string& name) {
    return dynamic_cast<T*>(FindPlugin(name));
  }
  template <typename T>
  const T* Find(const std::string& name) const {
    return dynamic_cast<const T*>(FindPlugin(name));
  }

 private:
  struct Entry {
    PluginPtr plugin;
    PluginState state;
  };

  // Records `status` (from `call`) as the entry's failure, disables it and logs it.
  void Disable(Entry* entry, const char* call, const Status& status);
  // Stops the entry if running; returns its Stop failure (prefixed with the name), or OK.
  Status StopEntry(Entry* entry);

  std::vector<Entry> entries_;
  // True between StartAll and StopAll.
  bool started_ = false;
};

}  // namespace oasis
