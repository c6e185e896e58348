#include "oasis/survey/survey_simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <optional>
#include <random>

#include <glog/logging.h>

#include "oasis/base/number_text.h"
#include "oasis/base/so3.h"
#include "oasis/planning/link_model.h"
#include "oasis/planning/saliency_gp_fit.h"
#include "oasis/plugins/active_slam_plugin.h"
#include "oasis/plugins/plugin_host.h"
#include "oasis/plugins/plugin_registry.h"
#include "oasis/survey/nominal_policy.h"
#include "oasis/survey/pdn_planner.h"

namespace oasis::survey {
namespace {

// The planner samples the chart grown by this margin, metres (our choice).
constexpr double kRegionMargin = 1.0;
// A runaway guard: a survey stops with an error after this many times the policy's keyframes.
constexpr int kMaxKeyframeFactor = 20;

// A pending planning event: resolved when exploration reaches the end of its look-ahead.
struct PendingEvent {
  int index = 0;             // into planning_events
  double policy_end = 0.0;   // arc length of the last look-ahead pose
  double path_at_event = 0.0;
  int closures_at_event = 0;
  int closures_to_map = 0;   // since the event, with keyframes the map had at the event
};

}  // namespace

class SurveySimulator::Impl {
 public:
  Impl(const Scenario& scenario, Strategy strategy, unsigned seed,
       std::unique_ptr<KeyframeImagery> imagery)
      : world_(scenario),
        scenario_(world_.scenario()),
        strategy_(strategy),
        seed_(seed),
        policy_(world_),
        rng_(seed),
        T_v_c_(world_.CameraExtrinsic()),
        T_true_(world_.PositionAt(0.0, 0.0), world_.NominalRotation()),
        slam_(world_, T_true_),
        imagery_(std::move(imagery)) {}

  StatusOr<SurveyResult> Run(const ProgressCallback& progress);
  const World& world() const { return world_; }
  std::shared_ptr<const SaliencyGp> final_saliency() const { return final_saliency_; }

 private:
  Status SetUpPlugin();
  // One keyframe toward `target` (estimate frame); false when the step is too short to take.
  StatusOr<bool> StepTo(const Eigen::Vector3d& target, Mode mode);
  // The registrations SLAM tries for the newest keyframe (of true saliency `true_saliency`).
  Status AttemptRegistrations(NodeId id, double true_saliency);
  // Whether the attempt succeeds, with its measurement: from the images or the synthetic model.
  StatusOr<bool> Register(NodeId target, NodeId current, double true_saliency, RegistrationRecord* record,
                          CameraRegistrationMeasurement* measurement);
  StatusOr<CameraRegistrationMeasurement> Measure(const Pose3& T_target);
  StatusOr<CameraRegistrationMeasurement> FalseMatch(const Pose3& T_target);
  // The strategy's decision at the current exploring keyframe; may fill route_.
  Status Decide();
  Status PlanProposed(NodeId current);
  // Dispatches the current snapshot and plans; an error says what failed (the snapshot, the
  // plugin, the planner).
  StatusOr<PlanResult> PlanOnSnapshot(NodeId current, const std::vector<Pose3>& lookahead,
                                      std::optional<std::vector<Pose3>> after_lookahead);
  std::vector<Pose3> NominalPoses(double s_begin, double s_end) const;
  Status PlanPdn(NodeId current, double uncertainty);
  void StartRevisit(std::vector<Eigen::Vector3d> waypoints, double planned_length);
  StatusOr<Eigen::Vector3d> NextRoutePoint();
  void ResolvePendingEvents();
  Status FitFinalSaliency();
  double Gaussian(double sigma) { return sigma * normal_(rng_); }

  World world_;
  const Scenario& scenario_;
  Strategy strategy_;
  unsigned seed_;
  NominalPolicy policy_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  Pose3 T_v_c_;
  Pose3 T_true_;
  SlamSession slam_;
  std::unique_ptr<KeyframeImagery> imagery_;  // null: the synthetic model

  PluginRegistry registry_;
  PluginHost host_;
  ActiveSlamPlugin* plugin_ = nullptr;
  LinkModel pdn_link_model_;

