// Scenario: everything that defines a simulated inspection survey (METHOD §1, §8) — the area and
// its tracklines, the true saliency of the imagery, the true registration-success model, the
// sensor noise, the uncertainty threshold and the planner's parameters.
//
// The survey is laid out on a 2-D chart: u ∈ [0, length_u] along the tracklines, v ∈ [0,
// length_v] across them (tracklines at v = 0, Δh, 2Δh, … ≤ length_v).
//   seafloor: chart (u, v) is world (x, y); the vehicle holds depth `depth` (world z = −depth),
//             heading 0, camera looking down at the seafloor `altitude` metres below.
//   hull:     the hull is the vertical plane world y = 0; the vehicle holds a standoff of
//             `standoff` metres (world y = −standoff), faces the hull (heading +90°) and its
//             camera looks forward at it. With horizontal hull tracklines chart u is world x and
//             v the depth below the top trackline (world z = −(depth + v)); with vertical ones
//             (lanes down and up the hull) u is the depth below `depth` and v is world x.
// Built-in scenarios: BuiltinScenario(name). Users write their own in a scenario file
// (scenario_file.h, docs/scenario_file.md).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "oasis/base/status.h"
#include "oasis/planning/sensor_model.h"
#include "oasis/plugins/active_slam_settings.h"

namespace oasis::survey {

enum class SurveyKind { kSeafloor, kHull };
const char* ToString(SurveyKind kind);
// "seafloor" | "hull"; InvalidArgument naming the text otherwise.
StatusOr<SurveyKind> ParseSurveyKind(const std::string& text);

// How a hull survey's tracklines run: horizontally (stacked in depth) or vertically (lanes down
// and up the hull, stepped along it).
enum class HullTracklines { kHorizontal, kVertical };
const char* ToString(HullTracklines tracklines);
// "horizontal" | "vertical"; InvalidArgument naming the text otherwise.
StatusOr<HullTracklines> ParseHullTracklines(const std::string& text);

// A rectangle of the chart with its true image saliency S_L ∈ [0, 1].
struct SaliencyPatch {
  double u_min = 0.0, v_min = 0.0, u_max = 0.0, v_max = 0.0;  // metres, min < max
  double saliency = 0.0;
};

// ActiveSlamSettings' defaults, with the scenarios' deterministic budget: 200 iterations (and the
// 1000 ms cap), the GP refitted on every 5th snapshot.
ActiveSlamSettings DefaultScenarioPlanner();

// The planner keys the simulator sets from the scenario's own fields, which a scenario file
// therefore does not give.
const std::vector<std::string>& ScenarioDerivedPlannerKeys();

struct Scenario {
  std::string name = "custom";
  SurveyKind kind = SurveyKind::kSeafloor;

  // --- Area and nominal policy (boustrophedon tracklines) ---
  double length_u = 10.0;           // trackline length, metres, > 0
  double length_v = 4.0;            // extent across tracklines, metres, ≥ 0
  double trackline_spacing = 0.6;   // Δh, metres, > 0
  double keyframe_spacing = 0.5;    // Δd, metres between keyframes, > 0
  double depth = 5.0;               // seafloor: survey depth; hull: top trackline's depth; ≥ 0
  double standoff = 1.5;            // hull only: distance from the hull, metres, > 0
  double altitude = 2.0;            // seafloor only: the vehicle's height above the seafloor (at world z = −(depth + altitude)), metres, > 0
  HullTracklines hull_tracklines = HullTracklines::kHorizontal;  // hull only
  double speed = 0.25;              // metres per second (keyframe time stamps only), > 0

  // --- Imagery: the true local saliency (later patches override earlier ones) ---
  double background_saliency = 0.15;   // [0, 1]
  std::vector<SaliencyPatch> patches;
  double saliency_noise = 0.03;        // σ of a keyframe's measured S_L around the truth, ≥ 0

