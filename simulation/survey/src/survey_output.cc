#include "oasis/survey/survey_output.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "oasis/base/atomic_file.h"

namespace oasis::survey {
double Median(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
               values.end());
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double Quantile(std::vector<double> values, double q) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
               values.end());
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  return values[static_cast<size_t>(std::clamp(q, 0.0, 1.0) * (values.size() - 1) + 0.5)];
}

void WriteSummaryFields(const SurveySummary& summary, JsonWriter* json) {
  json->Key("path_length_m").Double(summary.path_length_m);
  json->Key("exploration_mean_uncertainty_fraction").Double(summary.exploration_mean_uncertainty_fraction);
  json->Key("exploration_max_uncertainty_fraction").Double(summary.exploration_max_uncertainty_fraction);
  json->Key("final_uncertainty_fraction").Double(summary.final_uncertainty_fraction);
  json->Key("loop_closures").Int(summary.loop_closures);
  json->Key("false_loop_closures").Int(summary.false_loop_closures);
  json->Key("rejected_registrations").Int(summary.rejected_registrations);
  json->Key("revisits").Int(summary.revisits);
  json->Key("keyframes").Int(summary.keyframes);
  json->Key("final_rmse_m").Double(summary.final_rmse_m);
  json->Key("median_bearing_error_rad").Double(summary.median_bearing_error);
  json->Key("median_rotation_error_rad").Double(summary.median_rotation_error);
}

void WriteImageryField(const SurveyResult& result, JsonWriter* json) {
  const ImageryTimings& t = result.imagery_timings;
  json->Key("imagery").BeginObject().Key("mode").String(result.imagery);
  json->Key("images").Int(t.images).Key("registrations").Int(t.registrations);
  json->Key("capture_seconds").Double(t.capture_seconds).Key("registration_seconds").Double(t.registration_seconds);
  json->EndObject();
}

SurveySummary MedianSummary(const std::vector<SurveySummary>& summaries) {
  const auto median_of = [&](auto field) {
    std::vector<double> values;
    for (const SurveySummary& s : summaries) values.push_back(static_cast<double>(s.*field));
    return Median(values);
  };
  SurveySummary m;
  m.path_length_m = median_of(&SurveySummary::path_length_m);
  m.exploration_mean_uncertainty_fraction = median_of(&SurveySummary::exploration_mean_uncertainty_fraction);
  m.exploration_max_uncertainty_fraction = median_of(&SurveySummary::exploration_max_uncertainty_fraction);
  m.final_uncertainty_fraction = median_of(&SurveySummary::final_uncertainty_fraction);
  m.loop_closures = static_cast<int>(std::lround(median_of(&SurveySummary::loop_closures)));
  m.false_loop_closures = static_cast<int>(std::lround(median_of(&SurveySummary::false_loop_closures)));
  m.rejected_registrations =
      static_cast<int>(std::lround(median_of(&SurveySummary::rejected_registrations)));
  m.revisits = static_cast<int>(std::lround(median_of(&SurveySummary::revisits)));
  m.keyframes = static_cast<int>(std::lround(median_of(&SurveySummary::keyframes)));
  m.final_rmse_m = median_of(&SurveySummary::final_rmse_m);
  m.median_bearing_error = median_of(&SurveySummary::median_bearing_error);
  m.median_rotation_error = median_of(&SurveySummary::median_rotation_error);
  m.threshold = summaries.empty() ? 0.0 : summaries.front().threshold;
  return m;
}

PredictionErrors ComputePredictionErrors(const SurveyResult& result) {
  return ComputePredictionErrors(std::vector<const SurveyResult*>{&result});
}

PredictionErrors ComputePredictionErrors(const std::vector<const SurveyResult*>& runs) {
  std::vector<double> uncertainty, length, bias;
  PredictionErrors errors;
  for (const SurveyResult* run : runs) {
    for (const PlanningEventRecord& event : run->planning_events) {
      if (!std::isfinite(event.actual_uncertainty) || !(event.actual_length > 0.0)) continue;
      const double ratio = event.predicted_uncertainty / event.actual_uncertainty;
      uncertainty.push_back(std::abs(ratio - 1.0));
      bias.push_back(ratio - 1.0);
      length.push_back(std::abs(event.predicted_length - event.actual_length) / event.actual_length);
      errors.expected_registrations += event.expected_registrations;
      errors.actual_registrations += event.actual_registrations;
      errors.actual_registrations_to_map += event.actual_registrations_to_map;
    }
  }
  errors.median_uncertainty_relative_error = Median(uncertainty);
  errors.median_length_relative_error = Median(length);
  errors.median_uncertainty_bias = Median(bias);
  errors.events = static_cast<int>(uncertainty.size());
  return errors;
}

