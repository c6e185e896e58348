#include "oasis/plugins/plugin_host.h"

#include <glog/logging.h>

#include <exception>
#include <utility>

namespace oasis {
namespace {

// Runs `call` (returning Status), turning an exception into Internal with its text.
template <typename Call>
Status Guarded(Call&& call) {
  try {
    return call();
  } catch (const std::exception& error) {
    return InternalError(std::string("threw: ") + error.what());
  } catch (...) {
    return InternalError("threw a non-std::exception");
  }
}

std::string Prefix(const std::string& name, const char* call) {
  return "plugin '" + name + "': " + call;
}

}  // namespace

std::string PluginState::ToString() const {
  std::string text = name + ": ";
  if (!enabled) {
    text += "disabled (" + failure + ")";
  } else {
    text += running ? "running" : "stopped";
  }
  return text + ", " + std::to_string(snapshots_delivered) + " snapshots";
}

PluginHost::~PluginHost() {
  const Status status = StopAll();
  if (!status.ok()) LOG(ERROR) << "PluginHost: " << status.message();
  while (!entries_.empty()) entries_.pop_back();
}

Status PluginHost::Add(PluginPtr plugin, const PluginConfig& config) {
  if (plugin == nullptr) return InvalidArgumentError("PluginHost::Add: null plugin");
  std::string name;
  const Status named = Guarded([&] {
    name = plugin->name();
    return Status::Ok();
  });
  if (!named.ok()) return named.WithContext("PluginHost::Add: name()");
  if (name.empty()) return InvalidArgumentError("PluginHost::Add: plugin name is empty");
  if (FindPlugin(name) != nullptr) {
    return AlreadyExistsError("plugin '" + name + "' is already in the host");
  }
  if (started_) {
    return FailedPreconditionError("plugin '" + name +
                                   "': cannot add after StartAll (add plugins first)");
  }
  const PluginConfig own_config = config;
  const Status initialized = Guarded([&] { return plugin->Initialize(own_config); });
  if (!initialized.ok()) return initialized.WithContext(Prefix(name, "Initialize"));
  const Status used = own_config.CheckAllKeysUsed();
  if (!used.ok()) return used.WithContext("plugin '" + name + "'");
  Entry entry;
  entry.plugin = std::move(plugin);
  entry.state.name = name;
  entries_.push_back(std::move(entry));
  return Status::Ok();
}

void PluginHost::Disable(Entry* entry, const char* call, const Status& status) {
  entry->state.enabled = false;
  entry->state.running = false;
  entry->state.failure = std::string(call) + ": " + status.ToString();
  LOG(ERROR) << "plugin '" << entry->state.name << "' disabled: " << entry->state.failure;
}

Status PluginHost::StartAll() {
  started_ = true;
  Status first_failure;
  for (Entry& entry : entries_) {
    if (!entry.state.enabled || entry.state.running) continue;
    const Status status = Guarded([&] { return entry.plugin->Start(); });
    if (!status.ok()) {
      Disable(&entry, "Start", status);
      if (first_failure.ok()) first_failure = status.WithContext(Prefix(entry.state.name, "Start"));
      continue;
    }
    entry.state.running = true;
  }
  return first_failure;
}

void PluginHost::Dispatch(std::shared_ptr<const InformationSnapshot> snapshot) {
  if (snapshot == nullptr) {
    LOG(WARNING) << "PluginHost::Dispatch: null snapshot not delivered";
    return;
  }
  for (Entry& entry : entries_) {
    if (!entry.state.enabled || !entry.state.running) continue;
    const Status status = Guarded([&] { return entry.plugin->OnSnapshot(snapshot); });
    if (!status.ok()) {
      Disable(&entry, "OnSnapshot", status);
      continue;
    }
    ++entry.state.snapshots_delivered;
  }
}

Status PluginHost::StopEntry(Entry* entry) {
  if (!entry->state.enabled || !entry->state.running) return Status::Ok();
  const Status status = Guarded([&] { return entry->plugin->Stop(); });
  if (!status.ok()) {
    Disable(entry, "Stop", status);
    return status.WithContext(Prefix(entry->state.name, "Stop"));
  }
  entry->state.running = false;
  return Status::Ok();
}

Status PluginHost::StopAll() {
  started_ = false;
  Status first_failure;
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
    const Status status = StopEntry(&*it);
    if (!status.ok() && first_failure.ok()) first_failure = status;
  }
  return first_failure;
}

int PluginHost::num_enabled() const {
  int count = 0;
  for (const Entry& entry : entries_) count += entry.state.enabled ? 1 : 0;
  return count;
}

std::vector<PluginState> PluginHost::states() const {
  std::vector<PluginState> states;
  states.reserve(entries_.size());
  for (const Entry& entry : entries_) states.push_back(entry.state);
  return states;
}

Plugin* PluginHost::FindPlugin(const std::string& name) {
  for (Entry& entry : entries_) {
    if (entry.state.name == name) return entry.plugin.get();
  }
  return nullptr;
}

const Plugin* PluginHost::FindPlugin(const std::string& name) const {
  for (const Entry& entry : entries_) {
    if (entry.state.name == name) return entry.plugin.get();
  }
  return nullptr;
}

}  // namespace oasis
