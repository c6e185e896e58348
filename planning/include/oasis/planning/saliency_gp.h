// SaliencyGp: Gaussian-process regression of local image saliency over capture positions
// (docs/METHOD.md §3).
//
// Each keyframe image has a local saliency S_L ∈ [0, 1]. The GP models S_L(X) = f(X) + ε over
// 3-D capture positions X, with ε ~ N(0, σn²), a constant prior mean m and the sparse covariance
// function of Melkumyan & Ramos (2009),
//
//   k(X, X') = σ0 · [ (2 + cos(2π d/l))/3 · (1 − d/l) + sin(2π d/l)/(2π) ]   if d < l, else 0,
//   d = sqrt((s − s')ᵀ W (s − s')),   W = diag(1/Δd², 1/(ρ Δh)², 1),
//
// where s = R_w_sᵀ (X − o) are the coordinates in the survey frame (x along-track, y
// cross-track; see SurveyMetric) and ρ (cross_track_length_ratio, our addition; METHOD's ρ = 1)
// makes the support across tracklines ρ l trackline spacings where it is l keyframe spacings
// along them. k is exactly zero beyond d = l and, with its first derivative,
// continuous at d = l. That isotropic form is METHOD's and the authors'; it is positive
// semi-definite only in 1-D (see KernelForm), so the separable form of the same paper is offered
// too. With C = K + σn² I over n training points,
//
//   mean      μ(x)  = m + k*ᵀ α,                 α = C⁻¹ (y − m 1)
//   variance  σ²(x) = k(x, x) − k*ᵀ C⁻¹ k*  =  σ0 − ‖L⁻¹ P k*‖²,   P C Pᵀ = L Lᵀ
//   log p(y)        = −½ (y − m 1)ᵀ α − Σ_i log L_ii − (n/2) log 2π
//
// Sparse throughout: the pairs of training points with k ≠ 0 are found with a hash grid of cell
// size l on the scaled coordinates (never all n² pairs); C is assembled as a sparse matrix and
// factorized once, in Train, by CHOLMOD's supernodal Cholesky (its AMD/METIS fill-reducing
// ordering, dense BLAS-3 inside supernodes). We chose CHOLMOD over Eigen's SimplicialLLT because
// at the default l = 10 each point has ~300 neighbours on a lawnmower survey and the factor is
// dense in its separators: at 20,000 points CHOLMOD factorizes in 1.6 s, SimplicialLLT in 7.0 s
// (at 2,000, 0.07 s and 0.09 s). A prediction visits only the training points in the kernel's
// support around the query (same grid) and computes L⁻¹ P k* by forward substitution restricted
// to the supernodes on the elimination-tree paths above those points' columns (a dense
// triangular solve and matrix-vector product per supernode); beyond the support of every
// training point it returns the prior (m, σ0) at once. Those paths run through the top
// separators wherever the query is, so a prediction reads a sizeable part of L. Measured on a
// lawnmower at l = 10 (0.5 m × 2 m spacing; one core of a shared VM; Eigen with SSE2): 2,000
// training points train in 0.12 s and predict in ~60 µs; 20,000 train in 2.5 s (L: 13 M
// non-zeros, ~120 MB) and predict in ~2.7 ms, ~0.8 ms per query in PredictBatch. At l = 6 a
// prediction costs ~45 µs and ~0.75 ms. Callers that predict at the same positions repeatedly
// should keep the results.
//
// Copying a SaliencyGp is cheap: copies share the immutable trained model. Predict and
// PredictBatch are const and thread-safe among themselves: each thread uses its own thread-local
// scratch (kept for the thread's lifetime: up to 16 n doubles for the largest n it has seen).
// Train must not run concurrently with other calls on the same object (copies are independent).
#pragma once

#include <algorithm>

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "oasis/base/status.h"

