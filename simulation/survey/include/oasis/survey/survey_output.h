// The files a simulated survey writes (oasis_survey --out=DIR): summary.json, trajectory.csv,
// uncertainty.csv. The pictures' data: picture_data.h.
#pragma once

#include <string>
#include <vector>

#include "oasis/support/json_writer.h"
#include "oasis/survey/survey_result.h"

namespace oasis::survey {

// The summary keys (path_length_m, exploration_mean_uncertainty_fraction, …) into an open object.
void WriteSummaryFields(const SurveySummary& summary, JsonWriter* json);
// `"imagery": {"mode", "images", "registrations", "capture_seconds", "registration_seconds"}` of a run.
void WriteImageryField(const SurveyResult& result, JsonWriter* json);
// The median of the finite values (the mean of the middle two for an even count); NaN if none.
double Median(std::vector<double> values);
// The q-quantile (q ∈ [0, 1]) of the finite values by nearest rank, element round(q·(n − 1)) of
// the sorted values (q = 1: the largest); NaN for none.
double Quantile(std::vector<double> values, double q);
// The median over runs of every summary key (oasis_compare).
SurveySummary MedianSummary(const std::vector<SurveySummary>& summaries);
// How the resolved planning events' predictions (those whose look-ahead end was reached) came
// true: the medians of |predicted − actual| / actual of U and of length (the paper's Fig. 17 as
// two numbers) and of predicted/actual − 1 of U (its bias; NaN when no event resolved), and the
// expected registrations (Σ P_L) beside the loop closures made (all, and those with keyframes
// the map had at the event), summed over those events.
struct PredictionErrors {
  double median_uncertainty_relative_error = 0.0;
  double median_length_relative_error = 0.0;
  double median_uncertainty_bias = 0.0;
  double expected_registrations = 0.0;
  int actual_registrations = 0;
  int actual_registrations_to_map = 0;  // with keyframes the map had at each event
  int events = 0;
};
PredictionErrors ComputePredictionErrors(const SurveyResult& result);
// … pooled over the events of several runs.
PredictionErrors ComputePredictionErrors(const std::vector<const SurveyResult*>& runs);

// summary.json: the summary keys, then scenario, strategy, seed, threshold_m_rad, prediction
// errors and planning_events (each with its Table 3 statistics, predicted and actual values).
std::string SummaryJson(const SurveyResult& result);
// trajectory.csv: one row per keyframe — id, time, path length, mode, true, online and final
// estimated positions, saliency (measured and true), U and U/U_upper.
std::string TrajectoryCsv(const SurveyResult& result);
// uncertainty.csv: path_length_m, uncertainty, fraction, mode — one row per keyframe.
std::string UncertaintyCsv(const SurveyResult& result);

// Writes the three files into `directory` (created if missing); errors name the file.
Status WriteSurveyFiles(const SurveyResult& result, const std::string& directory);

}  // namespace oasis::survey
