#include "oasis/plugins/plugin_host.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "oasis/core/pose_graph.h"
#include "oasis/core/snapshot_builder.h"

namespace oasis {
namespace {

// A snapshot of `num_nodes` nodes along x with identity information blocks, node 0 fixed.
std::shared_ptr<const InformationSnapshot> MakeSnapshot(int num_nodes, std::uint64_t revision) {
  SnapshotBuilder builder;
  builder.set_revision(revision);
  for (int i = 0; i < num_nodes; ++i) {
    const Pose3 pose(Eigen::Vector3d(i, 0.0, 0.0), Eigen::Quaterniond::Identity());
    EXPECT_TRUE(builder.AddNode(i, pose).ok());
    EXPECT_TRUE(builder.AddInformationBlock(i, i, Matrix6d::Identity()).ok());
  }
  EXPECT_TRUE(builder.MarkFixed(0).ok());
  StatusOr<std::shared_ptr<const InformationSnapshot>> snapshot = builder.Build();
  EXPECT_TRUE(snapshot.ok()) << snapshot.status().ToString();
  return snapshot.ok() ? *snapshot : nullptr;
}

// How a RecordingPlugin misbehaves.
struct Behavior {
  Status initialize;  // returned by Initialize
  bool throw_in_initialize = false;
  Status start;                   // returned by Start
  Status stop;                    // returned by Stop
  int throw_on_snapshot = 0;      // OnSnapshot of this revision throws std::runtime_error
  int throw_int_on_snapshot = 0;  // ... throws an int
  int error_on_snapshot = 0;      // ... returns NumericalFailure
  int throw_from_call = 0;        // the N-th OnSnapshot call and every later one throw std::out_of_range
  std::vector<std::string> keys;  // config keys Initialize reads
};

// Appends "<name>.<call>" to a shared log for every call.
class RecordingPlugin : public Plugin {
 public:
  RecordingPlugin(std::string name, std::vector<std::string>* log, Behavior behavior = {})
      : name_(std::move(name)), log_(log), behavior_(std::move(behavior)) {}
  ~RecordingPlugin() override { Record("~"); }

  std::string name() const override { return name_; }
  Status Initialize(const PluginConfig& config) override {
    Record("Initialize");
    for (const std::string& key : behavior_.keys) {
      OASIS_ASSIGN_OR_RETURN(const std::string value, config.GetString(key));
      config_values_.push_back(value);
    }
    if (behavior_.throw_in_initialize) throw std::invalid_argument("no such device");
    return behavior_.initialize;
  }
  Status Start() override {
    Record("Start");
    return behavior_.start;
  }
  Status OnSnapshot(std::shared_ptr<const InformationSnapshot> snapshot) override {
    const int revision = static_cast<int>(snapshot->revision());
    Record("OnSnapshot" + std::to_string(revision));
    last_snapshot_ = snapshot;
    if (revision == behavior_.throw_on_snapshot) {
      throw std::runtime_error("boom at revision " + std::to_string(revision));
    }
    if (revision == behavior_.throw_int_on_snapshot) throw 42;
    if (revision == behavior_.error_on_snapshot) return NumericalFailureError("singular");
    if (behavior_.throw_from_call > 0 && ++snapshot_calls_ >= behavior_.throw_from_call) {
      throw std::out_of_range("index 7 out of range");
    }
    return Status::Ok();
  }
  Status Stop() override {
    Record("Stop");
    return behavior_.stop;
  }

  const std::vector<std::string>& config_values() const { return config_values_; }
  const std::shared_ptr<const InformationSnapshot>& last_snapshot() const { return last_snapshot_; }

 private:
  void Record(const std::string& call) const { log_->push_back(name_ + "." + call); }

