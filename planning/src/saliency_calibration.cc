#include "oasis/planning/saliency_calibration.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "isotonic_fit.h"

namespace oasis {
namespace {
constexpr int kMaxBins = 1000;
constexpr int kMaxContexts = 100;
constexpr double kMaxPriorStrength = 1e9;

// Linear interpolation of (x_k, y_k) (x increasing) at x, constant beyond the ends.
double Interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const size_t k = std::upper_bound(x.begin(), x.end(), at) - x.begin();  // x[k-1] < at < x[k]
  const double span = x[k] - x[k - 1];
  if (span <= 0.0) return y[k];
  return y[k - 1] + (y[k] - y[k - 1]) * (at - x[k - 1]) / span;
}
}  // namespace

Status SaliencyCalibrationOptions::Validate() const {
  std::ostringstream message;
  if (bins < 1 || bins > kMaxBins) {
    message << "SaliencyCalibrationOptions.bins must be in [1, " << kMaxBins << "], got " << bins;
  } else if (!(prior_strength > 0.0 && prior_strength <= kMaxPriorStrength)) {
    message << "SaliencyCalibrationOptions.prior_strength must be in (0, " << kMaxPriorStrength
            << "], got " << prior_strength;
  } else if (contexts < 1 || contexts > kMaxContexts) {
    message << "SaliencyCalibrationOptions.contexts must be in [1, " << kMaxContexts << "], got "
            << contexts;
  } else {
    return Status::Ok();
  }
  return InvalidArgumentError(message.str());
}

SaliencyCalibration::SaliencyCalibration() : SaliencyCalibration(SaliencyCalibrationOptions{}) {}

SaliencyCalibration::SaliencyCalibration(const SaliencyCalibrationOptions& options)
    : options_(options), maps_(options.contexts) {
  for (Map& map : maps_) {
    map.bins.resize(options.bins);
    Fit(&map);
  }
}

StatusOr<SaliencyCalibration> SaliencyCalibration::Create(
    const SaliencyCalibrationOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  return SaliencyCalibration(options);
}

int SaliencyCalibration::ContextOf(double relative_variance) const {
  return RelativeVarianceClass(relative_variance, options_.contexts);
}

int SaliencyCalibration::observations(int context) const {
  int total = 0;
  for (const Bin& bin : maps_[context].bins) total += bin.count;
  return total;
}

int SaliencyCalibration::observations() const {
  int total = 0;
  for (int c = 0; c < options_.contexts; ++c) total += observations(c);
  return total;
}

Status SaliencyCalibration::Record(const SaliencyPrediction& predicted, double relative_variance,
                                   double measured) {
  std::ostringstream message;
  if (!std::isfinite(predicted.mean)) {
    message << "predicted mean must be finite, got " << predicted.mean;
  } else if (!(predicted.variance >= 0.0)) {
    message << "predicted variance must be >= 0, got " << predicted.variance;
  } else if (!(measured >= 0.0 && measured <= 1.0)) {
    message << "measured saliency must be in [0, 1], got " << measured;
  } else {
    Map& map = maps_[ContextOf(relative_variance)];
    const double clamped = std::clamp(predicted.mean, 0.0, 1.0);
    const int count = options_.bins;
    Bin& bin = map.bins[std::min(static_cast<int>(clamped * count), count - 1)];
    ++bin.count;
    bin.predicted_sum += clamped;
    bin.measured_sum += measured;
    bin.measured_squares += measured * measured;
    bin.variance_sum += predicted.variance;
    Fit(&map);
    return Status::Ok();
  }
  return InvalidArgumentError(message.str());
}

void SaliencyCalibration::Fit(Map* map) const {
  const int count = options_.bins;
  std::vector<int> counts(count);
  std::vector<double> predicted_sums(count), measured_sums(count), weights;
  for (int k = 0; k < count; ++k) {
    counts[k] = map->bins[k].count;
    predicted_sums[k] = map->bins[k].predicted_sum;
    measured_sums[k] = map->bins[k].measured_sum;
  }
  planning_internal::FitBinnedMonotoneMap(count, counts.data(), predicted_sums.data(),
                                          measured_sums.data(), options_.prior_strength,
                                          &map->knots, &map->means, &weights);
  map->excess.resize(count);
  for (int k = 0; k < count; ++k) {
    const Bin& bin = map->bins[k];
    double excess = 0.0;
    if (bin.count > 1) {
      const double mean = bin.measured_sum / bin.count;
      const double spread = std::max(0.0, bin.measured_squares / bin.count - mean * mean);
      excess = std::max(0.0, spread - bin.variance_sum / bin.count) * bin.count / weights[k];
    }
    map->excess[k] = excess;
  }
}

SaliencyPrediction SaliencyCalibration::Calibrate(const SaliencyPrediction& predicted,
                                                  double relative_variance) const {
  if (!std::isfinite(predicted.mean)) return predicted;
  const Map& map = maps_[ContextOf(relative_variance)];
  const double mu = predicted.mean;
  double mean;
  if (mu <= map.knots.front()) {
    mean = mu + map.means.front() - map.knots.front();
  } else if (mu >= map.knots.back()) {
    mean = mu + map.means.back() - map.knots.back();
  } else {
    mean = Interpolate(map.knots, map.means, mu);
  }
  return SaliencyPrediction{mean, predicted.variance + Interpolate(map.knots, map.excess, mu)};
}

}  // namespace oasis
