#include "oasis/plugins/plugin_registry.h"

#include <exception>
#include <utility>

namespace oasis {

Status PluginRegistry::Register(const std::string& name, PluginFactory factory) {
  return RegisterWithKeepAlive(name, std::move(factory), nullptr);
}

Status PluginRegistry::RegisterWithKeepAlive(const std::string& name, PluginFactory factory,
                                             std::shared_ptr<const void> keep_alive) {
  if (name.empty()) return InvalidArgumentError("plugin name is empty");
  if (!factory) return InvalidArgumentError("plugin '" + name + "': factory is empty");
  if (Contains(name)) return AlreadyExistsError("plugin '" + name + "' is already registered");
  Entry& entry = entries_[name];
  entry.keep_alive = std::move(keep_alive);
  entry.factory = std::move(factory);
  return Status::Ok();
}

StatusOr<PluginPtr> PluginRegistry::Create(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string registered;
    for (const auto& [known, entry] : entries_) {
      registered += (registered.empty() ? "" : ", ") + known;
    }
    return NotFoundError("no plugin '" + name +
                         "' (registered: " + (registered.empty() ? "none" : registered) + ")");
  }
  std::unique_ptr<Plugin> plugin;
  try {
    plugin = it->second.factory();
  } catch (const std::exception& error) {
    return InternalError("plugin '" + name + "': factory threw: " + error.what());
  } catch (...) {
    return InternalError("plugin '" + name + "': factory threw a non-std::exception");
  }
  if (plugin == nullptr) return InternalError("plugin '" + name + "': factory returned null");
  return PluginPtr(plugin.release(), PluginDeleter(it->second.keep_alive));
}

std::vector<std::string> PluginRegistry::names() const {
  std::vector<std::string> names;
  names.reserve(entries_.size());
  for (const auto& [name, entry] : entries_) names.push_back(name);
  return names;
}

}  // namespace oasis
