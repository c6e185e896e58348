#include "oasis/plugins/plugin_loader.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "oasis/core/snapshot_builder.h"
#include "oasis/plugins/plugin_abi.h"
#include "oasis/plugins/plugin_host.h"

// Module paths, set by tests/plugins/modules/CMakeLists.txt.
#ifndef OASIS_TEST_PLUGINS_MODULE_PATH
#error "OASIS_TEST_PLUGINS_MODULE_PATH is not defined"
#endif

namespace oasis {
namespace {

const std::string kPluginsModule = OASIS_TEST_PLUGINS_MODULE_PATH;
const std::string kWrongAbiModule = OASIS_TEST_WRONG_ABI_MODULE_PATH;
const std::string kNoRegisterModule = OASIS_TEST_NO_REGISTER_MODULE_PATH;
const std::string kFailingRegisterModule = OASIS_TEST_FAILING_REGISTER_MODULE_PATH;

bool Contains(const Status& status, const std::string& text) {
  return status.message().find(text) != std::string::npos;
}

// Whether the dynamic linker has `path` mapped (without loading it).
bool IsLoaded(const std::string& path) {
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

std::shared_ptr<const InformationSnapshot> MakeSnapshot(int num_nodes) {
  SnapshotBuilder builder;
  for (int i = 0; i < num_nodes; ++i) {
    EXPECT_TRUE(builder.AddNode(i, Pose3()).ok());
    EXPECT_TRUE(builder.AddInformationBlock(i, i, Matrix6d::Identity()).ok());
  }
  StatusOr<std::shared_ptr<const InformationSnapshot>> snapshot = builder.Build();
  EXPECT_TRUE(snapshot.ok()) << snapshot.status().ToString();
  return snapshot.ok() ? *snapshot : nullptr;
}

TEST(PluginLoaderTest, LoadsAModuleAndRegistersItsPlugins) {
  ASSERT_FALSE(IsLoaded(kPluginsModule));
  PluginLoader loader;
  PluginRegistry registry;
  ASSERT_TRUE(registry.Register("local", [] { return std::unique_ptr<Plugin>(); }).ok());
  const Status status = loader.Load(kPluginsModule, &registry);
  ASSERT_TRUE(status.ok()) << status.ToString();
  EXPECT_TRUE(IsLoaded(kPluginsModule));
  EXPECT_EQ(registry.names(),
            (std::vector<std::string>{"local", "module_counter", "module_thrower"}));
  EXPECT_EQ(loader.module_paths(), (std::vector<std::string>{kPluginsModule}));

  StatusOr<PluginPtr> plugin = registry.Create("module_counter");
  ASSERT_TRUE(plugin.ok()) << plugin.status().ToString();
  EXPECT_EQ((*plugin)->name(), "module_counter");
}

TEST(PluginLoaderTest, HostIsolatesAModulePluginThatThrows) {
  PluginLoader loader;
  PluginRegistry registry;
  ASSERT_TRUE(loader.Load(kPluginsModule, &registry).ok());
  PluginHost host;
  for (const char* name : {"module_thrower", "module_counter"}) {
    StatusOr<PluginPtr> plugin = registry.Create(name);
    ASSERT_TRUE(plugin.ok()) << plugin.status().ToString();
    ASSERT_TRUE(host.Add(std::move(plugin).value(), PluginConfig()).ok());
  }
  ASSERT_TRUE(host.StartAll().ok());
  host.Dispatch(MakeSnapshot(2));
  host.Dispatch(MakeSnapshot(3));
  const std::vector<PluginState> states = host.states();
  EXPECT_FALSE(states[0].enabled);
  EXPECT_EQ(states[0].failure, "OnSnapshot: INTERNAL: threw: thrown inside the module");
  EXPECT_TRUE(states[1].enabled);
  EXPECT_EQ(states[1].snapshots_delivered, 2);
}

TEST(PluginLoaderTest, WrongAbiIsRefusedWithBothVersions) {
  PluginLoader loader;
  PluginRegistry registry;
  const Status status = loader.Load(kWrongAbiModule, &registry);
  EXPECT_EQ(status.code(), StatusCode::kUnavailable);
  EXPECT_EQ(status.message(), "plugin module '" + kWrongAbiModule + "' has plugin ABI version " +
                                  std::to_string(kOasisPluginAbiVersion + 1) +
                                  ", but this oasis has plugin ABI version " +
                                  std::to_string(kOasisPluginAbiVersion) +
                                  "; rebuild the module against this oasis");
  EXPECT_EQ(registry.size(), 0);
  EXPECT_TRUE(loader.module_paths().empty());
  EXPECT_FALSE(IsLoaded(kWrongAbiModule));  // the handle was closed
}

TEST(PluginLoaderTest, MissingRegisterFunctionIsNamed) {
  PluginLoader loader;
  PluginRegistry registry;
  const Status status = loader.Load(kNoRegisterModule, &registry);
  EXPECT_EQ(status.code(), StatusCode::kUnavailable);
  EXPECT_EQ(status.message(), "plugin module '" + kNoRegisterModule +
                                  "' does not export oasis_register_plugins (see "
                                  "OASIS_DECLARE_PLUGIN_MODULE)");
  EXPECT_FALSE(IsLoaded(kNoRegisterModule));
}

TEST(PluginLoaderTest, LibraryWithoutTheAbiFunctionIsRefused) {
  // liboasis_plugins itself is a shared library but not a plugin module.
  Dl_info info;
  ASSERT_NE(dladdr(reinterpret_cast<void*>(&RegisterBuiltinPlugins), &info), 0);
  const std::string library = info.dli_fname;
  ASSERT_NE(library.find("oasis_plugins"), std::string::npos) << library;
  PluginLoader loader;
  PluginRegistry registry;
  const Status status = loader.Load(library, &registry);
  EXPECT_EQ(status.code(), StatusCode::kUnavailable);
  EXPECT_EQ(status.message(), "plugin module '" + library +
                                  "' does not export oasis_plugin_abi_version (not an oasis "
                                  "plugin module? see OASIS_DECLARE_PLUGIN_MODULE)");
}

TEST(PluginLoaderTest, FileThatIsNotALibrary) {
  const std::string path = ::testing::TempDir() + "/plugin_loader_test_not_a_library.so";
  std::ofstream(path) << "not an ELF file\n";
  PluginLoader loader;
  PluginRegistry registry;
  const Status status = loader.Load(path, &registry);
  EXPECT_EQ(status.code(), StatusCode::kUnavailable);
  EXPECT_TRUE(Contains(status, "cannot load plugin module '" + path + "': ")) << status.ToString();
  EXPECT_TRUE(Contains(status, "ELF") || Contains(status, "too short")) << status.ToString();
}

TEST(PluginLoaderTest, MissingFileAndNullRegistry) {
  PluginLoader loader;
  PluginRegistry registry;
  const std::string path = ::testing::TempDir() + "/no_such_plugin_module.so";
  Status status = loader.Load(path, &registry);
  EXPECT_EQ(status.code(), StatusCode::kNotFound);
  EXPECT_EQ(status.message(), "plugin module '" + path + "': no such file");
  status = loader.Load("liboasis_no_such_plugin_module.so", &registry);  // searched by dlopen
  EXPECT_EQ(status.code(), StatusCode::kUnavailable);
  EXPECT_TRUE(Contains(status, "liboasis_no_such_plugin_module.so")) << status.ToString();
  status = loader.Load(kPluginsModule, nullptr);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(IsLoaded(kPluginsModule));
}

TEST(PluginLoaderTest, FailingRegistrationKeepsNothing) {
  PluginLoader loader;
  PluginRegistry registry;
  const Status status = loader.Load(kFailingRegisterModule, &registry);
  EXPECT_EQ(status.code(), StatusCode::kInternal);
  EXPECT_EQ(status.message(), "plugin module '" + kFailingRegisterModule +
                                  "': oasis_register_plugins failed: FAILED_PRECONDITION: the "
                                  "module's license file is missing");
  EXPECT_EQ(registry.size(), 0);
  EXPECT_FALSE(IsLoaded(kFailingRegisterModule));
}

TEST(PluginLoaderTest, NameConflictRegistersNone) {
  PluginLoader loader;
  PluginRegistry registry;
  ASSERT_TRUE(registry.Register("module_thrower", [] { return std::unique_ptr<Plugin>(); }).ok());
  Status status = loader.Load(kPluginsModule, &registry);
  EXPECT_EQ(status.code(), StatusCode::kAlreadyExists);
  EXPECT_EQ(status.message(), "plugin module '" + kPluginsModule +
                                  "' registers plugin 'module_thrower', which is already "
                                  "registered");
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"module_thrower"}));
  EXPECT_FALSE(IsLoaded(kPluginsModule));

