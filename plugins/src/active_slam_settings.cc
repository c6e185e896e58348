#include "oasis/plugins/active_slam_settings.h"

#include <cmath>
#include <type_traits>
#include <utility>

#include <glog/logging.h>

#include "oasis/base/number_text.h"

namespace oasis {
namespace {

// The keys of earlier releases, still read (with a warning) by FromConfig.
constexpr std::pair<const char*, const char*> kRenamedKeys[] = {
    {"threshold", "uncertainty_threshold"},   {"d_upper", "max_revisit_distance"},
    {"beta", "max_candidates_per_vertex"},    {"max_edge", "max_edge_length"},
    {"spacing", "pose_spacing"},              {"links", "max_links_per_pose"},
    {"horizon", "horizon_length"},            {"speed", "vehicle_speed"},
    // oasis_plan's flags of earlier releases.
    {"gp_length_scale", "length_scale"},      {"gp_signal_variance", "signal_variance"},
    {"gp_noise_variance", "noise_variance"},  {"gp_kernel", "kernel_form"},
};

// The longest time budget: beyond it the steady clock's nanoseconds could overflow.
constexpr double kMaxBudgetMs = 1e9;

// Every key of the settings, once: `visit(name, doc, field)` for each. Each visitor below
// (reading a config, writing one, listing the keys) overloads its call for the fields' types.
template <typename Settings, typename Visitor>
void VisitKeys(Settings& s, Visitor& visit) {
  auto& p = s.planner;
  visit("alpha", "α: weight of uncertainty against revisit distance in the cost C(P), [0, 1]",
        p.alpha);
  visit("uncertainty_threshold",
        "U_upper: the uncertainty to hold while exploring (m-rad for det), > 0",
        p.uncertainty_threshold);
  visit("max_revisit_distance", "d_upper: the longest revisit allowed, metres, > 0",
        p.max_revisit_distance);
  visit("max_candidates_per_vertex", "β: candidate paths kept per roadmap vertex, >= 1",
        p.max_candidates_per_vertex);
  visit("max_edge_length", "η: the longest roadmap edge made toward a sample, metres, > 0",
        p.max_edge_length);
  visit("near_radius", "the roadmap's connection radius, metres, >= max_edge_length",
        p.near_radius);
  visit("pose_spacing", "Δd: spacing of the virtual poses along roadmap edges, metres, > 0",
        p.pose_spacing);
  visit("max_links_per_pose", "n_plink: registrations proposed per virtual pose, >= 0",
        p.max_links_per_pose);
  visit("min_link_probability",
        "registrations less likely than this carry no information, [0, 1]",
        p.min_link_probability);
  visit("link_order",
        "which targets the robot's SLAM tries: gain (information gain x saliency) or saliency "
        "(the most salient)",
        p.link_order, &ParseLinkOrder);
  visit("utility", "the utility U: det (D-optimality, det^(1/6)) or trace (A-optimality)",
        p.utility, &ParseUtilityCriterion);
  visit("evaluator",
        "candidate evaluation, both exact: reduced (cost independent of the map) or reference "
        "(a sparse Cholesky of the path's information per candidate)",
        p.evaluator, &ParseEvaluator);
  visit("expected_uncertainty_samples",
        "outcome samples of E[U] over the registrations' outcomes; 0: the P_L-weighted U, "
        "[0, 1e6]",
        p.expected_uncertainty_samples);
  visit("ages_along_path",
        "the two paths step 2 compares take targets' ages along themselves", p.ages_along_path);
  visit("prune_dominated", "drop a candidate another at its vertex dominates in U and d",
        p.prune_dominated);
  visit("prune_by_cost_bound", "drop a candidate whose distance alone costs more than exploring",
        p.prune_by_cost_bound);
  visit("horizon_length",
        "H: metres of exploration after a path whose mean U the objective scores "
        "(docs/objective.md); 0: U at the path's end, >= 0",
        p.horizon_length);
  visit("seed", "seed of the planner's sampler", p.seed);

  visit("budget_ms", "time budget of a planning event, milliseconds, <= 1e9; 0: none",
        s.budget_ms);
  visit("iterations", "iteration budget of a planning event; 0: none", s.iterations);

  auto& gp = s.gp;
  visit("keyframe_spacing", "Δd: along-track keyframe spacing (GP unit, odometry step), metres",
        gp.keyframe_spacing);
  visit("trackline_spacing", "Δh: cross-track trackline spacing (GP unit), metres",
        gp.trackline_spacing);
  visit("survey_heading", "ψ: the tracklines' heading about world z from world x, radians",
        gp.survey_heading);
  visit("survey_plane",
        "horizontal (seafloor), vertical (hull, horizontal tracklines) or vertical_lanes (hull, "
        "tracklines down it)",
        gp.survey_plane, &ParseSurveyPlane);
  visit("length_scale", "l: the GP kernel's support, scaled survey units (the fit's start)",
        gp.length_scale);
  visit("cross_track_length_ratio", "ρ: the kernel's support across tracklines is ρ l",
        gp.cross_track_length_ratio);
  visit("signal_variance", "σ0: the GP's prior variance (the fit's start)", gp.signal_variance);
  visit("noise_variance", "σn²: the GP's observation noise (the fit's start)",
        gp.noise_variance);
  visit("kernel_form", "the GP kernel's form: product or isotropic (METHOD §3)", gp.kernel_form,
        &ParseKernelForm);
  visit("prior_mean", "the GP's prior mean: constant (constant_prior_mean) or training_mean",
        gp.prior_mean, &ParsePriorMean);
  visit("constant_prior_mean", "m: the GP's constant prior mean, [0, 1]",
        gp.constant_prior_mean);
  visit("survey_origin",
        "x,y,z: the survey frame's origin in the world, metres (keeps coordinates such as UTM "
        "small)",
        gp.survey_origin);
  visit("batch_sharing_min_nonzeros",
        "GP batch predictions share substitutions from this many factor non-zeros (speed only)",
        gp.batch_sharing_min_nonzeros);
  visit("fit_gp", "fit the GP's hyperparameters to the keyframes", s.fit_gp);
  visit("fit_gp_every", "refit the hyperparameters on every N-th snapshot, >= 1",
        s.fit_gp_every);
  visit("calibrate_saliency",
        "recalibrate the GP's predictions against each new keyframe's image", s.calibrate_saliency);
  visit("warm_start", "sample the previous event's best revisit first", s.warm_start);

  visit("footprint", "metres: keyframes closer than this overlap, > 0", s.footprint);
  visit("min_link_age", "seconds: no registration with keyframes younger than this, >= 0",
        s.min_link_age);
  visit("vehicle_speed",
        "m/s: targets' ages are taken when the robot can reach a virtual pose; 0: now, >= 0",
        s.vehicle_speed);
  visit("odometry_sigma",
        "odometry noise per Δd step: x,y,z (m), roll,pitch,yaw (rad), each > 0",
        s.sensors.odometry_sigma);
  visit("registration_sigma", "registration noise: azimuth,elevation,rotation (rad), each > 0",
        s.sensors.registration_sigma);
  visit("depth_sigma", "depth sensor noise, metres; 0: none", s.sensors.depth_sigma);
  visit("attitude_sigma", "roll and pitch sensor noise, radians; 0: none",
        s.sensors.attitude_sigma);
  visit("camera", "the camera's mounting: down (seafloor) or forward (hull)", s.camera,
        &ParseCameraMount);
  visit("region",
        "a0,b0,length_u,length_v: the sampled rectangle in the survey plane (survey-frame "
        "coordinates); absent: the keyframes' box grown by region_margin",
        s.region);
  visit("region_margin", "metres the keyframes' box is grown by, >= 0", s.region_margin);
}

std::string NumberList(const double* values, int count) {
  return ExactNumberList(values, count, ",");
}

// Writes each field's text.
class Writer {
 public:
  explicit Writer(PluginConfig* config) : config_(config) {}
  void operator()(const char* key, const char*, double value) { Set(key, ExactNumber(value)); }
  void operator()(const char* key, const char*, int value) { Set(key, std::to_string(value)); }
  void operator()(const char* key, const char*, std::uint32_t value) {
    Set(key, std::to_string(value));
  }
  void operator()(const char* key, const char*, std::int64_t value) {
    Set(key, std::to_string(value));
  }
  void operator()(const char* key, const char*, bool value) { Set(key, value ? "true" : "false"); }
  void operator()(const char* key, const char*, const Eigen::Vector3d& value) {
    Set(key, NumberList(value.data(), 3));
  }
  template <typename Enum, typename Parse>
  void operator()(const char* key, const char*, Enum value, Parse) {
    Set(key, ToString(value));
  }
  template <std::size_t N>
  void operator()(const char* key, const char*, const std::array<double, N>& values) {
    Set(key, NumberList(values.data(), static_cast<int>(N)));
  }
  template <std::size_t N>
  void operator()(const char* key, const char* doc, const std::optional<std::array<double, N>>& values) {
    if (values.has_value()) (*this)(key, doc, *values);
  }