  SurveyResult result_;
  std::vector<Pose3> true_poses_;
  std::vector<double> path_lengths_;  // per keyframe id
  double path_length_ = 0.0;
  int closures_ = 0;                   // successful registrations so far
  double time_ = 0.0;
  double policy_s_ = 0.0;              // arc length reached on the nominal policy
  double last_decision_s_ = -1.0;
  double exploration_since_event_ = 0.0;    // since the last planning event (proposed)
  double exploration_since_revisit_ = 0.0;  // since the last revisit ended (PDN)
  int next_trackline_end_ = 0;         // the first trackline whose end is not yet handled
  bool at_trackline_end_ = false;
  std::deque<Eigen::Vector3d> route_;  // a revisit in progress
  std::vector<PendingEvent> pending_;
  std::shared_ptr<const SaliencyGp> final_saliency_;
};

Status SurveySimulator::Impl::SetUpPlugin() {
  OASIS_RETURN_IF_ERROR(RegisterBuiltinPlugins(&registry_));
  OASIS_ASSIGN_OR_RETURN(PluginPtr plugin, registry_.Create(ActiveSlamPlugin::kName));
  const Scenario& s = scenario_;
  const bool seafloor = s.kind == SurveyKind::kSeafloor;
  // The sampled region, the chart grown by kRegionMargin, in the plugin's survey-frame
  // coordinates (the projections on the survey frame's along- and cross-track axes).
  const SurveyPlane plane = world_.GpSurveyPlane();
  SaliencyGpOptions frame;
  frame.survey_plane = plane;
  const Eigen::Matrix3d R_w_s = SurveyMetric(frame).rotation_world_survey();
  const Eigen::Vector3d corner_a = world_.PositionAt(-kRegionMargin, -kRegionMargin);
  const Eigen::Vector3d corner_b = world_.PositionAt(s.length_u + kRegionMargin, s.length_v + kRegionMargin);
  const Eigen::Vector2d a(R_w_s.col(0).dot(corner_a), R_w_s.col(1).dot(corner_a));
  const Eigen::Vector2d b(R_w_s.col(0).dot(corner_b), R_w_s.col(1).dot(corner_b));
  const Eigen::Vector2d low = a.cwiseMin(b), size = (a - b).cwiseAbs();
  // The scenario's planner settings, with those the simulator takes from the scenario itself
  // (ScenarioDerivedPlannerKeys).
  ActiveSlamSettings settings = s.active_slam;
  RrgPlannerOptions& planner = settings.planner;
  planner.uncertainty_threshold = s.uncertainty_threshold;
  planner.pose_spacing = s.keyframe_spacing;
  planner.max_links_per_pose = s.links_per_keyframe;
  // SLAM tries the most salient overlapping keyframes (SlamSession::ProposeLinks).
  planner.link_order = LinkOrder::kSaliency;
  planner.seed = seed_;
  planner.horizon_length = s.HorizonLength();
  settings.gp.keyframe_spacing = s.keyframe_spacing;
  settings.gp.trackline_spacing = s.trackline_spacing;
  settings.gp.survey_plane = plane;
  settings.gp.survey_heading = 0.0;  // the chart's u axis is world x (seafloor) or the hull's
  settings.footprint = s.footprint;
  // SLAM tries no registration within 2·footprint of path back (SlamSession::ProposeLinks).
  settings.min_link_age = 2.0 * s.footprint / s.speed;
  settings.vehicle_speed = s.speed;
  settings.sensors = s.sensors;
  settings.camera = seafloor ? CameraMount::kDown : CameraMount::kForward;
  settings.region = {low.x(), low.y(), size.x(), size.y()};
  // Through the plugin's config, as any host configures it.
  const PluginConfig config = settings.ToConfig();
  OASIS_RETURN_IF_ERROR(host_.Add(std::move(plugin), config));
  OASIS_RETURN_IF_ERROR(host_.StartAll());
  plugin_ = host_.Find<ActiveSlamPlugin>(ActiveSlamPlugin::kName);
  if (plugin_ == nullptr) return InternalError("the active SLAM plugin is missing from the host");
  if (s.link_oracle == 1) {
    // The true model at the true saliencies: the target's as the draw takes it (recorded at
    // capture), the virtual pose's where the planner means to be (it has no true position yet).
    plugin_->SetLinkOracle([this](const Eigen::Vector3d& virtual_position, NodeId target) {
      if (target < 0 || target >= static_cast<NodeId>(result_.keyframes.size())) return std::nan("");
      return world_.RegistrationProbability(result_.keyframes[target].true_saliency,
                                            world_.TrueSaliencyAt(virtual_position));
    });
  }
  return Status::Ok();
}

StatusOr<bool> SurveySimulator::Impl::StepTo(const Eigen::Vector3d& target, Mode mode) {
  const bool first = true_poses_.empty();
  KeyframeMeasurement measurement;
  if (!first) {
    const NodeId previous = static_cast<NodeId>(true_poses_.size()) - 1;
    OASIS_ASSIGN_OR_RETURN(const Pose3 T_estimate, slam_.Estimate(previous));
    const Pose3 T_command(target, world_.NominalRotation());
    measurement.odometry = T_estimate.Inverse() * T_command;
    measurement.step_length = (target - T_estimate.translation).norm();
    if (measurement.step_length < 1e-4) return false;
    // The vehicle really moves by the command perturbed in its own frame: T · Z · Exp(ε).
    const double scale = std::sqrt(measurement.step_length / scenario_.keyframe_spacing);
    const auto& sigma = scenario_.sensors.odometry_sigma;
    const Eigen::Vector3d noise_translation(Gaussian(sigma[0]), Gaussian(sigma[1]), Gaussian(sigma[2]));
    const Eigen::Vector3d noise_rotation(Gaussian(sigma[3]), Gaussian(sigma[4]), Gaussian(sigma[5]));
    const Pose3 noise(scale * noise_translation, ExpQuaternion(scale * noise_rotation));
    T_true_ = T_true_ * measurement.odometry * noise;
    T_true_.rotation.normalize();
    path_length_ += measurement.step_length;
    time_ += measurement.step_length / scenario_.speed;
  }
  const NodeId id = static_cast<NodeId>(true_poses_.size());
  if (id >= kMaxKeyframeFactor * (policy_.length() / scenario_.keyframe_spacing + 10)) {
    return InternalError("survey did not finish within " + std::to_string(id) + " keyframes");
  }
  const double true_saliency = world_.TrueSaliencyAt(T_true_.translation);
  const Eigen::Vector3d rpy = RollPitchYaw(T_true_.rotation.toRotationMatrix());  // as AttitudeFactor measures
  const double roll = rpy.x(), pitch = rpy.y();
  measurement.depth = T_true_.translation.z() + Gaussian(scenario_.sensors.depth_sigma);
  measurement.roll = roll + Gaussian(scenario_.sensors.attitude_sigma);
  measurement.pitch = pitch + Gaussian(scenario_.sensors.attitude_sigma);
  if (imagery_ != nullptr) {
    const StatusOr<double> saliency = imagery_->Capture(id, T_true_);
    if (!saliency.ok()) return saliency.status().WithContext("image of keyframe " + std::to_string(id));
    measurement.saliency = *saliency;
  } else {
    measurement.saliency = std::clamp(true_saliency + Gaussian(scenario_.saliency_noise), 0.0, 1.0);
  }
  measurement.time = time_;
  const Status added = slam_.AddKeyframe(id, measurement);
  if (!added.ok()) return added.WithContext("keyframe " + std::to_string(id));
  true_poses_.push_back(T_true_);
  path_lengths_.push_back(path_length_);

  const Status registered = AttemptRegistrations(id, true_saliency);
  if (!registered.ok()) return registered.WithContext("keyframe " + std::to_string(id));
  const StatusOr<double> uncertainty = slam_.Uncertainty(id);
  if (!uncertainty.ok()) return uncertainty.status().WithContext("keyframe " + std::to_string(id));

  KeyframeRecord record;
  record.id = id;
  record.time = time_;
  record.path_length = path_length_;
  record.mode = mode;
  record.true_position = T_true_.translation;
  OASIS_ASSIGN_OR_RETURN(const Pose3 online, slam_.Estimate(id));
  record.online_estimate = online.translation;
  record.measured_saliency = measurement.saliency;
  record.true_saliency = true_saliency;
  record.uncertainty = *uncertainty;
  result_.keyframes.push_back(record);
  return true;
}

// What a registration of the current keyframe with `T_target` measures: the true 5-DOF relation
// plus the scenario's noise.
StatusOr<CameraRegistrationMeasurement> SurveySimulator::Impl::Measure(const Pose3& T_target) {
  OASIS_ASSIGN_OR_RETURN(CameraRegistrationMeasurement measurement,
                         CameraRegistrationFactor::Predict(T_target, T_true_, T_v_c_));
  const auto& sigma = scenario_.sensors.registration_sigma;
  measurement.azimuth += Gaussian(sigma[0]);
  measurement.elevation = std::clamp(measurement.elevation + Gaussian(sigma[1]), -M_PI / 2, M_PI / 2);
  measurement.R_ca_cb =
      (measurement.R_ca_cb * ExpQuaternion(Eigen::Vector3d(Gaussian(sigma[2]), Gaussian(sigma[2]),
                                                           Gaussian(sigma[2]))))
          .normalized();
  return measurement;
}

// A false match: a bearing anywhere and a rotation up to 0.5 rad away from the true one.
StatusOr<CameraRegistrationMeasurement> SurveySimulator::Impl::FalseMatch(const Pose3& T_target) {
  OASIS_ASSIGN_OR_RETURN(CameraRegistrationMeasurement measurement,
                         CameraRegistrationFactor::Predict(T_target, T_true_, T_v_c_));
  measurement.azimuth = M_PI * (2.0 * uniform_(rng_) - 1.0);
  measurement.elevation = std::asin(2.0 * uniform_(rng_) - 1.0);
  const Eigen::Vector3d axis =
      Eigen::Vector3d(Gaussian(1.0), Gaussian(1.0), Gaussian(1.0)).normalized();
  measurement.R_ca_cb = (measurement.R_ca_cb * ExpQuaternion(0.5 * uniform_(rng_) * axis)).normalized();
  return measurement;
}

StatusOr<bool> SurveySimulator::Impl::Register(NodeId target, NodeId current, double true_saliency,
                                               RegistrationRecord* record,
                                               CameraRegistrationMeasurement* measurement) {
  const Pose3& T_target = true_poses_[target];
  if (imagery_ != nullptr) {
    OASIS_ASSIGN_OR_RETURN(const KeyframeRegistration registered, imagery_->Register(target, current));
    if (!registered.success) return false;
    // A front end's measurement SLAM cannot add (a NaN bearing, say): the robot drops it (a failed
    // registration) and says so, rather than ending its mission.
    const Status valid = registered.measurement.Validate();
    if (!valid.ok()) {
      LOG(WARNING) << "keyframe " << current << " against " << target << ": the " << imagery_->name()
                   << " registration is dropped, counted as failed: " << valid.message();
      return false;
    }
    *measurement = registered.measurement;
    // Graded against the truth, which SLAM never sees (ungraded, NaN, where the true bearing is
    // singular).
    record->inliers = registered.inliers;
    const StatusOr<CameraRegistrationMeasurement> truth = CameraRegistrationFactor::Predict(T_target, T_true_, T_v_c_);
    if (!truth.ok()) return true;
    const RegistrationError error = CompareRegistrations(*truth, *measurement);
    record->bearing_error = error.bearing;
    record->rotation_error = error.rotation;
    record->false_match = record->bearing_error > kFalseMatchBearing || record->rotation_error > kFalseMatchRotation;
    return true;
  }
  const double baseline = (T_target.translation - T_true_.translation).norm();
  const bool overlap = world_.Overlap(T_target.translation, T_true_.translation) &&
                       baseline >= kMinimumRegistrationBaseline;
  const double p =
      overlap ? world_.RegistrationProbability(result_.keyframes[target].true_saliency, true_saliency) : 0.0;
  if (!(uniform_(rng_) < p)) return false;
  record->false_match = scenario_.false_registration_rate > 0.0 &&
                        uniform_(rng_) < scenario_.false_registration_rate;
  OASIS_ASSIGN_OR_RETURN(*measurement, record->false_match ? FalseMatch(T_target) : Measure(T_target));
  return true;
}

Status SurveySimulator::Impl::AttemptRegistrations(NodeId id, double true_saliency) {
  bool closed = false;
  OASIS_ASSIGN_OR_RETURN(const std::vector<NodeId> targets, slam_.ProposeLinks(id, path_lengths_));
  for (const NodeId target : targets) {
    RegistrationRecord record{target, id, false};
    CameraRegistrationMeasurement measurement;
    OASIS_ASSIGN_OR_RETURN(record.success, Register(target, id, true_saliency, &record, &measurement));
    bool added = false;
    if (record.success) {
      OASIS_ASSIGN_OR_RETURN(added, slam_.AddRegistration(target, id, measurement));
      record.rejected = !added;
    }
    result_.registrations.push_back(record);
    // The models learn loop closures: a registration SLAM's screening refused informs nothing.
    ActiveSlamPlugin::RegistrationAttempt attempt;
    attempt.target_saliency = result_.keyframes[target].measured_saliency;
    attempt.virtual_saliency = slam_.graph().Metadata(id)->local_saliency;
    attempt.success = added;
    if (plugin_ != nullptr) {
      OASIS_ASSIGN_OR_RETURN(const Pose3 estimate, slam_.Estimate(id));
      attempt.position = estimate.translation;
      OASIS_RETURN_IF_ERROR(plugin_->RecordRegistrationAttempt(attempt));
    }
    OASIS_RETURN_IF_ERROR(
        pdn_link_model_.RecordAttempt(attempt.target_saliency, attempt.virtual_saliency, added));
    if (!added) continue;
    closed = true;
    ++closures_;
    for (PendingEvent& pending : pending_) {
      if (target <= result_.planning_events[pending.index].keyframe) ++pending.closures_to_map;
    }
  }
  if (closed) OASIS_RETURN_IF_ERROR(slam_.Optimize());
  return Status::Ok();
}

void SurveySimulator::Impl::StartRevisit(std::vector<Eigen::Vector3d> waypoints, double planned_length) {
  const NodeId current = static_cast<NodeId>(true_poses_.size()) - 1;
  result_.revisits.push_back({current, result_.keyframes.back().uncertainty, planned_length});
  route_.assign(waypoints.begin(), waypoints.end());
  exploration_since_revisit_ = 0.0;
}

StatusOr<Eigen::Vector3d> SurveySimulator::Impl::NextRoutePoint() {
  // Δd along the route from the current estimate, consuming the waypoints passed.
  OASIS_ASSIGN_OR_RETURN(const Pose3 current, slam_.Estimate(static_cast<NodeId>(true_poses_.size()) - 1));
  Eigen::Vector3d point = current.translation;
  double remaining = scenario_.keyframe_spacing;
  while (remaining > 1e-9 && !route_.empty()) {
    const double distance = (route_.front() - point).norm();
    if (distance <= remaining) {
      point = route_.front();
      remaining -= distance;
      route_.pop_front();
    } else {
      point += (route_.front() - point) * (remaining / distance);
      remaining = 0.0;
    }
  }
  return point;
}

Status SurveySimulator::Impl::Decide() {
  if (policy_s_ == last_decision_s_) return Status::Ok();
  last_decision_s_ = policy_s_;
  const NodeId current = static_cast<NodeId>(true_poses_.size()) - 1;
  const bool survey_left = policy_s_ < policy_.length() - 1e-9;
  switch (strategy_) {
    case Strategy::kOpenLoop:
      return Status::Ok();
    case Strategy::kDeterministic: {
      if (!at_trackline_end_ || !survey_left) return Status::Ok();
      const int k = next_trackline_end_ - 1;  // the trackline just finished
      if ((k + 1) % scenario_.det_every != 0) return Status::Ok();
      const Eigen::Vector3d start = policy_.PointAt(policy_.TracklineStart(k));
      const Eigen::Vector3d end = policy_.PointAt(policy_.TracklineEnd(k));
      StartRevisit({start, end}, 2.0 * (end - start).norm());
      return Status::Ok();
    }
    case Strategy::kPdn: {
      const double uncertainty = result_.keyframes.back().uncertainty;
      if (!survey_left || uncertainty <= scenario_.pdn_trigger * scenario_.uncertainty_threshold) return Status::Ok();
      if (!result_.revisits.empty() && exploration_since_revisit_ < scenario_.plan_every) return Status::Ok();
      return PlanPdn(current, uncertainty);
    }
    case Strategy::kProposed:
      if (!survey_left || !(at_trackline_end_ || exploration_since_event_ >= scenario_.plan_every)) {
        return Status::Ok();
      }
      exploration_since_event_ = 0.0;
      return PlanProposed(current);
  }
  return Status::Ok();
}

Status SurveySimulator::Impl::PlanPdn(NodeId current, double uncertainty) {
  const StatusOr<const CovarianceRecovery*> recovered = slam_.Covariance();
  if (!recovered.ok()) {
    LOG(WARNING) << "PDN at keyframe " << current << " explores: " << recovered.status().ToString();
    return Status::Ok();
  }
  const CovarianceRecovery* covariance = *recovered;
  PdnInputs inputs;
  inputs.T_v_c = T_v_c_;
  inputs.sensors = scenario_.sensors;  // the map's model of them (SlamSession's)
  inputs.odometry_step_length = scenario_.keyframe_spacing;
  inputs.min_path_gap = 2.0 * scenario_.footprint;
  inputs.min_baseline = kMinimumRegistrationBaseline;
  OASIS_ASSIGN_OR_RETURN(const std::optional<PdnChoice> choice,
                         ChoosePdnTarget(*covariance, current, path_lengths_, pdn_link_model_, inputs));
  VLOG(1) << "PDN at keyframe " << current << ": U " << uncertainty
          << (choice ? " -> target " + std::to_string(choice->target) : std::string(" -> no target"));
  if (!choice) return Status::Ok();
  OASIS_ASSIGN_OR_RETURN(const Pose3 here, slam_.Estimate(current));
  StartRevisit({choice->position, here.translation}, 2.0 * (choice->position - here.translation).norm());
  return Status::Ok();
}

// The policy's path from s_begin to s_end as poses at most max_edge apart and at its corners, so
// that a chain of straight edges between them follows the policy.
std::vector<Pose3> SurveySimulator::Impl::NominalPoses(double s_begin, double s_end) const {
  std::vector<Pose3> poses;
  const Eigen::Vector3d start = policy_.PointAt(s_begin);
  Eigen::Vector3d previous = start;
  for (const Eigen::Vector3d& corner : policy_.PathBetween(s_begin, s_end)) {
    const double leg = (corner - previous).norm();
    const int pieces = static_cast<int>(std::ceil(leg / scenario_.active_slam.planner.max_edge_length - 1e-9));
    for (int k = 1; k <= pieces; ++k) {
      const Eigen::Vector3d point = previous + (corner - previous) * (static_cast<double>(k) / pieces);
      if (!poses.empty() && (point - poses.back().translation).norm() < 0.05) continue;
      if ((point - start).norm() < 1e-6) continue;  // no zero-length step
      poses.emplace_back(point, world_.NominalRotation());
    }
    previous = corner;
  }
  return poses;
}

Status SurveySimulator::Impl::PlanProposed(NodeId current) {
  // The look-ahead: the policy's next `lookahead` metres.
  const double s_end = std::min(policy_s_ + scenario_.lookahead, policy_.length());
  const std::vector<Pose3> lookahead = NominalPoses(policy_s_, s_end);
  if (lookahead.empty()) return Status::Ok();
  // With a horizon, the policy after it, up to the horizon or the survey's end.
  std::optional<std::vector<Pose3>> after_lookahead;
  if (const double horizon = scenario_.HorizonLength(); horizon > 0.0) {
    after_lookahead = NominalPoses(s_end, std::min(s_end + horizon, policy_.length()));
  }
  // A plan still being carried out is replaced: it has no outcome to compare with.
  for (const PendingEvent& pending : pending_) result_.planning_events[pending.index].superseded = true;
  pending_.clear();
  PlanningEventRecord event;
  event.keyframe = current;
  event.path_length = path_length_;
  event.actual_uncertainty = std::nan("");
  event.actual_length = std::nan("");
  const StatusOr<PlanResult> plan = PlanOnSnapshot(current, lookahead, std::move(after_lookahead));
  if (!plan.ok() && scenario_.link_oracle == 1) {
    // A study of the planner's decisions must not be quietly biased by events that explored.
    return plan.status().WithContext("planning event at keyframe " + std::to_string(current) +
                                     " with link_oracle = 1");
  }
  if (!plan.ok()) {
    // The survey goes on exploring; the event says why it could not plan.
    event.action = ToString(PlanAction::kExplore);
    event.fallback_reason = plan.status().ToString();
    event.predicted_uncertainty = event.predicted_length = std::nan("");
    LOG(WARNING) << "planning event at keyframe " << current << " explores: " << event.fallback_reason;
    result_.planning_events.push_back(event);
    return Status::Ok();
  }
  event.candidates_propagated = plan->stats.candidates_propagated;
  event.candidates_processed = plan->stats.candidates_processed;
  event.iterations = plan->stats.iterations;
  event.timed_out = plan->status == PlannerStatus::kTimeout;
  event.total_seconds = plan->stats.total_seconds;
  event.seconds_to_best = plan->stats.seconds_to_best;
  event.iterations_to_best = plan->stats.iterations_to_best;
  event.action = ToString(plan->action);
  event.predicted_uncertainty = plan->predicted_uncertainty;
  event.predicted_length = plan->predicted_length;
  event.weighted_uncertainty = plan->weighted_uncertainty;
  event.expected_registrations = plan->expected_registrations;
  result_.planning_events.push_back(event);
  pending_.push_back({static_cast<int>(result_.planning_events.size()) - 1, s_end, path_length_, closures_});
  if (plan->action == PlanAction::kRevisit) {
    std::vector<Eigen::Vector3d> waypoints;
    for (const Pose3& pose : plan->revisit_path) waypoints.push_back(pose.translation);
    StartRevisit(std::move(waypoints), plan->revisit_distance);
  }
  return Status::Ok();
}

StatusOr<PlanResult> SurveySimulator::Impl::PlanOnSnapshot(
    NodeId current, const std::vector<Pose3>& lookahead,
    std::optional<std::vector<Pose3>> after_lookahead) {
  StatusOr<std::shared_ptr<const InformationSnapshot>> snapshot = slam_.Snapshot();
  if (!snapshot.ok()) return snapshot.status().WithContext("SLAM snapshot");
  host_.Dispatch(*std::move(snapshot));
  const PluginState state = host_.states().front();
  if (!state.enabled) return FailedPreconditionError("the active SLAM plugin is disabled: " + state.failure);
  const StatusOr<PlanResult> plan = plugin_->Plan(current, lookahead, std::move(after_lookahead));
  if (!plan.ok()) return plan.status().WithContext("planner");
  return plan;
}

void SurveySimulator::Impl::ResolvePendingEvents() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (policy_s_ + 1e-9 < it->policy_end) {
      ++it;
      continue;
    }
    PlanningEventRecord& event = result_.planning_events[it->index];
    event.actual_uncertainty = result_.keyframes.back().uncertainty;
    event.actual_length = path_length_ - it->path_at_event;
    event.actual_registrations = closures_ - it->closures_at_event;
    event.actual_registrations_to_map = it->closures_to_map;
    it = pending_.erase(it);
  }
}