  // --- The true registration model (the planner never reads it: it learns its own) ---
  // Two keyframes whose true camera positions are closer than `footprint` (in the chart) register
  // with probability  registration_max / (1 + exp(−registration_steepness ·
  // (min(S_a, S_b) − registration_midpoint))), S the true saliencies.
  double footprint = 1.5;              // metres, > 0; also the planner's footprint radius
  double registration_max = 0.9;       // (0, 1]
  double registration_midpoint = 0.5;  // [0, 1]
  double registration_steepness = 12.0;  // > 0
  // Registrations SLAM attempts per new keyframe (the nearest overlapping past keyframes, by the
  // SLAM estimate, at least 2·footprint of path back); also the planner's n_plink. ≥ 0.
  int links_per_keyframe = 2;
  // The fraction of successful registrations that are false matches: the attempt reports
  // success with a wrong measurement (a random bearing and a rotation up to 0.5 rad off).
  // [0, 1], default 0. Drawn only when > 0, so 0 leaves every other random draw as it was.
  double false_registration_rate = 0.0;

  // --- SLAM ---
  // 1: SLAM screens each registration before adding it — a χ² test (5 DOF, 99.9 %) of its
  // innovation against the current estimate and its covariance — and gives the ones it keeps a
  // Cauchy loss (scale 3σ). 1 is the default; 0: every registration is added as measured.
  int screen_registrations = 1;

  // --- Sensor noise (1σ) ---
  // Odometry per Δd of travel: x, y, z (m), roll, pitch, yaw (rad), in the vehicle frame; a step
  // of s metres gets s/Δd times the variance.
  // The vehicle's true noise; the planner is given the same (ActiveSlamSettings::sensors). Depth
  // and attitude σ > 0 here: the simulated vehicle has both sensors.
  SensorModel sensors = {{0.005, 0.005, 0.005, 0.001, 0.001, 0.002}, {0.01, 0.01, 0.005}, 0.01, 0.002};

  // --- Mission ---
  double uncertainty_threshold = 1e-2;  // U_upper, m-rad (D-optimality), > 0
  double plan_every = 5.0;      // metres of exploration between planning events (also at every trackline end), > 0
  double lookahead = 4.0;       // metres of the nominal policy given to the planner, > 0
  int det_every = 2;            // DET: retrace every det_every-th trackline, ≥ 1
  double pdn_trigger = 1.0;     // PDN revisits when U exceeds pdn_trigger · U_upper, > 0

  // --- Planner (METHOD §5–6) ---
  // The proposed strategy's planner settings. The simulator sets those it takes from the scenario
  // itself (ScenarioDerivedPlannerKeys: U_upper, Δd, n_plink, the survey metric, the footprint,
  // the speed, the sensor noise, the camera, the region, the horizon and the seed) and reads the
  // rest from here. Defaults: ActiveSlamSettings', with iterations 200 (the deterministic budget,
  // ≥ 1) and fit_gp_every 5.
  ActiveSlamSettings active_slam = DefaultScenarioPlanner();
  // Metres of exploration after a candidate whose mean U the objective scores, along the
  // nominal policy with the registrations it expects (docs/objective.md;
  // RrgPlannerOptions::horizon_length), ≥ 0; 0: U at the end of the look-ahead, the paper's
  // objective. Absent (the default): one trackline, HorizonLength().
  std::optional<double> horizon;
  // 1: the planner takes every registration probability from the scenario's true registration
  // model at the true saliencies, instead of learning it (PlanningProblem::link_oracle): a study
  // of how much better predictions could buy. 0 or 1.
  int link_oracle = 0;

  // The chart's tracklines: their v coordinates (0, Δh, … ≤ length_v + 1e-9).
  std::vector<double> TracklineOffsets() const;
  // InvalidArgument naming the first invalid field and its value ("scenario 'x': field
  // 'trackline_spacing' must be > 0, got -1").
  // The horizon in metres: `horizon`, or one trackline's length (length_u) when it is absent.
  double HorizonLength() const { return horizon.value_or(length_u); }
  Status Validate() const;
};

// The built-in scenarios (METHOD §8): "basin-alternating", "basin-band", "hull-patches",
// "hull-large". NotFound listing the names otherwise.
StatusOr<Scenario> BuiltinScenario(const std::string& name);
std::vector<std::string> BuiltinScenarioNames();

}  // namespace oasis::survey
