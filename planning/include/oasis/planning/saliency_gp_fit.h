// Fitting SaliencyGp's hyper-parameters (l, ρ, σ0, σn²) by maximizing the log marginal
// likelihood log p(y | l, ρ, σ0, σn²) of the training data (docs/METHOD.md §3), within bounds;
// ρ (cross_track_length_ratio) makes the support across tracklines ρ l, so that saliency may stay
// alike along a trackline farther than across tracklines (our addition: METHOD's kernel is
// isotropic in the W-scaled frame).
//
// The overall scale is profiled out exactly: with C = σ0 (K₁ + r I), K₁ the kernel matrix for
// σ0 = 1, r = σn²/σ0 and ỹ = y − m 1,
//
//   log p = −q/(2σ0) − ½ log det(K₁ + r I) − (n/2) log σ0 − (n/2) log 2π,   q = ỹᵀ (K₁ + r I)⁻¹ ỹ,
//
// which is concave in log σ0 with its maximum at σ0 = q/n, clamped to the σ0 and σn² bounds. So
// each evaluation (one sparse factorization) optimizes σ0 for (l, r, ρ l), and the search is
// 3-D: a grid in (log l, log r, log ρl), then a bounded Nelder–Mead refinement from the best grid
// point. The starting hyper-parameters (clamped to the bounds) are evaluated too, so the result's
// log marginal likelihood is never below theirs. With KernelForm::kIsotropic, hyper-parameters
// whose C is not positive definite (small σn²/σ0, see KernelForm) count as log p = −∞ and are
// passed over. Deterministic: no random numbers, and the same inputs give bit-identical results.
// The prior mean (kConstant or kTrainingMean) does not depend on the hyper-parameters and is
// kept, as are the survey frame, spacings and kernel form.
//
// Cost: each evaluation assembles and factorizes C, and with ~π l² neighbours per point on a
// lawnmower survey a large l makes C dense: on 2,000 points one evaluation takes ~0.01 s at l = 1,
// ~0.1 s at l = 10 and ~0.5 s at l = 20; a fit with the default options makes up to 186
// evaluations (125 on the grid, the start, 60 refining). Fit on a subset or with fewer grid points
// when that matters.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "oasis/base/status.h"
#include "oasis/planning/saliency_gp.h"

namespace oasis {

struct SaliencyGpFitOptions {
  // Bounds on the length scale l (W-scaled survey units, see SaliencyGpOptions). Defaults
  // [1, 20]; 0 < min ≤ max, finite.
  double min_length_scale = 1.0;
  double max_length_scale = 20.0;
  // The support across tracklines, ρ l (in trackline spacings), is searched within the length
  // scale bounds, and, when this is on, also capped at the training data's extent across the
  // tracklines plus two trackline spacings, but not below min_length_scale. Default true (our choice): one trackline says nothing about how far
  // saliency stays alike across tracklines, and a long l fitted to one homogeneous trackline
  // made the next trackline look as salient as it, with near-zero variance. With the cap, the
  // trackline next to a single surveyed one keeps correlation 0.17 with it (the profile at d/l =
  // ½) and mostly reverts to the prior, and l may grow as the tracklines that could support it
  // are surveyed. (2 rather than 1: at l = 1 neighbouring keyframes are uncorrelated, and signal
  // and noise cannot be told apart.)
  bool cap_length_scale_by_cross_track_span = true;
  // Bounds on the signal variance σ0. Defaults [0.1, 1] (our choice: saliency lies in [0, 1], so
  // σ0 > 1 is never needed, and the floor keeps what lies beyond the data uncertain — a σ0 fitted
  // to a homogeneous trackline went down to 1e-3); 0 < min ≤ max, finite.
  double min_signal_variance = 0.1;
  double max_signal_variance = 1.0;
  // Bounds on the noise variance σn². Defaults [1e-4, 10]; 0 < min ≤ max, finite.
  double min_noise_variance = 1e-4;
  double max_noise_variance = 10.0;
  // Grid points per searched dimension (log l, log σn²/σ0 and log ρl), end points included.
  // Default 5, range [2, 50] (a dimension whose bounds coincide has one point).
  int grid_size = 5;
  // Most log-likelihood evaluations of the Nelder–Mead refinement. Default 60, range [0, 10000].
  int max_refinement_evaluations = 60;
  // The refinement stops when the simplex spans less than this in every log parameter.
  // Default 1e-3, range (0, 1].
  double tolerance = 1e-3;

  // Names the first invalid field and its value.
  Status Validate() const;
};

struct SaliencyGpFitSummary {
  // log p at the starting hyper-parameters (as given, unclamped; −∞ if C is not positive
  // definite there) and at the result.
  double start_log_marginal_likelihood = 0.0;
  double log_marginal_likelihood = 0.0;
  // Factorizations made (grid + start + refinement).
  int num_evaluations = 0;

  // "log p -123.4 -> -98.7 in 62 evaluations".
  std::string ToString() const;
};

// Returns `start` with length_scale, signal_variance and noise_variance replaced by the fitted
// ones (within the bounds, l also within the cross-track cap when it is on). InvalidArgument for invalid `start` or `fit` options (naming the field), no training
// points, or bad training data (as SaliencyGp::Train); NumericalFailure if a factorization fails
// for lack of memory, or if no hyper-parameters within the bounds give a positive definite C.
// `summary` may be null.
StatusOr<SaliencyGpOptions> FitSaliencyGpHyperparameters(
    const SaliencyGpOptions& start, const std::vector<Eigen::Vector3d>& positions,
    const std::vector<double>& saliency, const SaliencyGpFitOptions& fit,
    SaliencyGpFitSummary* summary = nullptr);

}  // namespace oasis