namespace oasis {

// The constant prior mean m of the GP.
enum class PriorMean {
  // m = constant_prior_mean. Our default, with m = 0: far from the data the prediction reverts to
  // "no texture known" with the prior variance σ0, so unexplored ground looks uncertain, not
  // salient. (The training mean made a survey whose first trackline is salient predict salient
  // imagery everywhere it had not been, with the confidence of a σ0 fitted to one homogeneous
  // trackline: P_L 0.87 where 0.013 came true.)
  kConstant,
  // m = the mean of the training targets (constant_prior_mean when there are none).
  kTrainingMean,
};
// "constant" / "training_mean" (config keys, flags), and back: InvalidArgument naming the text.
const char* ToString(PriorMean prior_mean);
StatusOr<PriorMean> ParsePriorMean(std::string_view text);

// The multi-dimensional form of the Melkumyan–Ramos covariance on the scaled survey coordinates
// u = W^½ s (see SurveyMetric).
enum class KernelForm {
  // k(‖u − u'‖), METHOD §3 and the authors' code. Beware: the 1-D profile is positive
  // semi-definite (it is the autocorrelation of a cos² bump) but its radial extension to 2-D and
  // 3-D is not: the 3-D spectrum is −(2π/ω) dF₁/dω with F₁ ≥ 0 the 1-D spectrum, which has zeros
  // and rises after them. K then has negative eigenvalues, −0.005 to −0.006 σ0 on lawnmowers at
  // l = 10, so K + σn² I is positive definite only while σn² outweighs them: true for the
  // defaults (σn² = 0.075 σ0), not necessarily for small fitted noise, and predicted variances
  // can come out negative (they are clamped to 0).
  kIsotropic,
  // σ0 Π_a k₁(|u_a − u'_a|), k₁ the profile with σ0 = 1: the separable form of Melkumyan & Ramos,
  // a product of 1-D positive semi-definite kernels, hence positive semi-definite in any
  // dimension. Support: the box |u_a − u'_a| < l. Equal to kIsotropic along each survey axis.
  kProduct,
};
// "isotropic" / "product", and back.
const char* ToString(KernelForm kernel_form);
StatusOr<KernelForm> ParseKernelForm(std::string_view text);

// How the survey's tracklines lie in the world (docs/conventions.md: world z is up).
enum class SurveyPlane {
  // Seafloor survey: tracklines horizontal at heading ψ, spaced horizontally. Survey frame:
  // x = (cos ψ, sin ψ, 0) along-track, y = (−sin ψ, cos ψ, 0) cross-track, z = world z.
  kHorizontal,
  // Ship-hull (vertical wall) survey: tracklines horizontal at heading ψ, stacked in depth.
  // Survey frame: x = (cos ψ, sin ψ, 0) along-track, y = world z cross-track (depth),
  // z = (sin ψ, −cos ψ, 0) normal to the hull.
  kVertical,
  // Ship-hull survey in vertical lanes: tracklines run down (and up) the hull, stepped along it
  // at heading ψ. Survey frame: x = −world z along-track (down), y = (cos ψ, sin ψ, 0)
  // cross-track (along the hull), z = (sin ψ, −cos ψ, 0) normal to the hull.
  kVerticalLanes,
};
// "horizontal" / "vertical" / "vertical_lanes", and back.
const char* ToString(SurveyPlane survey_plane);
StatusOr<SurveyPlane> ParseSurveyPlane(std::string_view text);

struct SaliencyGpOptions {
  // Kernel support l: covariances vanish at d ≥ l. Dimensionless, measured in the W-scaled
  // survey coordinates (along-track in keyframe spacings, cross-track in trackline spacings,
  // the third axis in metres). Default 10 (the authors' code), range (0, ∞).
  double length_scale = 10.0;
  // ρ: the kernel's support across tracklines is ρ·l trackline spacings, along them l keyframe
  // spacings (the scaled cross-track coordinate is divided by ρ, see SurveyMetric). Saliency
  // often stays alike much farther along a trackline than across tracklines (a band along the
  // survey), which one isotropic l cannot say. Default 1, range (0, ∞); fitted with l.
  double cross_track_length_ratio = 1.0;
  // Signal variance σ0 = k(X, X), the prior variance of f. Default 10 (the authors' code),
  // range (0, ∞).
  double signal_variance = 10.0;
  // The kernel's multi-dimensional form (see KernelForm). Default kProduct (our choice: METHOD
  // §3's isotropic form is not positive semi-definite in 2-D or 3-D — its Gram matrix on a
  // lawnmower has eigenvalues down to −0.005 σ0 — so fitted small noise can leave no valid GP;
  // the product form is positive semi-definite and equal to it along each survey axis).
  KernelForm kernel_form = KernelForm::kProduct;
  // Observation noise variance σn² of S_L. Default 0.75 (the authors' code), range (0, ∞); being
  // positive, it keeps K + σn² I positive definite even with repeated training positions.
  double noise_variance = 0.75;
  // Δd, the along-track spacing of keyframes, metres. Default 0.5, range (0, ∞).
  double keyframe_spacing = 0.5;
  // Δh, the spacing of tracklines, metres. Default 2, range (0, ∞).
  double trackline_spacing = 2.0;
  // Origin o of the survey frame in the world, metres. Default (0, 0, 0), finite. Distances do
  // not depend on it; subtracting it keeps coordinates small (e.g. UTM positions).
  Eigen::Vector3d survey_origin = Eigen::Vector3d::Zero();
  // Heading ψ of the tracklines: the angle of the along-track axis about world z, from world x,
  // radians. Default 0, finite.
  double survey_heading = 0.0;
  // Seafloor or hull survey (see SurveyPlane). Default kHorizontal.
  SurveyPlane survey_plane = SurveyPlane::kHorizontal;
  // Which constant prior mean (see PriorMean). Default kConstant.
  PriorMean prior_mean = PriorMean::kConstant;
  // m for kConstant, and for kTrainingMean without training points. Default 0, range [0, 1].
  double constant_prior_mean = 0.0;
  // PredictBatch shares forward substitutions among queries when the Cholesky factor has at
  // least this many non-zeros (default 2²⁰, 8 MB: beyond the caches, where single solves are
  // memory-bound). Measured on a lawnmower at l = 10: 2,000 points (0.4 M non-zeros) 70 µs per
  // query alone vs 110 µs shared; 10,000 points (4.6 M) 700 vs 320 µs. Range [0, ∞); 0 always
  // shares. Only speed depends on it.
  std::int64_t batch_sharing_min_nonzeros = std::int64_t{1} << 20;

