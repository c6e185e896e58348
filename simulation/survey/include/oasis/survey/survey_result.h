// SurveyResult: what one simulated survey produced — per keyframe, per registration, per
// planning event — and the summary metrics of METHOD §7 computed from them.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "oasis/base/node_id.h"
#include "oasis/planning/link_calibration.h"
#include "oasis/survey/strategy.h"

namespace oasis::survey {

enum class Mode { kExplore, kRevisit };
const char* ToString(Mode mode);

// What image capture and registration cost in a run (KeyframeImagery; zero for synthetic imagery).
struct ImageryTimings {
  int images = 0;
  int registrations = 0;
  double capture_seconds = 0.0;       // rendering, saliency and features, all images
  double registration_seconds = 0.0;  // all registrations

  ImageryTimings& operator+=(const ImageryTimings& other) {
    images += other.images;
    registrations += other.registrations;
    capture_seconds += other.capture_seconds;
    registration_seconds += other.registration_seconds;
    return *this;
  }
};

struct KeyframeRecord {
  NodeId id = 0;
  double time = 0.0;           // seconds
  double path_length = 0.0;    // metres travelled when it was taken
  Mode mode = Mode::kExplore;
  Eigen::Vector3d true_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d online_estimate = Eigen::Vector3d::Zero();  // the SLAM estimate right after it
  Eigen::Vector3d final_estimate = Eigen::Vector3d::Zero();   // after the survey's last update
  double measured_saliency = 0.0;
  double true_saliency = 0.0;
  double uncertainty = 0.0;    // U = det(Σ)^(1/6) of this keyframe's pose right after it, m-rad
};

struct RegistrationRecord {
  NodeId target = 0, current = 0;
  bool success = false;       // the attempt reported success (a loop closure)
  bool false_match = false;   // … with a wrong measurement (Scenario::false_registration_rate)
  bool rejected = false;      // SLAM's screening refused it (Scenario::screen_registrations)
  // Image registrations (KeyframeImagery) only, for a success: its RANSAC inliers and its errors
  // against the true relation (the angle between the measured and true baselines, and the angle
  // of the rotation error), radians; NaN otherwise. false_match is then measured: an error above
  // kFalseMatchBearing or kFalseMatchRotation.
  int inliers = 0;
  double bearing_error = std::nan("");
  double rotation_error = std::nan("");
};

// Image registrations this far off the truth are counted in false_loop_closures (our grading
// threshold, 3° and 1°: correct registrations of the rendered imagery are within 0.6° and 0.3°
// for well-overlapping test pairs, but about 10 % of all correct ones exceed it — bench_imagery,
// docs/rendered_imagery.md — so with images the count means "inaccurate or false", and is not
// comparable with the synthetic model's injected false matches).
inline constexpr double kFalseMatchBearing = 3.0 * M_PI / 180.0;
inline constexpr double kFalseMatchRotation = 1.0 * M_PI / 180.0;

// One revisit the strategy decided on.
struct RevisitRecord {
  NodeId start_keyframe = 0;
  double uncertainty_at_start = 0.0;
  double planned_length = 0.0;  // metres of the detour
};

// One planning event of the proposed strategy (METHOD §6, the paper's Table 3 and Fig. 17).
struct PlanningEventRecord {
  NodeId keyframe = 0;
  double path_length = 0.0;          // metres travelled at the event
  long candidates_propagated = 0;
  long candidates_processed = 0;
  int iterations = 0;                // RRG sampling iterations
  bool timed_out = false;            // the time cap ended the event (not the iteration budget)
  double total_seconds = 0.0;
  double seconds_to_best = 0.0;
  int iterations_to_best = 0;        // the iteration that found the selected revisit (0: explore)
  std::string action;                // "explore" | "revisit"
  // Why the event could not plan and explored instead (the snapshot, the plugin or the planner
  // failed; the survey goes on); empty when it planned. Predictions are NaN then.
  std::string fallback_reason;
  double predicted_uncertainty = 0.0;  // E[U] over the registrations' outcomes
  double weighted_uncertainty = 0.0;   // U of the P_L-weighted information (METHOD §5)
  double predicted_length = 0.0;     // metres to the end of the look-ahead
  double expected_registrations = 0.0;  // the plan's PlanResult::expected_registrations
  // Measured when the vehicle reaches the end of the look-ahead: NaN if the survey ended first or
  // the next planning event came before (superseded: the plan was not carried out whole).
  double actual_uncertainty = 0.0;
  double actual_length = 0.0;
  int actual_registrations = 0;      // loop closures made on the way
  // … of them with keyframes the map had at the event: those the planner predicts (METHOD §5
  // links virtual poses to SLAM poses only; on an out-and-back revisit the way back also closes
  // loops with the keyframes of the way out).
  int actual_registrations_to_map = 0;
  bool superseded = false;
};

struct SurveySummary {
  double path_length_m = 0.0;
  double exploration_mean_uncertainty_fraction = 0.0;  // mean U/U_upper over exploring keyframes
  double exploration_max_uncertainty_fraction = 0.0;
  double final_uncertainty_fraction = 0.0;             // the last keyframe's U/U_upper
  int loop_closures = 0;                               // registrations SLAM added
  int false_loop_closures = 0;                         // … of them false matches
  int rejected_registrations = 0;                      // successes SLAM's screening refused
  int revisits = 0;
  int keyframes = 0;
  double threshold = 0.0;                              // U_upper, m-rad
  double final_rmse_m = 0.0;  // RMS position error of the final estimate against the truth
  // Image registrations only (NaN otherwise): medians over the loop closures added, radians.
  double median_bearing_error = std::nan("");
  double median_rotation_error = std::nan("");
};

struct SurveyResult {
  std::string scenario;
  Strategy strategy = Strategy::kOpenLoop;
  unsigned seed = 0;
  double threshold = 0.0;
  std::vector<KeyframeRecord> keyframes;
  std::vector<RegistrationRecord> registrations;
  std::vector<RevisitRecord> revisits;
  std::vector<PlanningEventRecord> planning_events;
  // Proposed strategy: the planner's predicted P_L of every registration attempt against its
  // outcome (ActiveSlamPlugin::link_reliability); empty for the other strategies.
  std::vector<ProbabilityBins::Bin> link_reliability;
  double wall_seconds = 0.0;
  std::string imagery = "synthetic";  // or the KeyframeImagery's name
  ImageryTimings imagery_timings;     // zero for synthetic imagery

  SurveySummary Summarize() const;
};

}  // namespace oasis::survey
