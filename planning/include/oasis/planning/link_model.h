// LinkModel: will a camera registration succeed? (METHOD §4.)
//
// g(S_Lt, S_Lv) is the probability that a registration between overlapping images of target
// saliency S_Lt and virtual (query) saliency S_Lv succeeds. It is a B × B table over [0, 1]²
// (rows: target saliency, columns: virtual saliency; bin i = [i/B, (i+1)/B), the last closed, its
// value held at the centre c_i = (i + ½)/B), learned online from the robot's own attempts:
//
//   posterior mean  m_ij = (s_ij + w p_ij) / (n_ij + w)
//
// with n_ij attempts and s_ij successes recorded in bin (i, j), p_ij the prior table and w the prior
// strength (pseudo-attempts per bin). The table g_ij is the projection of m onto the tables that
// are nondecreasing along rows and columns, in the weighted least-squares sense
//
//   g = argmin Σ_ij (n_ij + w)(x_ij − m_ij)²   s.t.  x_ij ≤ x_i+1,j,  x_ij ≤ x_i,j+1,
//
// found by Dykstra's alternating projections (row-wise and column-wise weighted pool-adjacent-
// violators, which are the exact projections onto each half of the constraints) to 1e-12, then a
// cumulative-max sweep x_ij ← max(x_ij, x_i−1,j, x_i,j−1) that removes any residual violation, so
// the table is exactly monotone. g between the centres is bilinear in the table, constant beyond
// the outer centres: continuous, piecewise bilinear, nondecreasing in both arguments.
//
// Link probability with the GP's prediction N(μ, σ²) of the virtual saliency censored to [0, 1]:
//
//   P_L = Φ(−μ/σ) g(S_Lt, 0) + (1 − Φ((1−μ)/σ)) g(S_Lt, 1) + ∫₀¹ g(S_Lt, s) φ((s−μ)/σ)/σ ds
//       = E[ g(S_Lt, clamp(S, 0, 1)) ],  S ~ N(μ, σ²).
//
// For fixed S_Lt, s ↦ g(S_Lt, s) is piecewise linear with knots c_0 … c_B−1, so P_L is computed
// exactly (up to rounding, no quadrature) by CensoredNormalExpectation below. The planner learns g
// from its own attempts only; nothing here reads a simulator's true model.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "oasis/base/status.h"
#include "oasis/planning/prior_level.h"

namespace oasis {

// E[f(clamp(S, x_0, x_m))] for S ~ N(mean, stddev²), f the piecewise-linear interpolant of the
// points (knots[k], values[k]). Writing z_k = (x_k − μ)/σ, it is the convex combination
//
//   Φ(z_0) y_0 + Σ_k [ (p_k − K_k) y_k + K_k y_k+1 ] + (1 − Φ(z_m)) y_m,
//   p_k = Φ(z_k+1) − Φ(z_k),   K_k = ∫ (z − z_k)/(z_k+1 − z_k) φ(z) dz over [z_k, z_k+1]
//       = [φ(z_k) − φ(z_k+1) − z_k p_k] / (z_k+1 − z_k),
//
// evaluated in closed form with erfc (upper-tail form where that avoids cancellation) and, when a
// piece is narrow against σ (h max(1, |m|) < 1e-3, h its half-width and m its centre in σ units), by
// the Taylor series of p_k and K_k in h to O(h⁶) (below rounding there), so huge σ stays accurate.
// stddev = 0 gives f(clamp(mean)); stddev = +inf gives (y_0 + y_m)/2. The result is clamped to
// [min y, max y]. InvalidArgument when knots and values differ in size or are empty, knots are not
// finite and strictly increasing, a value is not finite, mean is not finite, or stddev is NaN or
// negative; the message names the argument (and index) and the value.
StatusOr<double> CensoredNormalExpectation(const std::vector<double>& knots,
                                           const std::vector<double>& values, double mean,
                                           double stddev);

// The default prior success probability (our choice, conservative):
//   p0(a, b) = 0.9 · min(a, b)²,
// nondecreasing in both arguments. A registration needs texture in both images, so the weaker
// image decides, and weakly textured pairs get almost nothing: 0 when either image is featureless,
// 0.02 at (0.85, 0.15), 0.225 at (½, ½), 0.9 at (1, 1). (The earlier 0.05 + 0.9·smoothstep(√(a b))
// gave 0.31 at (0.85, 0.15) where registrations of such pairs succeed about 1 % of the time.)
// Being low where the robot has not tried, it is raised by the attempts that succeed. Arguments
// are clamped to [0, 1].
double DefaultLinkPrior(double target_saliency, double virtual_saliency);

// A bins × bins prior table: prior(c_i, c_j) at the bin centres c_i = (i + ½)/bins.
// InvalidArgument naming `bins` when it is outside [1, 1000], or an empty `prior`.
StatusOr<Eigen::MatrixXd> SampleLinkPrior(
    int bins, const std::function<double(double, double)>& prior = DefaultLinkPrior);

struct LinkModelOptions {
  // Bins per saliency axis; the table is bins × bins. Default 10, range [1, 1000].
  int bins = 10;
  // Prior weight in pseudo-attempts per bin: bin (i, j) starts as prior_strength attempts of which
  // the fraction prior_table(i, j) succeeded. Default 5, range (0, 1e9].
  double prior_strength = 5.0;
  // Choose the prior weight from the attempts instead, before each projection: the candidate of
  // DefaultPriorStrengthCandidates() with the largest beta-binomial evidence of the recorded
  // outcomes under the prior table (prior_strength.h), prior_strength when none beats it. A prior
  // the attempts contradict then gives way quickly; one they bear out holds. Default true.
  bool fit_prior_strength = true;
  // Fit the prior table's level and contrast to the attempts, before the prior weight: the prior
  // in use is σ(a + b logit prior_table), (a, b) the penalized likelihood fit of the recorded
  // outcomes (prior_level.h). A prior whose shape is right but whose level is a guess then rises
  // or falls with the attempts, and empty bins follow the filled ones instead of holding them
  // back through the monotone projection. Default true.
  bool fit_prior_level = true;
  // λ of that fit: the penalty λ/2 (a² + (b − 1)²) that keeps the prior as given until outcomes
  // outweigh it. Default 1, range (0, 1e9].
  double prior_level_penalty = 1.0;
  // Prior success probability per bin: bins × bins, rows target saliency, columns virtual
  // saliency, entries in [0, 1], nondecreasing along rows and columns. Empty (default): the
  // DefaultLinkPrior sampled at the bin centres (SampleLinkPrior).
  Eigen::MatrixXd prior_table;

