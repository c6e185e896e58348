#include "oasis/planning/link_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>

#include "isotonic_fit.h"
#include "oasis/planning/prior_strength.h"

namespace oasis {
namespace {

constexpr int kMaxBins = 1000;
constexpr double kMaxPriorStrength = 1e9;
constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;
// A piece with h·max(1, |m|) below this uses the Taylor series of its weights (see the header).
constexpr double kSeriesLimit = 1e-3;
// Dykstra's projection stops when an iteration moves no entry by more than this and the two
// half-projections agree to it.
constexpr double kProjectionTolerance = 1e-12;
constexpr int kMaxProjectionIterations = 10000;

// Φ(z), 1 − Φ(z) and φ(z), the smaller tail from erfc so that it keeps full relative accuracy.
struct NormalAt {
  double z;
  double lower;    // Φ(z)
  double upper;    // 1 − Φ(z)
  double density;  // φ(z)
};

NormalAt EvaluateNormal(double z) {
  NormalAt n;
  n.z = z;
  if (z < 0.0) {
    n.lower = 0.5 * std::erfc(-z * kInvSqrt2);
    n.upper = 1.0 - n.lower;
  } else {
    n.upper = 0.5 * std::erfc(z * kInvSqrt2);
    n.lower = 1.0 - n.upper;
  }
  n.density = kInvSqrt2Pi * std::exp(-0.5 * z * z);
  return n;
}

// For the piece [l, r] (a, b: the normal at its standardized ends): the probability p of
// S ∈ [l, r] and the part K of it that linear interpolation gives to r,
//   K = E[(S − l)/(r − l); l < S < r] = [φ(a) − φ(b) − a p] / (b − a).
// Narrow pieces (h = (b − a)/2, m = (a + b)/2, h max(1, |m|) < kSeriesLimit) use, from
// φ(m + u) = φ(m) Σ_k He_k(m) (−u)^k / k!,
//   p = 2hφ(m) [1 + He₂ h²/6 + He₄ h⁴/120],   K = p/2 − φ(m) h² [m/3 + He₃ h²/30],
// whose next terms are O((h max(1, |m|))⁶) relative, below rounding.
void PieceWeights(double l, double r, const NormalAt& a, const NormalAt& b, double mean,
                  double stddev, double* p, double* k) {
  const double h = 0.5 * (r - l) / stddev;
  const double m = (0.5 * l + 0.5 * r - mean) / stddev;
  if (h * std::max(1.0, std::abs(m)) < kSeriesLimit) {
    const double m2 = m * m;
    const double density = kInvSqrt2Pi * std::exp(-0.5 * m2);
    if (!(density > 0.0)) {
      *p = *k = 0.0;
      return;
    }
    const double h2 = h * h;
    const double he2 = m2 - 1.0;
    const double he3 = m * (m2 - 3.0);
    const double he4 = (m2 - 6.0) * m2 + 3.0;
    const double half_mass = h * density * (1.0 + he2 * h2 / 6.0 + he4 * h2 * h2 / 120.0);
    *p = 2.0 * half_mass;
    *k = half_mass - density * h2 * (m / 3.0 + he3 * h2 / 30.0);
  } else {
    *p = a.z >= 0.0 ? a.upper - b.upper : b.lower - a.lower;
    if (!(*p > 0.0)) {
      *p = *k = 0.0;
      return;
    }
    *k = ((a.density - b.density) - a.z * *p) / (2.0 * h);
    // Only when σ is negligible against the piece (a standardized end overflowed): the mass sits
    // at clamp(mean, l, r).
    if (!std::isfinite(*k)) *k = *p * std::clamp((mean - l) / (r - l), 0.0, 1.0);
  }
  *k = std::clamp(*k, 0.0, *p);
}

// E[f(clamp(S, x_0, x_{n−1}))], S ~ N(mean, stddev²), stddev > 0 (+inf allowed), f the linear
// interpolant of (knot(k), value(k)), k < n, n ≥ 1, knots strictly increasing.
template <typename Knot, typename Value>
double Expectation(int n, const Knot& knot, const Value& value, double mean, double stddev) {
  if (n == 1) return value(0);
  if (std::isinf(stddev)) return 0.5 * (value(0) + value(n - 1));
  double x_left = knot(0);
  double y_left = value(0);
  NormalAt left = EvaluateNormal((x_left - mean) / stddev);
  double lowest = y_left;
  double highest = y_left;
  double sum = left.lower * y_left;
  for (int i = 1; i < n; ++i) {
    const double x_right = knot(i);
    const double y_right = value(i);
    const NormalAt right = EvaluateNormal((x_right - mean) / stddev);
    double p = 0.0;
    double k = 0.0;
    PieceWeights(x_left, x_right, left, right, mean, stddev, &p, &k);
    sum += (p - k) * y_left + k * y_right;
    lowest = std::min(lowest, y_right);
    highest = std::max(highest, y_right);
    x_left = x_right;
    y_left = y_right;
    left = right;
  }
  sum += left.upper * y_left;
  return std::clamp(sum, lowest, highest);
}

using planning_internal::FitNondecreasing;
using Block = planning_internal::PooledBlock;

// Row-wise (along j, every i) or column-wise (along i, every j) fits of a column-major n × n x.
void FitRows(const Eigen::MatrixXd& weights, Eigen::MatrixXd* x, std::vector<Block>* blocks) {
  const int n = static_cast<int>(x->rows());
  for (int i = 0; i < n; ++i) FitNondecreasing(x->data() + i, weights.data() + i, n, n, blocks);
}

void FitColumns(const Eigen::MatrixXd& weights, Eigen::MatrixXd* x, std::vector<Block>* blocks) {
  const int n = static_cast<int>(x->rows());
  for (int j = 0; j < n; ++j) {
    FitNondecreasing(x->data() + j * n, weights.data() + j * n, n, 1, blocks);
  }
}

// Saliency s ∈ [0, 1] as (i, t): between centres c_i and c_i+1 at fraction t (n ≥ 2), clamped to
// the outer centres.
void Locate(double s, int n, int* i, double* t) {
  const double u = std::clamp(s * n - 0.5, 0.0, static_cast<double>(n - 1));
  *i = std::min(static_cast<int>(u), n - 2);
  *t = u - *i;
}

std::string SaliencyError(const std::string& field, double value) {
  std::ostringstream message;
  message << field << " must be in [0, 1], got " << value;
  return message.str();
}

bool IsSaliency(double s) { return s >= 0.0 && s <= 1.0; }  // false for NaN

}  // namespace

StatusOr<double> CensoredNormalExpectation(const std::vector<double>& knots,
                                           const std::vector<double>& values, double mean,
                                           double stddev) {
  std::ostringstream message;
  if (knots.empty()) {
    message << "knots must not be empty";
  } else if (knots.size() != values.size()) {
    message << "knots and values must have the same size, got " << knots.size() << " and "
            << values.size();
  } else if (!std::isfinite(mean)) {
    message << "mean must be finite, got " << mean;
  } else if (!(stddev >= 0.0)) {
    message << "stddev must be >= 0 (or +inf), got " << stddev;
  } else {
    for (size_t k = 0; k < knots.size() && message.tellp() == 0; ++k) {
      if (!std::isfinite(knots[k])) {
        message << "knots[" << k << "] must be finite, got " << knots[k];
      } else if (k > 0 && !(knots[k] > knots[k - 1])) {
        message << "knots must be strictly increasing: knots[" << k << "] = " << knots[k]
                << " <= knots[" << k - 1 << "] = " << knots[k - 1];
      } else if (!std::isfinite(values[k])) {
        message << "values[" << k << "] must be finite, got " << values[k];
      }
    }
  }
  if (message.tellp() != 0) return InvalidArgumentError(message.str());

  const int n = static_cast<int>(knots.size());
  if (stddev == 0.0) {
    // f(clamp(mean)): the piece [x_{i−1}, x_i] holding mean.
    if (mean <= knots.front()) return values.front();
    if (mean >= knots.back()) return values.back();
    const int i = static_cast<int>(std::upper_bound(knots.begin(), knots.end(), mean) -
                                   knots.begin());
    const double t = (mean - knots[i - 1]) / (knots[i] - knots[i - 1]);
    return (1.0 - t) * values[i - 1] + t * values[i];
  }
  return Expectation(
      n, [&](int k) { return knots[k]; }, [&](int k) { return values[k]; }, mean, stddev);
}

double DefaultLinkPrior(double target_saliency, double virtual_saliency) {
  const double weaker = std::clamp(std::min(target_saliency, virtual_saliency), 0.0, 1.0);
  return 0.9 * weaker * weaker;
}

StatusOr<Eigen::MatrixXd> SampleLinkPrior(int bins,
                                          const std::function<double(double, double)>& prior) {
  if (bins < 1 || bins > kMaxBins) {
    return InvalidArgumentError("bins must be in [1, " + std::to_string(kMaxBins) + "], got " +
                                std::to_string(bins));
  }
  if (!prior) return InvalidArgumentError("prior must be a callable function, got an empty one");
  Eigen::MatrixXd table(bins, bins);
  for (int i = 0; i < bins; ++i) {
    for (int j = 0; j < bins; ++j) table(i, j) = prior((i + 0.5) / bins, (j + 0.5) / bins);
  }
  return table;
}

Status LinkModelOptions::Validate() const {
  std::ostringstream message;
  if (bins < 1 || bins > kMaxBins) {
    message << "LinkModelOptions.bins must be in [1, " << kMaxBins << "], got " << bins;
  } else if (!(prior_strength > 0.0 && prior_strength <= kMaxPriorStrength)) {
    message << "LinkModelOptions.prior_strength must be in (0, " << kMaxPriorStrength << "], got "
            << prior_strength;
  } else if (!(prior_level_penalty > 0.0 && prior_level_penalty <= kMaxPriorStrength)) {
    message << "LinkModelOptions.prior_level_penalty must be in (0, " << kMaxPriorStrength
            << "], got " << prior_level_penalty;
  } else if (prior_table.size() != 0 &&
             (prior_table.rows() != bins || prior_table.cols() != bins)) {
    message << "LinkModelOptions.prior_table must be empty or " << bins << " x " << bins
            << " (bins x bins), got " << prior_table.rows() << " x " << prior_table.cols();
  } else {
    for (int i = 0; i < prior_table.rows() && message.tellp() == 0; ++i) {
      for (int j = 0; j < prior_table.cols() && message.tellp() == 0; ++j) {
        const double p = prior_table(i, j);
        if (!(p >= 0.0 && p <= 1.0)) {
          message << "LinkModelOptions.prior_table(" << i << ", " << j << ") must be in [0, 1], got "
                  << p;
        } else if (i > 0 && p < prior_table(i - 1, j)) {
          message << "LinkModelOptions.prior_table(" << i << ", " << j << ") = " << p
                  << " is below prior_table(" << i - 1 << ", " << j << ") = " << prior_table(i - 1, j)
                  << ": the prior must be nondecreasing in target saliency (down each column)";
        } else if (j > 0 && p < prior_table(i, j - 1)) {
          message << "LinkModelOptions.prior_table(" << i << ", " << j << ") = " << p
                  << " is below prior_table(" << i << ", " << j - 1 << ") = " << prior_table(i, j - 1)
                  << ": the prior must be nondecreasing in virtual saliency (along each row)";
        }
      }
    }
  }
  if (message.tellp() != 0) return InvalidArgumentError(message.str());
  return Status::Ok();
}

LinkModel::LinkModel()
    : LinkModel([] {
        LinkModelOptions options;
        options.prior_table = *SampleLinkPrior(options.bins);
        return options;
      }()) {}

LinkModel::LinkModel(LinkModelOptions options)
    : options_(std::move(options)),
      attempts_(Eigen::MatrixXi::Zero(options_.bins, options_.bins)),
      successes_(Eigen::MatrixXi::Zero(options_.bins, options_.bins)),
      table_(options_.prior_table),
      prior_(options_.prior_table),
      column_multipliers_(Eigen::MatrixXd::Zero(options_.bins, options_.bins)),
      prior_strength_(options_.prior_strength) {}

StatusOr<LinkModel> LinkModel::Create(const LinkModelOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  LinkModelOptions filled = options;
  if (filled.prior_table.size() == 0) filled.prior_table = *SampleLinkPrior(filled.bins);
  return LinkModel(std::move(filled));
}

int LinkModel::BinOf(double saliency) const {
  return std::min(static_cast<int>(saliency * options_.bins), options_.bins - 1);
}

void LinkModel::Record(double target_saliency, double virtual_saliency, bool success) {
  const int i = BinOf(target_saliency);
  const int j = BinOf(virtual_saliency);
  ++attempts_(i, j);
  ++num_attempts_;
  if (success) {
    ++successes_(i, j);
    ++num_successes_;
  }
}

Status LinkModel::RecordAttempt(double target_saliency, double virtual_saliency, bool success) {
  if (!IsSaliency(target_saliency)) {
    return InvalidArgumentError(SaliencyError("target_saliency", target_saliency));
  }
  if (!IsSaliency(virtual_saliency)) {
    return InvalidArgumentError(SaliencyError("virtual_saliency", virtual_saliency));
  }
  Record(target_saliency, virtual_saliency, success);
  Project();
  return Status::Ok();
}

Status LinkModel::RecordAttempts(const std::vector<RegistrationAttempt>& attempts) {
  for (size_t k = 0; k < attempts.size(); ++k) {
    const std::string prefix = "attempts[" + std::to_string(k) + "].";
    if (!IsSaliency(attempts[k].target_saliency)) {
      return InvalidArgumentError(
          SaliencyError(prefix + "target_saliency", attempts[k].target_saliency));
    }
    if (!IsSaliency(attempts[k].virtual_saliency)) {
      return InvalidArgumentError(
          SaliencyError(prefix + "virtual_saliency", attempts[k].virtual_saliency));
    }
  }
  for (const RegistrationAttempt& a : attempts) {
    Record(a.target_saliency, a.virtual_saliency, a.success);
  }
  if (!attempts.empty()) Project();
  return Status::Ok();
}

Eigen::MatrixXd LinkModel::PosteriorMean() const {
  // m = p + (s − n p)/(n + w): exactly p in a bin without attempts.
  const Eigen::ArrayXXd p = prior_.array();
  const Eigen::ArrayXXd n = attempts_.cast<double>().array();
  const Eigen::ArrayXXd s = successes_.cast<double>().array();
  return (p + (s - n * p) / (n + prior_strength_)).matrix();
}

void LinkModel::Project() {
  // The filled bins, against the prior as configured.
  std::vector<BinOutcomes> bins;
  std::vector<std::pair<int, int>> where;
  for (int j = 0; j < options_.bins; ++j) {
    for (int i = 0; i < options_.bins; ++i) {
      if (attempts_(i, j) == 0) continue;
      bins.push_back({attempts_(i, j), successes_(i, j), options_.prior_table(i, j)});
      where.emplace_back(i, j);
    }
  }
  if (options_.fit_prior_level) {
    prior_level_ = FitPriorLevel(bins, options_.prior_level_penalty, prior_level_);
    prior_ = options_.prior_table.unaryExpr([&](double p) { return prior_level_.Apply(p); });
    for (size_t k = 0; k < bins.size(); ++k) bins[k].prior_mean = prior_(where[k].first, where[k].second);
  }
  if (options_.fit_prior_strength) {
    prior_strength_ = MostLikelyPriorStrength(bins, DefaultPriorStrengthCandidates(), options_.prior_strength);
  }
  const Eigen::MatrixXd mean = PosteriorMean();
  const Eigen::MatrixXd weights = (attempts_.cast<double>().array() + prior_strength_).matrix();
  const int n = options_.bins;
  std::vector<Block> blocks;
  blocks.reserve(n);
  // Dykstra's algorithm as block-coordinate ascent on the dual: with x = m − P − Q,
  //   y = Π_rows(m − Q),  P = m − Q − y;   x = Π_cols(m − P),  Q = m − P − x,
  // P, Q in the W-polar cones of the row and column constraints. W Q is the multiplier of the
  // column constraints in the plain inner product, so W_new⁻¹ (W Q)_old is a valid start after the
  // weights change, and a near-optimal one after a few new attempts (a warm start).
  Eigen::MatrixXd Q = (column_multipliers_.array() / weights.array()).matrix();
  Eigen::MatrixXd x = table_;
  Eigen::MatrixXd y(n, n);
  Eigen::MatrixXd next(n, n);
  for (int iteration = 0; iteration < kMaxProjectionIterations; ++iteration) {
    y = mean - Q;
    FitRows(weights, &y, &blocks);
    next = y + Q;  // m − P
    FitColumns(weights, &next, &blocks);
    Q += y - next;
    const double change = (next - x).cwiseAbs().maxCoeff();
    const double gap = (next - y).cwiseAbs().maxCoeff();
    x.swap(next);
    if (change <= kProjectionTolerance && gap <= kProjectionTolerance) break;
  }
  column_multipliers_ = (Q.array() * weights.array()).matrix();
  // Remove the residual violation (≤ the tolerance once converged): exactly monotone, in [0, 1].
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      double v = x(i, j);
      if (i > 0) v = std::max(v, x(i - 1, j));
      if (j > 0) v = std::max(v, x(i, j - 1));
      x(i, j) = std::clamp(v, 0.0, 1.0);
    }
  }
  table_ = std::move(x);
}

