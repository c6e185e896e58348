// The smallest oasis plugin: counts the snapshots it receives and logs the number of nodes of
// every `log_every`-th one. Built as a loadable module (liboasis_custom_plugin.so); see README.md.
#include <glog/logging.h>

#include <cstdint>
#include <memory>
#include <string>

#include "oasis/plugins/plugin.h"
#include "oasis/plugins/plugin_abi.h"
#include "oasis/plugins/plugin_registry.h"

namespace {

class SnapshotCounterPlugin : public oasis::Plugin {
 public:
  std::string name() const override { return "snapshot_counter"; }

  // Config: log_every (int, default 1, at least 1): log every n-th snapshot.
  oasis::Status Initialize(const oasis::PluginConfig& config) override {
    OASIS_ASSIGN_OR_RETURN(log_every_, config.GetInt("log_every", 1));
    if (log_every_ < 1) {
      return oasis::InvalidArgumentError("log_every must be at least 1, got " +
                                         std::to_string(log_every_));
    }
    return oasis::Status::Ok();
  }

  oasis::Status Start() override {
    count_ = 0;
    return oasis::Status::Ok();
  }

  oasis::Status OnSnapshot(std::shared_ptr<const oasis::InformationSnapshot> snapshot) override {
    ++count_;
    if (count_ % log_every_ == 0) {
      LOG(INFO) << "snapshot_counter: snapshot " << count_ << " (revision " << snapshot->revision()
                << ") has " << snapshot->num_nodes() << " nodes";
    }
    return oasis::Status::Ok();
  }

  oasis::Status Stop() override {
    LOG(INFO) << "snapshot_counter: received " << count_ << " snapshots";
    return oasis::Status::Ok();
  }

 private:
  int log_every_ = 1;
  std::int64_t count_ = 0;
};

oasis::Status RegisterCustomPlugins(oasis::PluginRegistry* registry) {
  return registry->Register("snapshot_counter",
                            [] { return std::make_unique<SnapshotCounterPlugin>(); });
}

}  // namespace

OASIS_DECLARE_PLUGIN_MODULE(RegisterCustomPlugins)