 private:
  // Keys and the texts above are always valid config text.
  void Set(const char* key, const std::string& text) { CHECK(config_->Set(key, text).ok()) << key; }
  PluginConfig* config_;
};

// Reads each field the config holds, under its key or the key it had before.
class Reader {
 public:
  explicit Reader(const PluginConfig& config) : config_(config) {}
  const Status& status() const { return status_; }

  void operator()(const char* key, const char*, double& value) {
    Read(key, [&](const std::string& name) { return Assign(config_.GetDouble(name), &value); });
  }
  void operator()(const char* key, const char*, int& value) {
    Read(key, [&](const std::string& name) { return Assign(config_.GetInt(name), &value); });
  }
  void operator()(const char* key, const char*, std::uint32_t& value) {
    Read(key, [&](const std::string& name) {
      return ReadInteger(name, &ParseUnsigned32, "an integer in [0, 4294967295]", &value);
    });
  }
  void operator()(const char* key, const char*, std::int64_t& value) {
    Read(key, [&](const std::string& name) {
      return ReadInteger(name, &ParseInteger64, "a 64-bit integer", &value);
    });
  }
  void operator()(const char* key, const char*, Eigen::Vector3d& value) {
    Read(key, [&](const std::string& name) {
      std::array<double, 3> values;
      OASIS_RETURN_IF_ERROR(ReadList(name, &values));
      value = Eigen::Vector3d(values[0], values[1], values[2]);
      return Status::Ok();
    });
  }
  void operator()(const char* key, const char*, bool& value) {
    Read(key, [&](const std::string& name) { return Assign(config_.GetBool(name), &value); });
  }
  template <typename Enum>
  void operator()(const char* key, const char*, Enum& value,
                  StatusOr<Enum> (*parse)(std::string_view)) {
    Read(key, [&](const std::string& name) -> Status {
      OASIS_ASSIGN_OR_RETURN(const std::string text, config_.GetString(name));
      StatusOr<Enum> parsed = parse(text);
      if (!parsed.ok()) return parsed.status().WithContext("config key '" + name + "'");
      value = *parsed;
      return Status::Ok();
    });
  }
  template <std::size_t N>
  void operator()(const char* key, const char*, std::array<double, N>& values) {
    Read(key, [&](const std::string& name) { return ReadList(name, &values); });
  }
  template <std::size_t N>
  void operator()(const char* key, const char*, std::optional<std::array<double, N>>& values) {
    Read(key, [&](const std::string& name) {
      values.emplace();
      return ReadList(name, &*values);
    });
  }

