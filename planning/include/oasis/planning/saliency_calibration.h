// SaliencyCalibration: the saliency GP's predictions recalibrated against the saliency the
// images then had (our addition to METHOD §3–4; docs/predictions.md §2e).
//
// P_L = E[g(S_t, S_v)] takes the expectation of the learned g over the GP's prediction of the
// virtual image's saliency. g is learned against measured saliencies and, taken at the measured
// S_v, comes true (397 successes predicted where 422 came true on hull-large, seeds 1–2); the
// predictions fed to it did not. A stationary GP smooths the sharp edges of salient patches (its
// fitted noise was ten times the images'), and its conservative prior mean pulls towards "no
// texture": on salient ground it already knew it predicted a median μ of 0.65 where the images
// measured 0.8, so P_L was 0.53 where 0.75–0.83 came true (docs/predictions.md §2e).
//
// Every keyframe is a test of the GP: before its image joins the training data, the GP predicted
// (μ, σ²) at its position; then its saliency S was measured. The calibration is the monotone
// regression of S on μ, binned, with a prior of w pseudo-keyframes per bin that came true
// exactly as predicted:
//
//   bin k of B over μ̃ = clamp(μ, 0, 1):  n_k keyframes;
//   knot  x_k = (Σμ̃ + w c_k)/(n_k + w),   mean  y_k = (ΣS + w c_k)/(n_k + w),
//
// c_k the bin's centre, y projected onto nondecreasing sequences (weighted pool-adjacent-
// violators, weights n_k + w). The calibrated mean m(μ) interpolates (x_k, y_k) linearly and
// beyond the outer knots keeps their offset (m(μ) = μ + y_0 − x_0 below x_0): continuous and
// nondecreasing in μ. Its variance adds to the GP's σ² the spread the images showed beyond it,
//
//   e_k = n_k/(n_k + w) · max(0, Var_k(S) − mean_k(σ²)),
//
// Var_k(S) the variance of the bin's measured saliencies about their mean (noise and the GP's
// misfit alike), interpolated between the knots as the mean is. With no keyframes, m(μ) = μ and
// e = 0: the GP's prediction as it is.
//
// As in LinkCalibration, a prediction's error differs where the GP knows the saliency and where it
// does not, so the map is fitted per context: C classes of the GP's relative variance r = σ²/σ0
// (RelativeVarianceClass, the classes LinkCalibration uses).
#pragma once

#include <vector>

#include "oasis/base/status.h"
#include "oasis/planning/saliency_gp.h"

namespace oasis {

struct SaliencyCalibrationOptions {
  // Bins over the GP's predicted mean, clamped to [0, 1]. Default 10, range [1, 1000].
  int bins = 10;
  // w, pseudo-keyframes per bin at the identity. Default 3 (LinkCalibration's), range (0, 1e9].
  double prior_strength = 3.0;
  // C, the classes of the GP's relative variance calibrated apart. Default 3, range [1, 100].
  int contexts = 3;

  Status Validate() const;  // names the field and its value
};

// A copyable value; const methods are thread-safe.
class SaliencyCalibration {
 public:
  // The identity with default options.
  SaliencyCalibration();
  static StatusOr<SaliencyCalibration> Create(const SaliencyCalibrationOptions& options);

  // Records the GP's prediction at a keyframe, made before its image was seen, where the GP's
  // relative variance was `relative_variance` (clamped to [0, 1]; NaN counts as 1), beside the
  // saliency the image measured. Refits that context (O(bins)). InvalidArgument, nothing recorded,
  // for a prediction whose mean is not finite or whose variance is negative or NaN, or a measured
  // saliency outside [0, 1]; the message names the value.
  Status Record(const SaliencyPrediction& predicted, double relative_variance, double measured);

  // The prediction recalibrated: mean m(μ), variance σ² + e(μ), in the context of
  // `relative_variance`. A non-finite mean is returned as it is.
  SaliencyPrediction Calibrate(const SaliencyPrediction& predicted, double relative_variance) const;

  const SaliencyCalibrationOptions& options() const { return options_; }
  int ContextOf(double relative_variance) const;
  // Keyframes recorded, over all contexts, and in one.
  int observations() const;
  int observations(int context) const;
  // Per context: the knots x_k, the calibrated means y_k and the added variances e_k.
  const std::vector<double>& knots(int context = 0) const { return maps_[context].knots; }
  const std::vector<double>& means(int context = 0) const { return maps_[context].means; }
  const std::vector<double>& excess_variances(int context = 0) const {
    return maps_[context].excess;
  }

 private:
  struct Bin {
    int count = 0;
    double predicted_sum = 0.0;      // Σ μ̃
    double measured_sum = 0.0;       // Σ S
    double measured_squares = 0.0;   // Σ S²
    double variance_sum = 0.0;       // Σ σ²
  };
  struct Map {
    std::vector<Bin> bins;
    std::vector<double> knots, means, excess;
  };
  explicit SaliencyCalibration(const SaliencyCalibrationOptions& options);
  void Fit(Map* map) const;

  SaliencyCalibrationOptions options_;
  std::vector<Map> maps_;
};

}  // namespace oasis