  std::string name_;
  std::vector<std::string>* log_;
  Behavior behavior_;
  std::vector<std::string> config_values_;
  std::shared_ptr<const InformationSnapshot> last_snapshot_;
  int snapshot_calls_ = 0;
};

class OtherPlugin : public RecordingPlugin {
 public:
  using RecordingPlugin::RecordingPlugin;
};

class PluginHostTest : public ::testing::Test {
 protected:
  PluginPtr Make(const std::string& name, Behavior behavior = {}) {
    return std::make_unique<RecordingPlugin>(name, &log_, std::move(behavior));
  }
  // The calls logged so far, then clears the log.
  std::vector<std::string> TakeLog() { return std::exchange(log_, {}); }

  std::vector<std::string> log_;
};

using Log = std::vector<std::string>;

TEST_F(PluginHostTest, LifecycleOrderAndSnapshotCount) {
  {
    PluginHost host;
    ASSERT_TRUE(host.Add(Make("a"), PluginConfig()).ok());
    ASSERT_TRUE(host.Add(Make("b"), PluginConfig()).ok());
    EXPECT_EQ(host.num_plugins(), 2);
    host.Dispatch(MakeSnapshot(2, 1));  // before StartAll: not delivered
    ASSERT_TRUE(host.StartAll().ok());
    host.Dispatch(MakeSnapshot(2, 2));
    host.Dispatch(MakeSnapshot(3, 3));
    ASSERT_TRUE(host.StopAll().ok());
    host.Dispatch(MakeSnapshot(3, 4));  // after StopAll: not delivered
    EXPECT_EQ(TakeLog(),
              (Log{"a.Initialize", "b.Initialize", "a.Start", "b.Start", "a.OnSnapshot2",
                   "b.OnSnapshot2", "a.OnSnapshot3", "b.OnSnapshot3", "b.Stop", "a.Stop"}));
    const std::vector<PluginState> states = host.states();
    ASSERT_EQ(states.size(), 2u);
    for (const PluginState& state : states) {
      EXPECT_TRUE(state.enabled);
      EXPECT_FALSE(state.running);
      EXPECT_EQ(state.failure, "");
      EXPECT_EQ(state.snapshots_delivered, 2);
    }
    EXPECT_EQ(states[0].name, "a");
    EXPECT_EQ(states[1].name, "b");
  }
  EXPECT_EQ(TakeLog(), (Log{"b.~", "a.~"}));  // destroyed in reverse order, not stopped twice
}

TEST_F(PluginHostTest, PluginReceivesTheSameSnapshot) {
  PluginHost host;
  ASSERT_TRUE(host.Add(Make("a"), PluginConfig()).ok());
  ASSERT_TRUE(host.StartAll().ok());
  const auto snapshot = MakeSnapshot(2, 1);
  host.Dispatch(snapshot);
  const auto* plugin = host.Find<RecordingPlugin>("a");
  ASSERT_NE(plugin, nullptr);
  EXPECT_EQ(plugin->last_snapshot(), snapshot);
  EXPECT_EQ(plugin->last_snapshot()->num_nodes(), 2);
}

TEST_F(PluginHostTest, ThrowingPluginIsDisabledWhileAnotherKeepsReceiving) {
  PluginHost host;
  Behavior thrower;
  thrower.throw_on_snapshot = 2;
  ASSERT_TRUE(host.Add(Make("thrower", thrower), PluginConfig()).ok());
  ASSERT_TRUE(host.Add(Make("steady"), PluginConfig()).ok());
  ASSERT_TRUE(host.StartAll().ok());
  for (int revision = 1; revision <= 4; ++revision) host.Dispatch(MakeSnapshot(2, revision));
  EXPECT_EQ(host.num_enabled(), 1);

  const std::vector<PluginState> states = host.states();
  EXPECT_FALSE(states[0].enabled);
  EXPECT_FALSE(states[0].running);
  EXPECT_EQ(states[0].failure, "OnSnapshot: INTERNAL: threw: boom at revision 2");
  EXPECT_EQ(states[0].snapshots_delivered, 1);
  EXPECT_EQ(states[0].ToString(),
            "thrower: disabled (OnSnapshot: INTERNAL: threw: boom at revision 2), 1 snapshots");
  EXPECT_TRUE(states[1].enabled);
  EXPECT_EQ(states[1].snapshots_delivered, 4);
  EXPECT_EQ(states[1].ToString(), "steady: running, 4 snapshots");

  // The disabled plugin gets no further call, not even Stop.
  ASSERT_TRUE(host.StopAll().ok());
  const Log log = TakeLog();
  EXPECT_EQ(std::count(log.begin(), log.end(), "thrower.OnSnapshot3"), 0);
  EXPECT_EQ(std::count(log.begin(), log.end(), "thrower.Stop"), 0);
  EXPECT_EQ(std::count(log.begin(), log.end(), "steady.OnSnapshot4"), 1);
  EXPECT_EQ(std::count(log.begin(), log.end(), "steady.Stop"), 1);
}

// The robot's loop: optimize, snapshot, dispatch. A plugin that throws is disabled with its
// reason while the backend goes on optimizing a growing graph and the other plugins keep
// receiving its snapshots.
TEST_F(PluginHostTest, AThrowingPluginLeavesTheBackendOptimizing) {
  PluginHost host;
  Behavior brittle;  // throws from its second snapshot on, like a bug the data trigger
  brittle.throw_from_call = 2;
  ASSERT_TRUE(host.Add(Make("brittle", brittle), PluginConfig()).ok());
  ASSERT_TRUE(host.Add(Make("steady"), PluginConfig()).ok());
  ASSERT_TRUE(host.StartAll().ok());
  PoseGraph graph;
  const Pose3 step(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Quaterniond::Identity());
  ASSERT_TRUE(graph.AddNode(0, Pose3()).ok());
  ASSERT_TRUE(graph.AddPrior(0, Pose3(), Matrix6d::Identity() * 1e4).ok());
  for (int k = 1; k <= 5; ++k) {
    // A drifted guess; odometry says 1 m along x.
    ASSERT_TRUE(graph.AddNode(k, Pose3(Eigen::Vector3d(1.1 * k, 0.05 * k, 0.0),
                                       Eigen::Quaterniond::Identity()))
                    .ok());
    ASSERT_TRUE(graph.AddRelativePose(k - 1, k, step, Matrix6d::Identity() * 100.0).ok());
    auto solved = graph.Optimize();
    ASSERT_TRUE(solved.ok()) << "after keyframe " << k << ": " << solved.status().ToString();
    auto estimate = graph.Estimate(k);
    ASSERT_TRUE(estimate.ok());
    EXPECT_NEAR(estimate->translation.x(), k, 1e-6) << "keyframe " << k;
    auto snapshot = graph.TakeSnapshot();
    ASSERT_TRUE(snapshot.ok());
    host.Dispatch(*snapshot);
  }
  const std::vector<PluginState> states = host.states();
  EXPECT_FALSE(states[0].enabled);
  EXPECT_EQ(states[0].failure, "OnSnapshot: INTERNAL: threw: index 7 out of range");
  EXPECT_TRUE(states[1].enabled);
  EXPECT_EQ(states[1].snapshots_delivered, 5);
  EXPECT_EQ(host.num_enabled(), 1);
}

TEST_F(PluginHostTest, NonStdExceptionAndErrorStatusDisable) {
  PluginHost host;
  Behavior int_thrower;
  int_thrower.throw_int_on_snapshot = 1;
  Behavior failing;
  failing.error_on_snapshot = 2;
  ASSERT_TRUE(host.Add(Make("int_thrower", int_thrower), PluginConfig()).ok());
  ASSERT_TRUE(host.Add(Make("failing", failing), PluginConfig()).ok());
  ASSERT_TRUE(host.StartAll().ok());
  for (int revision = 1; revision <= 3; ++revision) host.Dispatch(MakeSnapshot(1, revision));
  const std::vector<PluginState> states = host.states();
  EXPECT_EQ(states[0].failure, "OnSnapshot: INTERNAL: threw a non-std::exception");
  EXPECT_EQ(states[0].snapshots_delivered, 0);
  EXPECT_EQ(states[1].failure, "OnSnapshot: NUMERICAL_FAILURE: singular");
  EXPECT_EQ(states[1].snapshots_delivered, 1);
  EXPECT_EQ(host.num_enabled(), 0);
}

TEST_F(PluginHostTest, FailingInitializeRefusesTheAdd) {
  PluginHost host;
  Behavior failing;
  failing.initialize = InvalidArgumentError("rate must be positive, got -1");
  Status status = host.Add(Make("bad", failing), PluginConfig());
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "plugin 'bad': Initialize: rate must be positive, got -1");
  EXPECT_EQ(TakeLog(), (Log{"bad.Initialize", "bad.~"}));  // refused and destroyed