 private:
  template <typename T>
  static Status Assign(StatusOr<T> read, T* value) {
    if (!read.ok()) return read.status();
    *value = *read;
    return Status::Ok();
  }

  template <typename T>
  Status ReadInteger(const std::string& name, std::optional<T> (*parse)(std::string_view),
                     const char* expected, T* value) const {
    OASIS_ASSIGN_OR_RETURN(const std::string text, config_.GetString(name));
    const std::optional<T> number = parse(text);
    if (!number.has_value()) {
      return InvalidArgumentError("config key '" + name + "': '" + text + "' is not " + expected);
    }
    *value = *number;
    return Status::Ok();
  }

  // "a, b, c" → N finite numbers, or InvalidArgument naming the key.
  template <std::size_t N>
  Status ReadList(const std::string& name, std::array<double, N>* values) const {
    OASIS_ASSIGN_OR_RETURN(const std::string text, config_.GetString(name));
    const std::vector<std::string_view> items = SplitList(text);
    if (items.size() != N) {
      return InvalidArgumentError("config key '" + name + "': expected " + std::to_string(N) +
                                  " comma-separated numbers, got '" + text + "'");
    }
    for (std::size_t k = 0; k < N; ++k) {
      const std::optional<double> number = ParseNumber(items[k]);
      if (!number.has_value() || !std::isfinite(*number)) {
        return InvalidArgumentError("config key '" + name + "': '" + std::string(items[k]) +
                                    "' is not a finite number");
      }
      (*values)[k] = *number;
    }
    return Status::Ok();
  }

