#include "oasis/planning/link_calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "isotonic_fit.h"
#include "oasis/planning/prior_strength.h"
#include "oasis/planning/saliency_gp.h"

namespace oasis {
namespace {
constexpr int kMaxBins = 1000;
constexpr int kMaxContexts = 100;
constexpr int kFitBins = 100;
constexpr double kMaxPriorStrength = 1e9;
}  // namespace

double ProbabilityBins::Bin::mean_predicted() const {
  return predictions > 0 ? predicted_sum / predictions : std::nan("");
}

double ProbabilityBins::Bin::observed() const {
  return predictions > 0 ? static_cast<double>(successes) / predictions : std::nan("");
}

ProbabilityBins::ProbabilityBins(int bins) : bins_(bins) {
  for (int k = 0; k < bins; ++k) {
    bins_[k].low = static_cast<double>(k) / bins;
    bins_[k].high = static_cast<double>(k + 1) / bins;
  }
}

StatusOr<ProbabilityBins> ProbabilityBins::Create(int bins) {
  if (bins < 1 || bins > kMaxBins) {
    return InvalidArgumentError("bins must be in [1, " + std::to_string(kMaxBins) + "], got " +
                                std::to_string(bins));
  }
  return ProbabilityBins(bins);
}

Status ProbabilityBins::Add(double predicted, bool success) {
  if (!(predicted >= 0.0 && predicted <= 1.0)) {
    std::ostringstream message;
    message << "predicted probability must be in [0, 1], got " << predicted;
    return InvalidArgumentError(message.str());
  }
  const int count = static_cast<int>(bins_.size());
  Bin& bin = bins_[std::min(static_cast<int>(predicted * count), count - 1)];
  ++bin.predictions;
  bin.predicted_sum += predicted;
  ++predictions_;
  predicted_sum_ += predicted;
  if (success) {
    ++bin.successes;
    ++successes_;
  }
  return Status::Ok();
}

double CalibratedChanceWithin(const std::vector<ProbabilityBins::Bin>& bins, int min_predictions,
                              double tolerance) {
  constexpr double kSlack = 1e-12;  // k/n exactly at p̄ ± tolerance counts as within
  double chance = 1.0;
  for (const ProbabilityBins::Bin& bin : bins) {
    const int n = bin.predictions;
    if (n == 0 || n < min_predictions) continue;
    const double p = bin.mean_predicted();
    double within = 0.0;
    if (p <= 0.0 || p >= 1.0) {
      within = 1.0;  // every outcome is p̄ itself
    } else {
      const double log_p = std::log(p), log_q = std::log1p(-p);
      const double log_n_factorial = std::lgamma(n + 1.0);
      for (int k = 0; k <= n; ++k) {
        if (std::abs(static_cast<double>(k) / n - p) > tolerance + kSlack) continue;
        within += std::exp(log_n_factorial - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) +
                           k * log_p + (n - k) * log_q);
      }
    }
    chance *= std::min(within, 1.0);
  }
  return chance;
}

Status LinkCalibrationOptions::Validate() const {
  std::ostringstream message;
  if (bins < 1 || bins > kMaxBins) {
    message << "LinkCalibrationOptions.bins must be in [1, " << kMaxBins << "], got " << bins;
  } else if (!(prior_strength > 0.0 && prior_strength <= kMaxPriorStrength)) {
    message << "LinkCalibrationOptions.prior_strength must be in (0, " << kMaxPriorStrength
            << "], got " << prior_strength;
  } else if (!(logit_penalty > 0.0 && logit_penalty <= kMaxPriorStrength)) {
    message << "LinkCalibrationOptions.logit_penalty must be in (0, " << kMaxPriorStrength
            << "], got " << logit_penalty;
  } else if (contexts < 1 || contexts > kMaxContexts) {
    message << "LinkCalibrationOptions.contexts must be in [1, " << kMaxContexts << "], got "
            << contexts;
  } else {
    return Status::Ok();
  }
  return InvalidArgumentError(message.str());
}

LinkCalibration::LinkCalibration() : LinkCalibration(LinkCalibrationOptions{}, ProbabilityBins()) {}