  // Names the first invalid field and its value ("SaliencyGpOptions.length_scale must be finite
  // and > 0, got -1").
  Status Validate() const;
};

// Maps world positions into the W^½-scaled survey frame, where the kernel's d is the Euclidean
// distance: u = diag(1/Δd, 1/(ρ Δh), 1) R_w_sᵀ (X − o). Only the options' frame, spacing and ρ
// (cross_track_length_ratio) fields are used.
class SurveyMetric {
 public:
  explicit SurveyMetric(const SaliencyGpOptions& options);

  // R_w_s: its columns are the survey axes (along-track, cross-track, third) in the world.
  const Eigen::Matrix3d& rotation_world_survey() const { return R_w_s_; }
  // s = R_w_sᵀ (X − o), metres.
  Eigen::Vector3d ToSurveyFrame(const Eigen::Vector3d& position) const;
  // u = diag(1/Δd, 1/(ρ Δh), 1) s.
  Eigen::Vector3d ToScaled(const Eigen::Vector3d& position) const;
  // The kernel's d between two world positions.
  double Distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

 private:
  Eigen::Matrix3d R_w_s_;
  Eigen::Matrix3d scaled_from_world_;  // diag(1/Δd, 1/(ρ Δh), 1) R_w_sᵀ
  Eigen::Vector3d origin_;
};

// The Melkumyan–Ramos profile k at distance d ≥ 0 for support l > 0 and variance σ0: σ0 at d = 0,
// 0 for d ≥ l.
double MelkumyanRamosCovariance(double distance, double length_scale, double signal_variance);

// k(a, b) between two world positions under the options' metric, kernel form, l and σ0.
double SaliencyCovariance(const SaliencyGpOptions& options, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b);

// The GP's prediction at a position. `variance` is that of the latent saliency f (without the
// observation noise): an image taken there would have variance + noise_variance.
struct SaliencyPrediction {
  double mean = 0.0;
  double variance = 0.0;  // ≥ 0 (negative values are clamped); σ0 away from all training points
};

// The class of a relative variance r = σ²/σ0 among `classes` equal classes of [0, 1]: ⌊r C⌋, the
// last closed; r is clamped to [0, 1] and NaN counts as 1 (nothing known). The contexts in which
// LinkCalibration and SaliencyCalibration calibrate apart. classes ≥ 1.
int RelativeVarianceClass(double relative_variance, int classes);

class SaliencyGp {
 public:
  // A GP with default options (valid by construction), untrained.
  SaliencyGp();
  // InvalidArgument naming the field when the options are invalid.
  static StatusOr<SaliencyGp> Create(const SaliencyGpOptions& options);