  Behavior throwing;
  throwing.throw_in_initialize = true;
  status = host.Add(Make("thrower", throwing), PluginConfig());
  EXPECT_EQ(status.code(), StatusCode::kInternal);
  EXPECT_EQ(status.message(), "plugin 'thrower': Initialize: threw: no such device");
  EXPECT_EQ(host.num_plugins(), 0);
  EXPECT_TRUE(host.StartAll().ok());
}

TEST_F(PluginHostTest, ConfigIsPassedAndUnreadKeysRefuseTheAdd) {
  const StatusOr<PluginConfig> config = PluginConfig::Parse("rate=2\nrtae=3\n");
  ASSERT_TRUE(config.ok());
  Behavior reads_rate;
  reads_rate.keys = {"rate"};
  PluginHost host;
  Status status = host.Add(Make("typo", reads_rate), *config);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "plugin 'typo': unknown config keys (never read): 'rtae'");
  EXPECT_EQ(host.num_plugins(), 0);

  Behavior reads_both;
  reads_both.keys = {"rate", "rtae"};
  ASSERT_TRUE(host.Add(Make("both", reads_both), *config).ok());
  EXPECT_EQ(host.Find<RecordingPlugin>("both")->config_values(), (Log{"2", "3"}));

  Behavior needs_key;
  needs_key.keys = {"missing"};
  status = host.Add(Make("needs", needs_key), *config);
  EXPECT_EQ(status.code(), StatusCode::kNotFound);
  EXPECT_EQ(status.message(), "plugin 'needs': Initialize: missing config key 'missing'");
}