  // The same module loads into a second registry, and only once into each.
  PluginRegistry first;
  PluginRegistry second;
  ASSERT_TRUE(loader.Load(kPluginsModule, &first).ok());
  ASSERT_TRUE(loader.Load(kPluginsModule, &second).ok());
  EXPECT_EQ(loader.Load(kPluginsModule, &second).code(), StatusCode::kAlreadyExists);
  EXPECT_EQ(second.size(), 2);
}

TEST(PluginLoaderTest, ModuleStaysLoadedWhileItsPluginsLive) {
  PluginPtr plugin;
  {
    PluginLoader loader;
    PluginRegistry registry;
    ASSERT_TRUE(loader.Load(kPluginsModule, &registry).ok());
    StatusOr<PluginPtr> created = registry.Create("module_counter");
    ASSERT_TRUE(created.ok());
    plugin = std::move(created).value();
  }  // loader and registry gone
  ASSERT_TRUE(IsLoaded(kPluginsModule));
  // The plugin's code, in the module, still runs.
  const StatusOr<PluginConfig> config = PluginConfig::Parse("name=renamed\n");
  ASSERT_TRUE(config.ok());
  ASSERT_TRUE(plugin->Initialize(*config).ok());
  EXPECT_EQ(plugin->name(), "renamed");
  EXPECT_TRUE(plugin->Start().ok());
  EXPECT_TRUE(plugin->OnSnapshot(MakeSnapshot(2)).ok());
  EXPECT_TRUE(plugin->Stop().ok());
  plugin.reset();
  EXPECT_FALSE(IsLoaded(kPluginsModule));  // the last holder closed it
}