Status SurveySimulator::Impl::FitFinalSaliency() {
  OASIS_ASSIGN_OR_RETURN(std::shared_ptr<const InformationSnapshot> snapshot, slam_.Snapshot());
  std::vector<Eigen::Vector3d> positions;
  std::vector<double> saliency;
  for (int i = 0; i < snapshot->num_nodes(); ++i) {
    positions.push_back(snapshot->position(i));
    saliency.push_back(snapshot->metadata(i).local_saliency);
  }
  SaliencyGpOptions options;
  options.keyframe_spacing = scenario_.keyframe_spacing;
  options.trackline_spacing = scenario_.trackline_spacing;
  options.survey_plane = world_.GpSurveyPlane();
  if (positions.size() >= 2) {
    OASIS_ASSIGN_OR_RETURN(options, FitSaliencyGpHyperparameters(options, positions, saliency, {}));
  }
  OASIS_ASSIGN_OR_RETURN(SaliencyGp gp, SaliencyGp::Create(options));
  OASIS_RETURN_IF_ERROR(gp.Train(positions, saliency));
  final_saliency_ = std::make_shared<SaliencyGp>(std::move(gp));
  return Status::Ok();
}

StatusOr<SurveyResult> SurveySimulator::Impl::Run(const ProgressCallback& progress) {
  if (!true_poses_.empty()) return FailedPreconditionError("SurveySimulator::Run may be called once");
  const auto wall_start = std::chrono::steady_clock::now();
  result_.scenario = scenario_.name;
  result_.strategy = strategy_;
  result_.seed = seed_;
  result_.threshold = scenario_.uncertainty_threshold;
  if (strategy_ == Strategy::kProposed) OASIS_RETURN_IF_ERROR(SetUpPlugin());

  OASIS_ASSIGN_OR_RETURN(const bool started, StepTo(T_true_.translation, Mode::kExplore));
  (void)started;
  while (true) {
    if (!route_.empty()) {
      OASIS_ASSIGN_OR_RETURN(const Eigen::Vector3d next, NextRoutePoint());
      OASIS_ASSIGN_OR_RETURN(const bool stepped, StepTo(next, Mode::kRevisit));
      (void)stepped;
    } else {
      at_trackline_end_ = next_trackline_end_ < policy_.num_tracklines() &&
                          policy_s_ >= policy_.TracklineEnd(next_trackline_end_) - 1e-9;
      if (at_trackline_end_) ++next_trackline_end_;
      if (policy_s_ >= policy_.length() - 1e-9) break;
      OASIS_RETURN_IF_ERROR(Decide());
      if (!route_.empty()) continue;
      // The next keyframe: Δd along the policy, stopping at the next trackline end.
      double s_next = policy_s_ + scenario_.keyframe_spacing;
      if (next_trackline_end_ < policy_.num_tracklines()) {
        s_next = std::min(s_next, policy_.TracklineEnd(next_trackline_end_));
      }
      // … and at the end of a pending plan's look-ahead, where its outcome is measured.
      for (const PendingEvent& pending : pending_) {
        if (pending.policy_end > policy_s_ + 1e-9) s_next = std::min(s_next, pending.policy_end);
      }
      s_next = std::min(s_next, policy_.length());
      OASIS_ASSIGN_OR_RETURN(const bool stepped, StepTo(policy_.PointAt(s_next), Mode::kExplore));
      (void)stepped;
      exploration_since_event_ += s_next - policy_s_;
      exploration_since_revisit_ += s_next - policy_s_;
      policy_s_ = s_next;
      ResolvePendingEvents();
    }
    if (progress) progress(policy_s_ / policy_.length(), static_cast<int>(result_.keyframes.size()));
  }
  OASIS_RETURN_IF_ERROR(slam_.Optimize());
  for (KeyframeRecord& record : result_.keyframes) {
    OASIS_ASSIGN_OR_RETURN(const Pose3 final_estimate, slam_.Estimate(record.id));
    record.final_estimate = final_estimate.translation;
  }
  OASIS_RETURN_IF_ERROR(FitFinalSaliency());
  if (plugin_ != nullptr) {
    result_.link_reliability = plugin_->link_reliability().bins();
    OASIS_RETURN_IF_ERROR(host_.StopAll());
  }
  result_.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (imagery_ != nullptr) {
    result_.imagery = imagery_->name();
    result_.imagery_timings = imagery_->timings();
  }
  return result_;
}

StatusOr<std::unique_ptr<SurveySimulator>> SurveySimulator::Create(
    const Scenario& scenario, Strategy strategy, unsigned seed, std::unique_ptr<KeyframeImagery> imagery) {
  OASIS_RETURN_IF_ERROR(scenario.Validate());
  return std::unique_ptr<SurveySimulator>(
      new SurveySimulator(std::make_unique<Impl>(scenario, strategy, seed, std::move(imagery))));
}

SurveySimulator::SurveySimulator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SurveySimulator::~SurveySimulator() = default;

StatusOr<SurveyResult> SurveySimulator::Run(const ProgressCallback& progress) { return impl_->Run(progress); }
const World& SurveySimulator::world() const { return impl_->world(); }
std::shared_ptr<const SaliencyGp> SurveySimulator::final_saliency() const {
  return impl_->final_saliency();
}

}  // namespace oasis::survey