  // Reads `key`, or the key it replaced (with a warning); both present is an error.
  template <typename ReadFn>
  void Read(const char* key, ReadFn read) {
    if (!status_.ok()) return;
    std::string name = key;
    for (const auto& [old_key, new_key] : kRenamedKeys) {
      if (name != new_key || !config_.Has(old_key)) continue;
      if (config_.Has(new_key)) {
        status_ = InvalidArgumentError("config keys '" + std::string(old_key) + "' and '" +
                                       new_key + "' name the same setting: give only '" +
                                       new_key + "'");
        return;
      }
      LOG(WARNING) << "config key '" << old_key << "' is deprecated: use '" << new_key << "'";
      name = old_key;
    }
    if (config_.Has(name)) status_ = read(name);
  }

  const PluginConfig& config_;
  Status status_ = Status::Ok();
};

// Lists each key with its documentation and value text.
class Lister {
 public:
  std::vector<ActiveSlamSettings::Key> keys;
  template <typename T, typename... Parse>
  void operator()(const char* key, const char* doc, const T& value, Parse... parse) {
    PluginConfig config;
    Writer writer(&config);
    writer(key, doc, value, parse...);
    const std::string text = config.Has(key) ? *config.GetString(key) : std::string();
    keys.push_back({key, doc, text, std::is_same_v<T, bool>});
  }
};

Status KeyError(const std::string& key, const std::string& requirement, double value) {
  return InvalidArgumentError("ActiveSlamSettings." + key + " must be " + requirement + ", got " +
                              ExactNumber(value));
}

}  // namespace

Status ActiveSlamSettings::Validate() const {
  OASIS_RETURN_IF_ERROR(planner.Validate());
  if (!(budget_ms >= 0.0 && budget_ms <= kMaxBudgetMs)) {
    return KeyError("budget_ms", "in [0, 1e9] (milliseconds)", budget_ms);
  }
  if (iterations < 0) return KeyError("iterations", ">= 0", iterations);
  if (budget_ms == 0.0 && iterations == 0) {
    return InvalidArgumentError(
        "ActiveSlamSettings.budget_ms and iterations: need a positive time or iteration budget");
  }
  OASIS_RETURN_IF_ERROR(gp.Validate());
  if (fit_gp_every < 1) return KeyError("fit_gp_every", ">= 1", fit_gp_every);
  if (!(footprint > 0.0 && std::isfinite(footprint))) {
    return KeyError("footprint", "finite and > 0", footprint);
  }
  if (!(min_link_age >= 0.0 && std::isfinite(min_link_age))) {
    return KeyError("min_link_age", "finite and >= 0 (seconds)", min_link_age);
  }
  if (!(vehicle_speed >= 0.0 && std::isfinite(vehicle_speed))) {
    return KeyError("vehicle_speed", "finite and >= 0 (m/s)", vehicle_speed);
  }
  OASIS_RETURN_IF_ERROR(sensors.Validate());
  if (region.has_value()) {
    for (int k = 0; k < 4; ++k) {
      const double value = (*region)[k];
      if (!std::isfinite(value) || (k >= 2 && !(value > 0.0))) {
        return KeyError("region[" + std::to_string(k) + "]",
                        k >= 2 ? "finite and > 0 (a length)" : "finite", value);
      }
    }
  }
  if (!(region_margin >= 0.0 && std::isfinite(region_margin))) {
    return KeyError("region_margin", "finite and >= 0", region_margin);
  }
  return Status::Ok();
}

StatusOr<ActiveSlamSettings> ActiveSlamSettings::FromConfig(const PluginConfig& config,
                                                            const ActiveSlamSettings& base) {
  ActiveSlamSettings settings = base;
  OASIS_RETURN_IF_ERROR(settings.ReadFrom(config));
  OASIS_RETURN_IF_ERROR(settings.Validate());
  return settings;
}

Status ActiveSlamSettings::ReadFrom(const PluginConfig& config) {
  Reader reader(config);
  VisitKeys(*this, reader);
  return reader.status();
}

StatusOr<ActiveSlamSettings> ActiveSlamSettings::FromConfig(const PluginConfig& config) {
  return FromConfig(config, ActiveSlamSettings());
}

PluginConfig ActiveSlamSettings::ToConfig() const {
  PluginConfig config;
  Writer writer(&config);
  VisitKeys(*this, writer);
  return config;
}

std::vector<ActiveSlamSettings::Key> ActiveSlamSettings::Keys() {
  const ActiveSlamSettings defaults;
  Lister lister;
  VisitKeys(defaults, lister);
  return lister.keys;
}

std::vector<std::pair<std::string, std::string>> ActiveSlamSettings::RenamedKeys() {
  std::vector<std::pair<std::string, std::string>> renamed;
  for (const auto& [old_key, new_key] : kRenamedKeys) renamed.emplace_back(old_key, new_key);
  return renamed;
}

std::optional<std::string> ActiveSlamSettings::GivenKey(const PluginConfig& config,
                                                        const std::string& key) {
  if (config.Has(key)) return key;
  for (const auto& [old_key, new_key] : kRenamedKeys) {
    if (key == new_key && config.Has(old_key)) return std::string(old_key);
  }
  return std::nullopt;
}

bool operator==(const ActiveSlamSettings& a, const ActiveSlamSettings& b) {
  return a.ToConfig().values() == b.ToConfig().values();
}

namespace {

// The settings' region, or the keyframes' (and the current pose's) bounding box grown by the
// margin, in the survey plane through the current pose.
SurveyRegion RegionFor(const ActiveSlamSettings& settings, const InformationSnapshot& snapshot,
                       const Pose3& current) {
  // The region's axes are the survey frame's along-track and cross-track axes (horizontal: x, y
  // at the heading; vertical: the along-track axis and world z), its offset along the plane's
  // normal the current pose's.
  const SurveyMetric metric(settings.gp);
  SurveyRegion region;
  region.axis_u = metric.rotation_world_survey().col(0);
  region.axis_v = metric.rotation_world_survey().col(1);
  const Eigen::Vector3d normal = region.axis_u.cross(region.axis_v);
  const auto in_plane = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(region.axis_u.dot(p), region.axis_v.dot(p));
  };
  Eigen::Vector2d low, high;
  if (settings.region.has_value()) {
    const std::array<double, 4>& box = *settings.region;
    low = Eigen::Vector2d(box[0], box[1]);
    high = low + Eigen::Vector2d(box[2], box[3]);
  } else {
    low = high = in_plane(current.translation);
    for (int i = 0; i < snapshot.num_nodes(); ++i) {
      low = low.cwiseMin(in_plane(snapshot.position(i)));
      high = high.cwiseMax(in_plane(snapshot.position(i)));
    }
    low.array() -= settings.region_margin;
    high.array() += settings.region_margin;
  }
  region.origin = low.x() * region.axis_u + low.y() * region.axis_v +
                  normal.dot(current.translation) * normal;
  region.length_u = high.x() - low.x();
  region.length_v = high.y() - low.y();
  return region;
}

}  // namespace