  // Names the first invalid field and its value (for prior_table, the entry).
  Status Validate() const;
};

// One registration attempt the robot made: the two images' local saliencies and the outcome.
struct RegistrationAttempt {
  double target_saliency = 0.0;
  double virtual_saliency = 0.0;
  bool success = false;
};

// A copyable value; const methods modify nothing and are thread-safe.
class LinkModel {
 public:
  using Options = LinkModelOptions;

  // The default model (LinkModelOptions{}), with no attempts.
  LinkModel();

  // InvalidArgument from options.Validate().
  static StatusOr<LinkModel> Create(const LinkModelOptions& options);

  // Records one attempt and re-projects the table (O(bins²) per sweep; a few sweeps typically).
  // InvalidArgument "target_saliency must be in [0, 1], got …" (or virtual_saliency) for a NaN or
  // out-of-range saliency; nothing is recorded then.
  Status RecordAttempt(double target_saliency, double virtual_saliency, bool success);
  // Records a batch with one projection at the end. All or nothing: InvalidArgument
  // "attempts[k].target_saliency must be in [0, 1], got …" records none.
  Status RecordAttempts(const std::vector<RegistrationAttempt>& attempts);

  // g(target, virtual): bilinear in the table, inputs clamped to [0, 1]; NaN if an input is NaN.
  double SuccessProbability(double target_saliency, double virtual_saliency) const;

  // P_L = E[g(target, clamp(S, 0, 1))], S ~ N(mean, variance), exact (see the file comment).
  // variance = 0 gives g(target, clamp(mean)); variance = +inf gives the average of g(target, 0)
  // and g(target, 1). target_saliency is clamped to [0, 1]. InvalidArgument naming
  // target_saliency or mean when not finite, variance when NaN or negative.
  StatusOr<double> LinkProbability(double target_saliency, double mean, double variance) const;

  // The PDN variant (METHOD §7): saliency only, no variance: g(target, clamp(mean)).
  // InvalidArgument naming target_saliency or mean when not finite.
  StatusOr<double> LinkProbabilityFromMean(double target_saliency, double mean) const;

  const LinkModelOptions& options() const { return options_; }  // prior_table filled in
  int bins() const { return options_.bins; }
  // c_i = (i + ½)/bins, the saliency at which bin i's value sits.
  double BinCentre(int i) const { return (i + 0.5) / options_.bins; }

  const Eigen::MatrixXd& prior_table() const { return options_.prior_table; }
  // The prior in use: prior_table, or its fitted transform (fit_prior_level), and that transform.
  const Eigen::MatrixXd& fitted_prior() const { return prior_; }
  const PriorLevel& prior_level() const { return prior_level_; }
  // The prior weight in use: options().prior_strength, or the fitted one.
  double prior_strength() const { return prior_strength_; }
  // Recorded attempts and successes per bin (rows target, columns virtual saliency).
  const Eigen::MatrixXi& attempts() const { return attempts_; }
  const Eigen::MatrixXi& successes() const { return successes_; }
  int num_attempts() const { return num_attempts_; }
  int num_successes() const { return num_successes_; }
  // m_ij = (s_ij + w p_ij)/(n_ij + w), w = prior_strength(), p = fitted_prior(), before the
  // monotone projection.
  Eigen::MatrixXd PosteriorMean() const;
  // g at the bin centres: the monotone projection of PosteriorMean().
  const Eigen::MatrixXd& table() const { return table_; }

 private:
  explicit LinkModel(LinkModelOptions options);  // options valid, prior_table filled
  void Record(double target_saliency, double virtual_saliency, bool success);
  void Project();
  int BinOf(double saliency) const;

  LinkModelOptions options_;
  Eigen::MatrixXi attempts_;
  Eigen::MatrixXi successes_;
  Eigen::MatrixXd table_;
  Eigen::MatrixXd prior_;  // the prior in use
  PriorLevel prior_level_;
  // The projection's dual (column-constraint multipliers), kept to warm-start the next one.
  Eigen::MatrixXd column_multipliers_;
  double prior_strength_ = 0.0;
  int num_attempts_ = 0;
  int num_successes_ = 0;
};

}  // namespace oasis
