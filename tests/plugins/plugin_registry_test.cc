#include "oasis/plugins/plugin_registry.h"

#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace oasis {
namespace {

// A plugin that sets *destroyed when deleted.
class NamedPlugin : public Plugin {
 public:
  explicit NamedPlugin(std::string name, bool* destroyed = nullptr)
      : name_(std::move(name)), destroyed_(destroyed) {}
  ~NamedPlugin() override {
    if (destroyed_ != nullptr) *destroyed_ = true;
  }
  std::string name() const override { return name_; }
  Status Initialize(const PluginConfig&) override { return Status::Ok(); }
  Status Start() override { return Status::Ok(); }
  Status OnSnapshot(std::shared_ptr<const InformationSnapshot>) override { return Status::Ok(); }
  Status Stop() override { return Status::Ok(); }

 private:
  std::string name_;
  bool* destroyed_;
};

PluginFactory FactoryOf(const std::string& name) {
  return [name] { return std::make_unique<NamedPlugin>(name); };
}

TEST(PluginRegistryTest, RegisterAndCreateNewInstances) {
  PluginRegistry registry;
  ASSERT_TRUE(registry.Register("alpha", FactoryOf("alpha")).ok());
  EXPECT_TRUE(registry.Contains("alpha"));
  EXPECT_EQ(registry.size(), 1);

  StatusOr<PluginPtr> first = registry.Create("alpha");
  StatusOr<PluginPtr> second = registry.Create("alpha");
  ASSERT_TRUE(first.ok()) << first.status().ToString();
  ASSERT_TRUE(second.ok()) << second.status().ToString();
  EXPECT_EQ((*first)->name(), "alpha");
  EXPECT_NE(first->get(), second->get());
}

TEST(PluginRegistryTest, DuplicateNameIsAlreadyExistsAndKeepsTheFirst) {
  PluginRegistry registry;
  ASSERT_TRUE(registry.Register("alpha", FactoryOf("first")).ok());
  const Status status = registry.Register("alpha", FactoryOf("second"));
  EXPECT_EQ(status.code(), StatusCode::kAlreadyExists);
  EXPECT_EQ(status.message(), "plugin 'alpha' is already registered");
  StatusOr<PluginPtr> plugin = registry.Create("alpha");
  ASSERT_TRUE(plugin.ok());
  EXPECT_EQ((*plugin)->name(), "first");
}

TEST(PluginRegistryTest, UnknownNameListsTheRegisteredNames) {
  PluginRegistry registry;
  StatusOr<PluginPtr> plugin = registry.Create("active_slam");
  ASSERT_FALSE(plugin.ok());
  EXPECT_EQ(plugin.status().code(), StatusCode::kNotFound);
  EXPECT_EQ(plugin.status().message(), "no plugin 'active_slam' (registered: none)");

  ASSERT_TRUE(registry.Register("beta", FactoryOf("beta")).ok());
  ASSERT_TRUE(registry.Register("alpha", FactoryOf("alpha")).ok());
  plugin = registry.Create("active_slma");
  ASSERT_FALSE(plugin.ok());
  EXPECT_EQ(plugin.status().message(), "no plugin 'active_slma' (registered: alpha, beta)");
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"alpha", "beta"}));
}

TEST(PluginRegistryTest, EmptyNameOrFactoryIsInvalid) {
  PluginRegistry registry;
  Status status = registry.Register("", FactoryOf("x"));
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "plugin name is empty");
  status = registry.Register("x", PluginFactory());
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "plugin 'x': factory is empty");
  EXPECT_EQ(registry.size(), 0);
}

TEST(PluginRegistryTest, FactoryFailuresAreInternal) {
  PluginRegistry registry;
  ASSERT_TRUE(registry
                  .Register("thrower",
                            []() -> std::unique_ptr<Plugin> {
                              throw std::runtime_error("out of licenses");
                            })
                  .ok());
  ASSERT_TRUE(registry.Register("int_thrower", []() -> std::unique_ptr<Plugin> { throw 7; }).ok());
  ASSERT_TRUE(registry.Register("null", [] { return std::unique_ptr<Plugin>(); }).ok());

  StatusOr<PluginPtr> plugin = registry.Create("thrower");
  EXPECT_EQ(plugin.status().code(), StatusCode::kInternal);
  EXPECT_EQ(plugin.status().message(), "plugin 'thrower': factory threw: out of licenses");
  plugin = registry.Create("int_thrower");
  EXPECT_EQ(plugin.status().message(), "plugin 'int_thrower': factory threw a non-std::exception");
  plugin = registry.Create("null");
  EXPECT_EQ(plugin.status().message(), "plugin 'null': factory returned null");
}

TEST(PluginRegistryTest, CreatedPluginOutlivesTheRegistry) {
  bool destroyed = false;
  PluginPtr plugin;
  {
    PluginRegistry registry;
    ASSERT_TRUE(
        registry
            .Register("alpha",
                      [&destroyed] { return std::make_unique<NamedPlugin>("alpha", &destroyed); })
            .ok());
    StatusOr<PluginPtr> created = registry.Create("alpha");
    ASSERT_TRUE(created.ok());
    plugin = std::move(created).value();
  }
  EXPECT_FALSE(destroyed);
  EXPECT_EQ(plugin->name(), "alpha");
  plugin.reset();
  EXPECT_TRUE(destroyed);
}

TEST(PluginRegistryTest, PluginPtrConvertsFromUniquePtr) {
  bool destroyed = false;
  {
    PluginPtr plugin = std::make_unique<NamedPlugin>("direct", &destroyed);
    EXPECT_EQ(plugin->name(), "direct");
  }
  EXPECT_TRUE(destroyed);
}

TEST(PluginRegistryTest, RegisterBuiltinPlugins) {
  EXPECT_EQ(RegisterBuiltinPlugins(nullptr).code(), StatusCode::kInvalidArgument);
  PluginRegistry registry;
  EXPECT_TRUE(RegisterBuiltinPlugins(&registry).ok());
  for (const std::string& name : registry.names()) {
    StatusOr<PluginPtr> plugin = registry.Create(name);
    EXPECT_TRUE(plugin.ok()) << plugin.status().ToString();
  }
}

}  // namespace
}  // namespace oasis