StatusOr<PlanningProblem> MakePlanningProblem(const ActiveSlamSettings& settings,
                                              PlanningInputs inputs) {
  if (inputs.snapshot == nullptr) return InvalidArgumentError("PlanningInputs.snapshot is null");
  OASIS_ASSIGN_OR_RETURN(const int current, inputs.snapshot->IndexOf(inputs.current_node));
  PlanningProblem problem;
  problem.region = RegionFor(settings, *inputs.snapshot, inputs.snapshot->mean(current));
  problem.snapshot = std::move(inputs.snapshot);
  problem.current_node = inputs.current_node;
  problem.lookahead = std::move(inputs.lookahead);
  problem.after_lookahead = std::move(inputs.after_lookahead);
  problem.saliency = std::move(inputs.saliency);
  problem.link_model = std::move(inputs.link_model);
  problem.link_calibration = std::move(inputs.link_calibration);
  problem.saliency_calibration = std::move(inputs.saliency_calibration);
  problem.T_v_c = CameraExtrinsic(settings.camera);
  problem.footprint_radius = settings.footprint;
  problem.min_link_age = settings.min_link_age;
  problem.vehicle_speed = settings.vehicle_speed;
  problem.odometry_information = settings.sensors.OdometryInformation();
  problem.odometry_step_length = settings.gp.keyframe_spacing;
  problem.registration_information = settings.sensors.RegistrationInformation();
  problem.depth_information = settings.sensors.DepthInformation();
  problem.attitude_information = settings.sensors.AttitudeInformation();
  return problem;
}

}  // namespace oasis