std::string SummaryJson(const SurveyResult& result) {
  const SurveySummary summary = result.Summarize();
  const PredictionErrors errors = ComputePredictionErrors(result);
  JsonWriter json;
  json.BeginObject();
  WriteSummaryFields(summary, &json);
  json.Key("scenario").String(result.scenario);
  json.Key("strategy").String(ToString(result.strategy));
  json.Key("seed").Int(result.seed);
  json.Key("threshold_m_rad").Double(result.threshold);
  json.Key("wall_seconds").Double(result.wall_seconds);
  WriteImageryField(result, &json);
  json.Key("prediction").BeginObject();
  json.Key("events_compared").Int(errors.events);
  json.Key("median_uncertainty_relative_error").Double(errors.median_uncertainty_relative_error);
  json.Key("median_length_relative_error").Double(errors.median_length_relative_error);
  json.Key("median_uncertainty_bias").Double(errors.median_uncertainty_bias);
  json.Key("expected_registrations").Double(errors.expected_registrations);
  json.Key("actual_registrations").Int(errors.actual_registrations);
  json.Key("actual_registrations_to_map").Int(errors.actual_registrations_to_map);
  json.EndObject();
  // Every registration attempt's predicted P_L (as the planner would have used it then), binned,
  // against the observed frequency of loop closures: the reliability diagram.
  json.Key("link_reliability").BeginArray();
  for (const ProbabilityBins::Bin& bin : result.link_reliability) {
    json.BeginObject();
    json.Key("low").Double(bin.low).Key("high").Double(bin.high);
    json.Key("attempts").Int(bin.predictions).Key("successes").Int(bin.successes);
    json.Key("mean_predicted").Double(bin.mean_predicted()).Key("observed").Double(bin.observed());
    json.EndObject();
  }
  json.EndArray();
  json.Key("planning_events").BeginArray();
  for (const PlanningEventRecord& e : result.planning_events) {
    json.BeginObject();
    json.Key("keyframe").Int(e.keyframe);
    json.Key("path_length_m").Double(e.path_length);
    json.Key("candidates_propagated").Int(e.candidates_propagated);
    json.Key("candidates_processed").Int(e.candidates_processed);
    json.Key("iterations").Int(e.iterations);
    json.Key("timed_out").Bool(e.timed_out);
    json.Key("total_seconds").Double(e.total_seconds);
    json.Key("seconds_to_best").Double(e.seconds_to_best);
    json.Key("iterations_to_best").Int(e.iterations_to_best);
    json.Key("action").String(e.action);
    json.Key("fallback_reason").String(e.fallback_reason);
    json.Key("predicted_uncertainty").Double(e.predicted_uncertainty);
    json.Key("weighted_uncertainty").Double(e.weighted_uncertainty);
    json.Key("predicted_length_m").Double(e.predicted_length);
    json.Key("expected_registrations").Double(e.expected_registrations);
    json.Key("actual_uncertainty").Double(e.actual_uncertainty);
    json.Key("actual_length_m").Double(e.actual_length);
    json.Key("actual_registrations").Int(e.actual_registrations);
    json.Key("actual_registrations_to_map").Int(e.actual_registrations_to_map);
    json.Key("superseded").Bool(e.superseded);
    json.EndObject();
  }
  json.EndArray();
  json.EndObject();
  return json.str() + "\n";
}

std::string TrajectoryCsv(const SurveyResult& result) {
  std::ostringstream out;
  out.precision(10);
  out << "id,time_s,path_length_m,mode,true_x,true_y,true_z,online_x,online_y,online_z,final_x,final_y,"
         "final_z,measured_saliency,true_saliency,uncertainty,uncertainty_fraction\n";
  for (const KeyframeRecord& k : result.keyframes) {
    out << k.id << ',' << k.time << ',' << k.path_length << ',' << ToString(k.mode);
    for (const Eigen::Vector3d* p : {&k.true_position, &k.online_estimate, &k.final_estimate}) {
      out << ',' << p->x() << ',' << p->y() << ',' << p->z();
    }
    out << ',' << k.measured_saliency << ',' << k.true_saliency << ',' << k.uncertainty << ','
        << k.uncertainty / result.threshold << '\n';
  }
  return out.str();
}

std::string UncertaintyCsv(const SurveyResult& result) {
  std::ostringstream out;
  out.precision(10);
  out << "path_length_m,uncertainty,uncertainty_fraction,mode\n";
  for (const KeyframeRecord& k : result.keyframes) {
    out << k.path_length << ',' << k.uncertainty << ',' << k.uncertainty / result.threshold << ','
        << ToString(k.mode) << '\n';
  }
  return out.str();
}

Status WriteSurveyFiles(const SurveyResult& result, const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) return InvalidArgumentError("cannot create directory '" + directory + "': " + error.message());
  const std::filesystem::path dir(directory);
  OASIS_RETURN_IF_ERROR(WriteFileAtomically((dir / "summary.json").string(), SummaryJson(result)));
  OASIS_RETURN_IF_ERROR(WriteFileAtomically((dir / "trajectory.csv").string(), TrajectoryCsv(result)));
  OASIS_RETURN_IF_ERROR(WriteFileAtomically((dir / "uncertainty.csv").string(), UncertaintyCsv(result)));
  return Status::Ok();
}

}  // namespace oasis::survey
