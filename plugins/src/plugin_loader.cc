#include "oasis/plugins/plugin_loader.h"

#include <dlfcn.h>
#include <glog/logging.h>

#include <exception>
#include <filesystem>
#include <system_error>
#include <utility>

#include "oasis/plugins/plugin_abi.h"

namespace oasis {
namespace {

constexpr const char* kAbiVersionSymbol = "oasis_plugin_abi_version";
constexpr const char* kRegisterSymbol = "oasis_register_plugins";

using AbiVersionFunction = int (*)();
using RegisterFunction = const char* (*)(PluginRegistry*);

// An open dlopen handle, closed on destruction.
class SharedLibrary {
 public:
  SharedLibrary(void* handle, std::string path) : handle_(handle), path_(std::move(path)) {}
  ~SharedLibrary() {
    if (dlclose(handle_) != 0) {
      const char* error = dlerror();
      LOG(WARNING) << "dlclose of plugin module '" << path_
                   << "' failed: " << (error != nullptr ? error : "unknown error");
    }
  }
  SharedLibrary(const SharedLibrary&) = delete;
  SharedLibrary& operator=(const SharedLibrary&) = delete;

  // The address of `symbol`, or nullptr.
  void* Find(const char* symbol) const {
    dlerror();  // clear a stale error
    return dlsym(handle_, symbol);
  }

 private:
  void* handle_;
  std::string path_;
};

std::string Quoted(const std::string& path) { return "plugin module '" + path + "'"; }

}  // namespace

PluginLoader::~PluginLoader() = default;

Status PluginLoader::Load(const std::string& path, PluginRegistry* registry) {
  if (registry == nullptr) return InvalidArgumentError(Quoted(path) + ": null registry");
  if (path.find('/') != std::string::npos) {
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
      return NotFoundError(Quoted(path) + ": no such file");
    }
  }

  dlerror();
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* error = dlerror();
    return UnavailableError("cannot load " + Quoted(path) + ": " +
                            (error != nullptr ? error : "unknown dlopen error"));
  }
  // Declared before `scratch` so that the module outlives the factories it registers there.
  const auto library = std::make_shared<const SharedLibrary>(handle, path);

  const auto abi_version = reinterpret_cast<AbiVersionFunction>(library->Find(kAbiVersionSymbol));
  if (abi_version == nullptr) {
    return UnavailableError(Quoted(path) + " does not export " + kAbiVersionSymbol +
                            " (not an oasis plugin module? see OASIS_DECLARE_PLUGIN_MODULE)");
  }
  int module_version = 0;
  try {
    module_version = abi_version();
  } catch (...) {
    return UnavailableError(Quoted(path) + ": " + kAbiVersionSymbol + " threw");
  }
  if (module_version != kOasisPluginAbiVersion) {
    return UnavailableError(
        Quoted(path) + " has plugin ABI version " + std::to_string(module_version) +
        ", but this oasis has plugin ABI version " + std::to_string(kOasisPluginAbiVersion) +
        "; rebuild the module against this oasis");
  }
  const auto register_plugins = reinterpret_cast<RegisterFunction>(library->Find(kRegisterSymbol));
  if (register_plugins == nullptr) {
    return UnavailableError(Quoted(path) + " does not export " + kRegisterSymbol +
                            " (see OASIS_DECLARE_PLUGIN_MODULE)");
  }

  PluginRegistry scratch;
  try {
    const char* error = register_plugins(&scratch);
    if (error != nullptr) {
      return InternalError(Quoted(path) + ": " + kRegisterSymbol + " failed: " + error);
    }
  } catch (const std::exception& error) {
    return InternalError(Quoted(path) + ": " + kRegisterSymbol + " threw: " + error.what());
  } catch (...) {
    return InternalError(Quoted(path) + ": " + kRegisterSymbol + " threw a non-std::exception");
  }
  for (const auto& [name, entry] : scratch.entries_) {
    if (registry->Contains(name)) {
      return AlreadyExistsError(Quoted(path) + " registers plugin '" + name +
                                "', which is already registered");
    }
  }
  for (auto& [name, entry] : scratch.entries_) {
    // Cannot fail: names are unique and non-empty, factories non-empty (checked above and by
    // the scratch registry).
    const Status status = registry->RegisterWithKeepAlive(name, std::move(entry.factory), library);
    if (!status.ok()) return status.WithContext(Quoted(path));
  }
  if (scratch.entries_.empty()) LOG(WARNING) << Quoted(path) << " registered no plugins";
  module_paths_.push_back(path);
  modules_.push_back(library);
  return Status::Ok();
}

}  // namespace oasis
