#include "oasis/survey/scenario.h"

#include <cmath>
#include <sstream>

namespace oasis::survey {
namespace {

std::string Number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Checks one field; `ok` says whether its value is valid, `rule` how it must be.
class FieldChecker {
 public:
  explicit FieldChecker(const std::string& scenario) : scenario_(scenario) {}
  FieldChecker& Check(const char* field, double value, bool ok, const char* rule) {
    if (status_.ok() && !(ok && std::isfinite(value))) {
      status_ = InvalidArgumentError("scenario '" + scenario_ + "': field '" + field + "' must be " +
                                     rule + ", got " + Number(value));
    }
    return *this;
  }
  const Status& status() const { return status_; }

 private:
  std::string scenario_;
  Status status_ = Status::Ok();
};

}  // namespace

const char* ToString(SurveyKind kind) {
  return kind == SurveyKind::kSeafloor ? "seafloor" : "hull";
}

StatusOr<SurveyKind> ParseSurveyKind(const std::string& text) {
  if (text == "seafloor") return SurveyKind::kSeafloor;
  if (text == "hull") return SurveyKind::kHull;
  return InvalidArgumentError("survey kind must be 'seafloor' or 'hull', got '" + text + "'");
}

const char* ToString(HullTracklines tracklines) {
  return tracklines == HullTracklines::kHorizontal ? "horizontal" : "vertical";
}

StatusOr<HullTracklines> ParseHullTracklines(const std::string& text) {
  if (text == "horizontal") return HullTracklines::kHorizontal;
  if (text == "vertical") return HullTracklines::kVertical;
  return InvalidArgumentError("hull tracklines must be 'horizontal' or 'vertical', got '" + text + "'");
}

std::vector<double> Scenario::TracklineOffsets() const {
  std::vector<double> offsets;
  if (!(trackline_spacing > 0.0)) return offsets;
  for (int i = 0; i * trackline_spacing <= length_v + 1e-9; ++i) offsets.push_back(i * trackline_spacing);
  return offsets;
}

Status Scenario::Validate() const {
  FieldChecker c(name);
  c.Check("length_u", length_u, length_u > 0.0, "> 0")
      .Check("length_v", length_v, length_v >= 0.0, ">= 0")
      .Check("trackline_spacing", trackline_spacing, trackline_spacing > 0.0, "> 0")
      .Check("keyframe_spacing", keyframe_spacing, keyframe_spacing > 0.0, "> 0")
      .Check("depth", depth, depth >= 0.0, ">= 0")
      .Check("standoff", standoff, standoff > 0.0, "> 0")
      .Check("altitude", altitude, altitude > 0.0, "> 0")
      .Check("speed", speed, speed > 0.0, "> 0")
      .Check("background_saliency", background_saliency,
             background_saliency >= 0.0 && background_saliency <= 1.0, "in [0, 1]")
      .Check("saliency_noise", saliency_noise, saliency_noise >= 0.0, ">= 0")
      .Check("footprint", footprint, footprint > 0.0, "> 0")
      .Check("registration_max", registration_max, registration_max > 0.0 && registration_max <= 1.0,
             "in (0, 1]")
      .Check("registration_midpoint", registration_midpoint,
             registration_midpoint >= 0.0 && registration_midpoint <= 1.0, "in [0, 1]")
      .Check("registration_steepness", registration_steepness, registration_steepness > 0.0, "> 0")
      .Check("links_per_keyframe", links_per_keyframe, links_per_keyframe >= 0, ">= 0")
      .Check("false_registration_rate", false_registration_rate,
             false_registration_rate >= 0.0 && false_registration_rate <= 1.0, "in [0, 1]")
      .Check("screen_registrations", screen_registrations,
             screen_registrations == 0 || screen_registrations == 1, "0 or 1")
      .Check("depth_sigma", sensors.depth_sigma, sensors.depth_sigma > 0.0, "> 0")
      .Check("attitude_sigma", sensors.attitude_sigma, sensors.attitude_sigma > 0.0, "> 0")
      .Check("uncertainty_threshold", uncertainty_threshold, uncertainty_threshold > 0.0, "> 0")
      .Check("plan_every", plan_every, plan_every > 0.0, "> 0")
      .Check("lookahead", lookahead, lookahead > 0.0, "> 0")
      .Check("det_every", det_every, det_every >= 1, ">= 1")
      .Check("pdn_trigger", pdn_trigger, pdn_trigger > 0.0, "> 0")
      .Check("iterations", active_slam.iterations, active_slam.iterations >= 1, ">= 1")
      .Check("link_oracle", link_oracle, link_oracle == 0 || link_oracle == 1, "0 or 1")
      .Check("horizon_length", HorizonLength(),
             HorizonLength() >= 0.0 && std::isfinite(HorizonLength()), "finite and >= 0");
  for (int i = 0; i < 6; ++i) {
    c.Check("odometry_sigma", sensors.odometry_sigma[i], sensors.odometry_sigma[i] > 0.0,
            "> 0 (all six)");
  }
  for (int i = 0; i < 3; ++i) {
    c.Check("registration_sigma", sensors.registration_sigma[i],
            sensors.registration_sigma[i] > 0.0, "> 0 (all three)");
  }
  OASIS_RETURN_IF_ERROR(c.status());
  OASIS_RETURN_IF_ERROR(active_slam.Validate().WithContext("scenario '" + name + "': planner"));
  // The simulator sets these from the scenario: a value here would be silently replaced.
  const PluginConfig given = active_slam.ToConfig();
  const PluginConfig defaults = DefaultScenarioPlanner().ToConfig();
  for (const std::string& key : ScenarioDerivedPlannerKeys()) {
    if (given.values().count(key) == defaults.values().count(key) &&
        (given.values().count(key) == 0 || given.values().at(key) == defaults.values().at(key))) {
      continue;
    }
    return InvalidArgumentError("scenario '" + name + "': planner key '" + key +
                                "' is taken from the scenario's own fields; leave it at its "
                                "default (docs/scenario_file.md)");
  }
  for (size_t i = 0; i < patches.size(); ++i) {
    const SaliencyPatch& p = patches[i];
    const std::string which = "scenario '" + name + "': patch " + std::to_string(i + 1) + " ";
    const bool finite = std::isfinite(p.u_min) && std::isfinite(p.u_max) && std::isfinite(p.v_min) &&
                        std::isfinite(p.v_max);
    if (!finite || !(p.u_min < p.u_max) || !(p.v_min < p.v_max)) {
      return InvalidArgumentError(which + "must have u_min < u_max and v_min < v_max, got u [" +
                                  Number(p.u_min) + ", " + Number(p.u_max) + "], v [" +
                                  Number(p.v_min) + ", " + Number(p.v_max) + "]");
    }
    if (!(p.saliency >= 0.0 && p.saliency <= 1.0)) {
      return InvalidArgumentError(which + "saliency must be in [0, 1], got " + Number(p.saliency));
    }
  }
  return Status::Ok();
}

ActiveSlamSettings DefaultScenarioPlanner() {
  ActiveSlamSettings settings;
  settings.iterations = 200;
  settings.budget_ms = 1000.0;
  settings.fit_gp_every = 5;
  return settings;
}

const std::vector<std::string>& ScenarioDerivedPlannerKeys() {
  static const std::vector<std::string> keys = {
      "uncertainty_threshold", "pose_spacing",      "max_links_per_pose", "link_order",
      "seed",                  "horizon_length",    "keyframe_spacing",   "trackline_spacing",
      "survey_heading",        "survey_plane",      "footprint",          "min_link_age",
      "vehicle_speed",         "odometry_sigma",    "registration_sigma", "depth_sigma",
      "attitude_sigma",        "camera",            "region",             "region_margin"};
  return keys;
}

std::vector<std::string> BuiltinScenarioNames() {
  return {"basin-alternating", "basin-band", "hull-patches", "hull-large"};
}

StatusOr<Scenario> BuiltinScenario(const std::string& name) {
  Scenario s;
  s.name = name;
  if (name == "basin-band") {
    // METHOD §8: ~10 m × 4 m, one salient band along one edge (the first two tracklines).
    s.length_u = 10.0;
    s.length_v = 3.6;
    s.trackline_spacing = 0.6;
    s.patches = {{-1.0, -1.0, 11.0, 0.9, 0.85}};
    s.active_slam.planner.max_revisit_distance = 10.0;  // our calibration: the basin is 10 m long (the paper: 40; see the note)
    // open-loop final U 6.1e-5 (median of seeds 1-5): ends at 1.65x, crosses at ~35%
    s.uncertainty_threshold = 3.7e-5;
  } else if (name == "basin-alternating") {
    // METHOD §8: ~15 m × 6 m, ~8 tracklines, offset salient and non-salient rectangles: each
    // trackline is salient over every other 3.75 m cell (2.25 m of it, centred), offset by one
    // cell from its neighbours, so that salient stretches of neighbouring tracklines are more
    // than a footprint apart and the nominal policy alone closes (almost) no loops.
    s.length_u = 15.0;
    s.length_v = 5.95;
    s.trackline_spacing = 0.85;
    for (int row = 0; row < 8; ++row) {
      const double v0 = (row - 0.5) * s.trackline_spacing;
      for (int column = row % 2; column < 4; column += 2) {
        const double u0 = column * 3.75;
        s.patches.push_back({u0 + 0.75, v0, u0 + 3.0, v0 + s.trackline_spacing, 0.85});
      }
    }
    // open-loop final U 1.15e-4 (median of seeds 1-5): ends at 1.44x, crosses at ~30-40%
    s.uncertainty_threshold = 8.0e-5;
  } else if (name == "hull-patches") {
    // METHOD §8: a hull section ~20 m × 6 m deep, salient patches, one at ~4 m depth. Vertical
    // lanes 1.5 m apart (chart u: depth below 0.5 m, v: along the hull).
    s.kind = SurveyKind::kHull;
    s.hull_tracklines = HullTracklines::kVertical;
    s.length_u = 6.0;
    s.length_v = 19.5;
    s.trackline_spacing = 1.5;
    s.depth = 0.5;
    s.footprint = 2.0;
    s.patches = {{-0.5, 1.0, 2.0, 4.0, 0.85}, {3.0, 9.0, 4.5, 12.0, 0.85}, {0.5, 16.0, 2.5, 19.0, 0.8}};
    // open-loop final U 1.32e-4 (median of seeds 1-5): ends at 1.65x, crosses at ~45%
    s.uncertainty_threshold = 8.0e-5;
    s.active_slam.planner.max_revisit_distance = 100.0;
  } else if (name == "hull-large") {
    // METHOD §8: a hull ~50 m × 8 m deep, mixed saliency; vertical lanes 2 m apart.
    s.kind = SurveyKind::kHull;
    s.hull_tracklines = HullTracklines::kVertical;
    s.length_u = 8.0;
    s.length_v = 50.0;
    s.trackline_spacing = 2.0;
    s.depth = 0.5;
    s.footprint = 2.5;
    s.background_saliency = 0.2;
    s.patches = {{-1.0, 2.0, 2.5, 7.0, 0.8},   {3.0, 12.0, 6.0, 15.0, 0.6}, {-1.0, 18.0, 1.0, 22.0, 0.9},
                 {5.0, 26.0, 9.0, 31.0, 0.75}, {1.0, 34.0, 4.0, 36.0, 0.5}, {-1.0, 40.0, 3.0, 46.0, 0.85},
                 {6.0, 44.0, 9.0, 49.0, 0.7}};
    // open-loop final U 2.23e-4 (median of seeds 1-5): ends at 1.65x, crosses at ~50%
    s.uncertainty_threshold = 1.35e-4;
    s.active_slam.planner.alpha = 0.75;
    s.active_slam.planner.max_revisit_distance = 100.0;
    s.plan_every = 10.0;
  } else {
    std::string names;
    for (const std::string& known : BuiltinScenarioNames()) names += (names.empty() ? "" : ", ") + known;
    return NotFoundError("unknown scenario '" + name + "' (built in: " + names + ")");
  }
  return s;
}

}  // namespace oasis::survey