TEST_F(PluginHostTest, AddRefusesNullEmptyDuplicateAndLateAdds) {
  PluginHost host;
  EXPECT_EQ(host.Add(nullptr, PluginConfig()).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(host.Add(Make(""), PluginConfig()).message(), "PluginHost::Add: plugin name is empty");
  ASSERT_TRUE(host.Add(Make("a"), PluginConfig()).ok());
  Status status = host.Add(Make("a"), PluginConfig());
  EXPECT_EQ(status.code(), StatusCode::kAlreadyExists);
  EXPECT_EQ(status.message(), "plugin 'a' is already in the host");

  ASSERT_TRUE(host.StartAll().ok());
  status = host.Add(Make("late"), PluginConfig());
  EXPECT_EQ(status.code(), StatusCode::kFailedPrecondition);
  EXPECT_EQ(status.message(), "plugin 'late': cannot add after StartAll (add plugins first)");
  ASSERT_TRUE(host.StopAll().ok());
  EXPECT_TRUE(host.Add(Make("late"), PluginConfig()).ok());
  EXPECT_EQ(host.num_plugins(), 2);
}

TEST_F(PluginHostTest, FailingStartDisablesOnlyThatPlugin) {
  PluginHost host;
  Behavior failing;
  failing.start = UnavailableError("camera not found");
  ASSERT_TRUE(host.Add(Make("camera", failing), PluginConfig()).ok());
  ASSERT_TRUE(host.Add(Make("planner"), PluginConfig()).ok());
  const Status status = host.StartAll();
  EXPECT_EQ(status.code(), StatusCode::kUnavailable);
  EXPECT_EQ(status.message(), "plugin 'camera': Start: camera not found");
  host.Dispatch(MakeSnapshot(2, 1));
  const std::vector<PluginState> states = host.states();
  EXPECT_FALSE(states[0].enabled);
  EXPECT_EQ(states[0].failure, "Start: UNAVAILABLE: camera not found");
  EXPECT_TRUE(states[1].running);
  EXPECT_EQ(states[1].snapshots_delivered, 1);
}

TEST_F(PluginHostTest, FailingStopIsReportedAndOthersStop) {
  PluginHost host;
  Behavior failing;
  failing.stop = InternalError("flush failed");
  ASSERT_TRUE(host.Add(Make("a"), PluginConfig()).ok());
  ASSERT_TRUE(host.Add(Make("b", failing), PluginConfig()).ok());
  ASSERT_TRUE(host.StartAll().ok());
  TakeLog();
  const Status status = host.StopAll();
  EXPECT_EQ(status.message(), "plugin 'b': Stop: flush failed");
  EXPECT_EQ(TakeLog(), (Log{"b.Stop", "a.Stop"}));
  EXPECT_EQ(host.states()[1].failure, "Stop: INTERNAL: flush failed");
  EXPECT_TRUE(host.states()[0].enabled);
}

TEST_F(PluginHostTest, RestartAfterStopKeepsCounting) {
  PluginHost host;
  ASSERT_TRUE(host.Add(Make("a"), PluginConfig()).ok());
  ASSERT_TRUE(host.StartAll().ok());
  host.Dispatch(MakeSnapshot(1, 1));
  ASSERT_TRUE(host.StopAll().ok());
  EXPECT_EQ(host.states()[0].ToString(), "a: stopped, 1 snapshots");
  ASSERT_TRUE(host.StartAll().ok());
  host.Dispatch(MakeSnapshot(1, 2));
  EXPECT_EQ(host.states()[0].snapshots_delivered, 2);
  EXPECT_EQ(TakeLog(), (Log{"a.Initialize", "a.Start", "a.OnSnapshot1", "a.Stop", "a.Start",
                            "a.OnSnapshot2"}));
}

TEST_F(PluginHostTest, NullSnapshotIsNotDelivered) {
  PluginHost host;
  ASSERT_TRUE(host.Add(Make("a"), PluginConfig()).ok());
  ASSERT_TRUE(host.StartAll().ok());
  TakeLog();
  host.Dispatch(nullptr);
  EXPECT_TRUE(TakeLog().empty());
  EXPECT_TRUE(host.states()[0].enabled);
}

TEST_F(PluginHostTest, DestructorStopsRunningPlugins) {
  {
    PluginHost host;
    ASSERT_TRUE(host.Add(Make("a"), PluginConfig()).ok());
    ASSERT_TRUE(host.Add(Make("b"), PluginConfig()).ok());
    ASSERT_TRUE(host.StartAll().ok());
    TakeLog();
  }
  EXPECT_EQ(TakeLog(), (Log{"b.Stop", "a.Stop", "b.~", "a.~"}));
}

TEST_F(PluginHostTest, FindGivesTypedAccess) {
  PluginHost host;
  ASSERT_TRUE(host.Add(Make("a"), PluginConfig()).ok());
  ASSERT_TRUE(host.Add(std::make_unique<OtherPlugin>("other", &log_), PluginConfig()).ok());
  EXPECT_NE(host.Find<RecordingPlugin>("a"), nullptr);
  EXPECT_EQ(host.Find<OtherPlugin>("a"), nullptr);  // wrong type
  EXPECT_NE(host.Find<OtherPlugin>("other"), nullptr);
  EXPECT_EQ(host.Find<RecordingPlugin>("missing"), nullptr);
  const PluginHost& const_host = host;
  ASSERT_NE(const_host.FindPlugin("a"), nullptr);
  EXPECT_EQ(const_host.FindPlugin("a")->name(), "a");
  EXPECT_NE(const_host.Find<RecordingPlugin>("other"), nullptr);  // OtherPlugin is one
}

}  // namespace
}  // namespace oasis