LinkCalibration::LinkCalibration(const LinkCalibrationOptions& options, const ProbabilityBins& empty)
    : options_(options),
      maps_(options.contexts, Map{empty, *ProbabilityBins::Create(kFitBins), PriorLevel{}, {}, {}, 0.0}) {
  for (Map& map : maps_) Fit(&map);
}

StatusOr<LinkCalibration> LinkCalibration::Create(const LinkCalibrationOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  OASIS_ASSIGN_OR_RETURN(ProbabilityBins outcomes, ProbabilityBins::Create(options.bins));
  return LinkCalibration(options, outcomes);
}

int LinkCalibration::ContextOf(double relative_variance) const {
  return RelativeVarianceClass(relative_variance, options_.contexts);
}

int LinkCalibration::predictions() const {
  int total = 0;
  for (const Map& map : maps_) total += map.outcomes.predictions();
  return total;
}

Status LinkCalibration::Record(double predicted, bool success, double relative_variance) {
  Map& map = maps_[ContextOf(relative_variance)];
  OASIS_RETURN_IF_ERROR(map.outcomes.Add(predicted, success));
  if (options_.form == LinkCalibrationOptions::Form::kLogitLinear) {
    OASIS_RETURN_IF_ERROR(map.fine.Add(predicted, success));  // only that form's fit reads it
  }
  Fit(&map);
  return Status::Ok();
}

void LinkCalibration::Fit(Map* map) const {
  if (options_.form == LinkCalibrationOptions::Form::kLogitLinear) {
    std::vector<BinOutcomes> outcomes;
    for (const ProbabilityBins::Bin& bin : map->fine.bins()) {
      if (bin.predictions > 0) outcomes.push_back({bin.predictions, bin.successes, bin.mean_predicted()});
    }
    map->logit_linear = FitPriorLevel(outcomes, options_.logit_penalty, map->logit_linear);
    return;
  }
  const std::vector<ProbabilityBins::Bin>& bins = map->outcomes.bins();
  const int count = static_cast<int>(bins.size());
  map->prior_strength = options_.prior_strength;
  if (options_.fit_prior_strength) {
    std::vector<BinOutcomes> outcomes;
    for (const ProbabilityBins::Bin& bin : bins) {
      if (bin.predictions > 0) outcomes.push_back({bin.predictions, bin.successes, bin.mean_predicted()});
    }
    map->prior_strength =
        MostLikelyPriorStrength(outcomes, DefaultPriorStrengthCandidates(), options_.prior_strength);
  }
  std::vector<int> counts(count);
  std::vector<double> predicted_sums(count), success_sums(count), weights;
  for (int k = 0; k < count; ++k) {
    counts[k] = bins[k].predictions;
    predicted_sums[k] = bins[k].predicted_sum;
    success_sums[k] = bins[k].successes;
  }
  planning_internal::FitBinnedMonotoneMap(count, counts.data(), predicted_sums.data(),
                                          success_sums.data(), map->prior_strength, &map->knots,
                                          &map->values, &weights);
}

double LinkCalibration::Calibrate(double predicted, double relative_variance) const {
  if (std::isnan(predicted)) return predicted;
  const Map& map = maps_[ContextOf(relative_variance)];
  const double p = std::clamp(predicted, 0.0, 1.0);
  if (options_.form == LinkCalibrationOptions::Form::kLogitLinear) return map.logit_linear.Apply(p);
  // The pieces of (0, 0), (x_0, y_0), …, (x_B−1, y_B−1), (1, 1); knots lie in their bins, so
  // they increase.
  double x_left = 0.0, y_left = 0.0;
  for (size_t k = 0; k <= map.knots.size(); ++k) {
    const double x_right = k < map.knots.size() ? map.knots[k] : 1.0;
    const double y_right = k < map.knots.size() ? map.values[k] : 1.0;
    if (p <= x_right) {
      if (x_right <= x_left) return y_right;
      return y_left + (y_right - y_left) * (p - x_left) / (x_right - x_left);
    }
    x_left = x_right;
    y_left = y_right;
  }
  return 1.0;
}

}  // namespace oasis
