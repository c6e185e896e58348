// ActiveSlamSettings: everything the active SLAM planner is configured with, as one typed value.
//
// The plugin's config keys, oasis_plan's flags, the simulator's planner and the benchmarks all
// read and write this value, and each parameter has one name: its field's, which is also its
// config key and its flag (`max_candidates_per_vertex`, the paper's β). Nested options are
// flattened: RrgPlannerOptions::alpha is the key `alpha`, SaliencyGpOptions::trackline_spacing
// the key `trackline_spacing`, SensorModel::odometry_sigma the key `odometry_sigma`
// ("0.05,0.05,0.01,0.002,0.002,0.01"). Keys() lists every key with its documentation and
// default, and `oasis_plan --help` prints the same.
//
// FromConfig and ToConfig round-trip: FromConfig(s.ToConfig()) == s for every valid s (numbers
// are written as the shortest text that reads back exactly). The keys of earlier releases
// (`beta`, `d_upper`, `threshold`, `max_edge`, `spacing`, `links`, `horizon`, `speed`) are still
// read, with a warning that names the key to use instead.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "oasis/core/information_snapshot.h"
#include "oasis/planning/camera_mount.h"
#include "oasis/planning/planning_problem.h"
#include "oasis/planning/rrg_planner.h"
#include "oasis/planning/saliency_gp.h"
#include "oasis/planning/sensor_model.h"
#include "oasis/plugins/plugin_config.h"

namespace oasis {

struct ActiveSlamSettings {
  // The planner (METHOD §5–6): α, U_upper, d_upper, β, η, the connection radius, Δd, n_plink, …
  // Defaults and ranges in RrgPlannerOptions.
  RrgPlannerOptions planner;
  // The event's budget: milliseconds of the steady clock and RRG iterations; 0 leaves either
  // out, and at least one must be set. Defaults 1000 ms and none.
  double budget_ms = 1000.0;
  int iterations = 0;

  // The saliency GP (METHOD §3): its survey metric (keyframe_spacing Δd, trackline_spacing Δh,
  // survey_heading, survey_plane) and the kernel's start values. Defaults in SaliencyGpOptions.
  SaliencyGpOptions gp;
  bool fit_gp = true;            // fit the GP's hyperparameters to the keyframes
  int fit_gp_every = 1;          // refit on every N-th snapshot, keep them between; ≥ 1
  // Score the GP at each new keyframe against its image and recalibrate its predictions
  // (SaliencyCalibration, docs/predictions.md §2e).
  bool calibrate_saliency = true;
  bool warm_start = false;       // sample the previous event's best revisit first

  // The planner's model of the vehicle and its SLAM.
  double footprint = 1.5;        // metres: two keyframes closer than this overlap; > 0
  // Seconds: no registration is expected with keyframes younger than this (the robot's SLAM
  // tries none); ≥ 0.
  double min_link_age = 0.0;
  // m/s: targets' ages are taken when the robot can first reach a virtual pose; 0: at the
  // current keyframe. ≥ 0.
  double vehicle_speed = 0.0;
  SensorModel sensors;           // odometry, registration, depth and attitude noise
  CameraMount camera = CameraMount::kDown;

  // The sampled region: a0, b0, length_u, length_v, the rectangle a ∈ [a0, a0 + length_u]
  // along-track, b ∈ [b0, b0 + length_v] cross-track in survey-frame coordinates (horizontal at
  // heading 0: world x, y; vertical: along-track and world z; vertical_lanes: −world z and along
  // the hull), in the survey plane through the current pose. Absent: the keyframes' bounding box,
  // grown by region_margin metres (≥ 0).
  std::optional<std::array<double, 4>> region;
  double region_margin = 2.0;

  // InvalidArgument naming the first invalid key and its value.
  Status Validate() const;

  // `base` with every key the config holds read over it, then validated. InvalidArgument names
  // the key and its text ("config key 'alpha': '1.5x' is not a finite number"). Keys the config
  // holds but no setting reads are left unread (PluginConfig::CheckAllKeysUsed names them).
  static StatusOr<ActiveSlamSettings> FromConfig(const PluginConfig& config,
                                                 const ActiveSlamSettings& base);
  static StatusOr<ActiveSlamSettings> FromConfig(const PluginConfig& config);  // base: defaults
  // Reads every key the config holds over this value, without validating (Validate checks the
  // whole; FromConfig does both). InvalidArgument names the key and its text; on error the value
  // is partly read.
  Status ReadFrom(const PluginConfig& config);
  // Every key, with its value's text.
  PluginConfig ToConfig() const;

  struct Key {
    std::string name;
    std::string doc;            // units, range and the paper's symbol
    std::string default_value;  // the text of ActiveSlamSettings{}'s value; "" when absent
    bool is_bool = false;       // true/false (a flag may be given as --key and --nokey)
  };
  // Every key, in the order of the fields above.
  static std::vector<Key> Keys();
  // The keys of earlier releases and the keys that replace them, which FromConfig still reads.
  static std::vector<std::pair<std::string, std::string>> RenamedKeys();
  // The name `key` is given under in `config`: `key`, else its earlier name, else none.
  static std::optional<std::string> GivenKey(const PluginConfig& config, const std::string& key);
};

bool operator==(const ActiveSlamSettings& a, const ActiveSlamSettings& b);
inline bool operator!=(const ActiveSlamSettings& a, const ActiveSlamSettings& b) {
  return !(a == b);
}

// What a planning event is asked on, beside the settings.
struct PlanningInputs {
  std::shared_ptr<const InformationSnapshot> snapshot;
  NodeId current_node = 0;
  std::vector<Pose3> lookahead;
  std::optional<std::vector<Pose3>> after_lookahead;
  std::shared_ptr<const SaliencyGp> saliency;
  std::shared_ptr<const LinkModel> link_model;
  std::shared_ptr<const LinkCalibration> link_calibration;          // optional
  std::shared_ptr<const SaliencyCalibration> saliency_calibration;  // optional
};

// The one place a PlanningProblem is assembled from settings: the vehicle and sensor models,
// Δd, and the region (settings.region, or the snapshot's keyframes' bounding box, with the
// current pose, grown by region_margin). NotFound when the current node is not in the snapshot;
// the problem is validated by RrgPlanner::Setup.
StatusOr<PlanningProblem> MakePlanningProblem(const ActiveSlamSettings& settings,
                                              PlanningInputs inputs);

}  // namespace oasis