double LinkModel::SuccessProbability(double target_saliency, double virtual_saliency) const {
  if (std::isnan(target_saliency) || std::isnan(virtual_saliency)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const int n = options_.bins;
  if (n == 1) return table_(0, 0);
  int i = 0;
  int j = 0;
  double t = 0.0;
  double s = 0.0;
  Locate(std::clamp(target_saliency, 0.0, 1.0), n, &i, &t);
  Locate(std::clamp(virtual_saliency, 0.0, 1.0), n, &j, &s);
  return (1.0 - t) * ((1.0 - s) * table_(i, j) + s * table_(i, j + 1)) +
         t * ((1.0 - s) * table_(i + 1, j) + s * table_(i + 1, j + 1));
}

StatusOr<double> LinkModel::LinkProbabilityFromMean(double target_saliency, double mean) const {
  return LinkProbability(target_saliency, mean, 0.0);
}

StatusOr<double> LinkModel::LinkProbability(double target_saliency, double mean,
                                            double variance) const {
  if (!std::isfinite(target_saliency) || !std::isfinite(mean) || !(variance >= 0.0)) {
    std::ostringstream message;  // only on error: a stream costs more than the whole evaluation
    if (!std::isfinite(target_saliency)) {
      message << "target_saliency must be finite, got " << target_saliency;
    } else if (!std::isfinite(mean)) {
      message << "mean must be finite, got " << mean;
    } else {
      message << "variance must be >= 0 (or +inf), got " << variance;
    }
    return InvalidArgumentError(message.str());
  }

  if (variance == 0.0) return SuccessProbability(target_saliency, std::clamp(mean, 0.0, 1.0));
  const int n = options_.bins;
  if (n == 1) return table_(0, 0);
  // s ↦ g(target, s): linear interpolation of the row interpolated at the target, knots c_j; it is
  // constant outside [c_0, c_n−1], so censoring to [0, 1] equals clamping to [c_0, c_n−1].
  int i = 0;
  double t = 0.0;
  Locate(std::clamp(target_saliency, 0.0, 1.0), n, &i, &t);
  const auto knot = [this](int j) { return BinCentre(j); };
  const auto value = [&](int j) { return (1.0 - t) * table_(i, j) + t * table_(i + 1, j); };
  return Expectation(n, knot, value, mean, std::sqrt(variance));
}

}  // namespace oasis