TEST(PluginLoaderTest, RegistryAndLoaderEachKeepTheModule) {
  {
    auto registry = std::make_unique<PluginRegistry>();
    {
      PluginLoader loader;
      ASSERT_TRUE(loader.Load(kPluginsModule, registry.get()).ok());
    }
    EXPECT_TRUE(IsLoaded(kPluginsModule));  // the registry's factories hold it
    StatusOr<PluginPtr> plugin = registry->Create("module_counter");
    ASSERT_TRUE(plugin.ok());
    EXPECT_EQ((*plugin)->name(), "module_counter");
  }
  EXPECT_FALSE(IsLoaded(kPluginsModule));
  {
    PluginLoader loader;
    {
      PluginRegistry registry;
      ASSERT_TRUE(loader.Load(kPluginsModule, &registry).ok());
    }
    EXPECT_TRUE(IsLoaded(kPluginsModule));  // the loader holds it for its lifetime
  }
  EXPECT_FALSE(IsLoaded(kPluginsModule));
}

#ifdef OASIS_CUSTOM_PLUGIN_PATH
TEST(PluginLoaderTest, CustomPluginExampleRuns) {
  PluginLoader loader;
  PluginRegistry registry;
  const Status loaded = loader.Load(OASIS_CUSTOM_PLUGIN_PATH, &registry);
  ASSERT_TRUE(loaded.ok()) << loaded.ToString();
  ASSERT_EQ(registry.names(), (std::vector<std::string>{"snapshot_counter"}));

  PluginHost host;
  StatusOr<PluginPtr> plugin = registry.Create("snapshot_counter");
  ASSERT_TRUE(plugin.ok());
  const StatusOr<PluginConfig> bad = PluginConfig::Parse("log_every=0\n");
  ASSERT_TRUE(bad.ok());
  const Status refused = host.Add(std::move(plugin).value(), *bad);
  EXPECT_EQ(refused.message(),
            "plugin 'snapshot_counter': Initialize: log_every must be at least 1, got 0");

  plugin = registry.Create("snapshot_counter");
  ASSERT_TRUE(plugin.ok());
  const StatusOr<PluginConfig> config = PluginConfig::Parse("log_every=2\n");
  ASSERT_TRUE(config.ok());
  ASSERT_TRUE(host.Add(std::move(plugin).value(), *config).ok());
  ASSERT_TRUE(host.StartAll().ok());
  for (int i = 1; i <= 3; ++i) host.Dispatch(MakeSnapshot(i));
  ASSERT_TRUE(host.StopAll().ok());
  EXPECT_EQ(host.states()[0].ToString(), "snapshot_counter: stopped, 3 snapshots");
}
#endif

}  // namespace
}  // namespace oasis
