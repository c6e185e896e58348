// Test module: registers one plugin, then reports an error; the loader must keep none of it.
#include <memory>
#include <string>

#include "oasis/plugins/plugin.h"
#include "oasis/plugins/plugin_abi.h"
#include "oasis/plugins/plugin_registry.h"

namespace {

class NeverUsedPlugin : public oasis::Plugin {
 public:
  std::string name() const override { return "never_used"; }
  oasis::Status Initialize(const oasis::PluginConfig&) override { return oasis::Status::Ok(); }
  oasis::Status Start() override { return oasis::Status::Ok(); }
  oasis::Status OnSnapshot(std::shared_ptr<const oasis::InformationSnapshot>) override {
    return oasis::Status::Ok();
  }
  oasis::Status Stop() override { return oasis::Status::Ok(); }
};

oasis::Status RegisterFailing(oasis::PluginRegistry* registry) {
  OASIS_RETURN_IF_ERROR(
      registry->Register("never_used", [] { return std::make_unique<NeverUsedPlugin>(); }));
  return oasis::FailedPreconditionError("the module's license file is missing");
}

}  // namespace

OASIS_DECLARE_PLUGIN_MODULE(RegisterFailing)
