// Test module: two well-formed plugins, "module_counter" and "module_thrower".
#include <memory>
#include <stdexcept>
#include <string>

#include "oasis/plugins/plugin.h"
#include "oasis/plugins/plugin_abi.h"
#include "oasis/plugins/plugin_registry.h"

namespace {

// Counts snapshots; its name is "module_counter" unless the config sets "name".
class CounterPlugin : public oasis::Plugin {
 public:
  std::string name() const override { return name_; }
  oasis::Status Initialize(const oasis::PluginConfig& config) override {
    OASIS_ASSIGN_OR_RETURN(name_, config.GetString("name", "module_counter"));
    return oasis::Status::Ok();
  }
  oasis::Status Start() override { return oasis::Status::Ok(); }
  oasis::Status OnSnapshot(std::shared_ptr<const oasis::InformationSnapshot> snapshot) override {
    nodes_seen_ += snapshot->num_nodes();
    return oasis::Status::Ok();
  }
  oasis::Status Stop() override { return oasis::Status::Ok(); }

 private:
  std::string name_ = "module_counter";
  int nodes_seen_ = 0;
};

// Throws a std::runtime_error defined in this module from OnSnapshot.
class ThrowerPlugin : public oasis::Plugin {
 public:
  std::string name() const override { return "module_thrower"; }
  oasis::Status Initialize(const oasis::PluginConfig&) override { return oasis::Status::Ok(); }
  oasis::Status Start() override { return oasis::Status::Ok(); }
  oasis::Status OnSnapshot(std::shared_ptr<const oasis::InformationSnapshot>) override {
    throw std::runtime_error("thrown inside the module");
  }
  oasis::Status Stop() override { return oasis::Status::Ok(); }
};

oasis::Status RegisterTestPlugins(oasis::PluginRegistry* registry) {
  OASIS_RETURN_IF_ERROR(
      registry->Register("module_counter", [] { return std::make_unique<CounterPlugin>(); }));
  return registry->Register("module_thrower", [] { return std::make_unique<ThrowerPlugin>(); });
}

}  // namespace

OASIS_DECLARE_PLUGIN_MODULE(RegisterTestPlugins)