  // Trains on saliency[i] observed at positions[i] (world frame, metres), replacing any previous
  // training. InvalidArgument when the sizes differ, or naming the index and value of a
  // non-finite position (or one so far from the survey origin that its grid cell overflows),
  // or of a saliency that is NaN or outside [0, 1]. Repeated positions are fine. An empty
  // training set is allowed (then every prediction is the prior). NumericalFailure if the
  // factorization fails: out of memory, or, with KernelForm::kIsotropic only, C not positive
  // definite (the message says so). On error the previous training, if any, is kept.
  Status Train(const std::vector<Eigen::Vector3d>& positions, const std::vector<double>& saliency);

  // Mean and latent variance at a world position. FailedPrecondition before Train;
  // InvalidArgument for a non-finite position. Costs O(neighbours in the support) for the mean
  // and a forward substitution over the supernodes above those neighbours for the variance.
  StatusOr<SaliencyPrediction> Predict(const Eigen::Vector3d& position) const;

  // Predict for many positions, all checked first (the first bad one is named by index);
  // InvalidArgument for a null output. On error *predictions is unspecified. For a large L (see
  // batch_sharing_min_nonzeros) nearby queries share one forward substitution, 16 at a time, by
  // dense matrix-matrix products on the supernodes their paths have in common, so each block of
  // L is read once for all of them: 2–3× faster per query than Predict at 10,000–20,000 points.
  // Otherwise it is Predict in a loop. Results equal Predict's up to rounding.
  Status PredictBatch(const std::vector<Eigen::Vector3d>& positions,
                      std::vector<SaliencyPrediction>* predictions) const;

  // log p(y | positions, hyper-parameters) of the training data (the prior mean taken as given,
  // even when it is the training mean). 0 before Train and for an empty training set.
  double LogMarginalLikelihood() const;

  // The latent variance of a prediction relative to the prior, σ²/σ0 ∈ [0, 1] (0: known
  // exactly, 1: nothing known there).
  double RelativeVariance(const SaliencyPrediction& prediction) const {
    return std::clamp(prediction.variance / options_.signal_variance, 0.0, 1.0);
  }

  const SaliencyGpOptions& options() const { return options_; }
  const SurveyMetric& metric() const { return metric_; }
  bool is_trained() const { return model_ != nullptr; }
  int num_training_points() const;
  // The prior mean m in use (constant_prior_mean before Train).
  double prior_mean() const;
  // Non-zeros of the Cholesky factor L (0 before Train or with no training points). Its memory
  // is 8 bytes per non-zero plus CHOLMOD's stored zeros (~20% more).
  std::int64_t factor_nonzeros() const;

 private:
  struct Model;  // the trained state: points in grid order, α, grid, factor (in the .cc)

  explicit SaliencyGp(const SaliencyGpOptions& options);

  SaliencyGpOptions options_;
  SurveyMetric metric_;
  std::shared_ptr<const Model> model_;  // null before Train; shared (immutable) among copies
};

}  // namespace oasis
