#include "oasis/survey/survey_result.h"

#include <algorithm>
#include <cmath>

#include "oasis/survey/survey_output.h"

namespace oasis::survey {

const char* ToString(Mode mode) { return mode == Mode::kExplore ? "explore" : "revisit"; }

SurveySummary SurveyResult::Summarize() const {
  SurveySummary summary;
  summary.threshold = threshold;
  summary.keyframes = static_cast<int>(keyframes.size());
  summary.revisits = static_cast<int>(revisits.size());
  std::vector<double> bearing_errors, rotation_errors;
  for (const RegistrationRecord& registration : registrations) {
    if (!registration.success) continue;
    summary.rejected_registrations += registration.rejected;
    if (registration.rejected) continue;
    ++summary.loop_closures;
    summary.false_loop_closures += registration.false_match;
    if (std::isfinite(registration.bearing_error)) {
      bearing_errors.push_back(registration.bearing_error);
      rotation_errors.push_back(registration.rotation_error);
    }
  }
  summary.median_bearing_error = Median(std::move(bearing_errors));
  summary.median_rotation_error = Median(std::move(rotation_errors));
  if (keyframes.empty()) return summary;
  summary.path_length_m = keyframes.back().path_length;
  summary.final_uncertainty_fraction = keyframes.back().uncertainty / threshold;
  double sum = 0.0, squared_error = 0.0;
  int exploring = 0;
  for (const KeyframeRecord& keyframe : keyframes) {
    squared_error += (keyframe.final_estimate - keyframe.true_position).squaredNorm();
    if (keyframe.mode != Mode::kExplore) continue;
    const double fraction = keyframe.uncertainty / threshold;
    sum += fraction;
    summary.exploration_max_uncertainty_fraction =
        std::max(summary.exploration_max_uncertainty_fraction, fraction);
    ++exploring;
  }
  summary.exploration_mean_uncertainty_fraction = exploring > 0 ? sum / exploring : 0.0;
  summary.final_rmse_m = std::sqrt(squared_error / keyframes.size());
  return summary;
}

}  // namespace oasis::survey
