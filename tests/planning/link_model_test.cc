#include "oasis/planning/link_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace oasis {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool Contains(const Status& status, const std::string& text) {
  return status.message().find(text) != std::string::npos;
}

// Φ(z) and 1 − Φ(z) from erfc.
double NormalLower(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
double NormalUpper(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

// n-point Gauss–Legendre rule on [−1, 1], nodes by Newton's method on P_n.
struct GaussLegendre {
  std::vector<double> nodes;
  std::vector<double> weights;
};

GaussLegendre MakeGaussLegendre(int n) {
  GaussLegendre rule;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0;
      double p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.nodes.push_back(x);
    rule.weights.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return rule;
}

// E[f(clamp(S, lo, hi))] for S ~ N(mu, sigma²) by quadrature: the two clamped tails plus
// ∫ f(s) φ((s − μ)/σ)/σ ds over [lo, hi], split at `breaks` (where f has kinks) and, within
// μ ± 40σ (outside it the density is below e⁻⁸⁰⁰), into panels no wider than σ/4, each integrated
// by 12-point Gauss–Legendre.
template <typename F>
double QuadratureExpectation(const F& f, std::vector<double> breaks, double mu, double sigma) {
  static const GaussLegendre rule = MakeGaussLegendre(12);
  std::sort(breaks.begin(), breaks.end());
  const double lo = breaks.front();
  const double hi = breaks.back();
  double sum = NormalLower((lo - mu) / sigma) * f(lo) + NormalUpper((hi - mu) / sigma) * f(hi);
  for (double end : {mu - 40.0 * sigma, mu + 40.0 * sigma}) {
    if (end > lo && end < hi) breaks.push_back(end);
  }
  std::sort(breaks.begin(), breaks.end());
  for (size_t k = 0; k + 1 < breaks.size(); ++k) {
    const double width = breaks[k + 1] - breaks[k];
    if (width <= 0.0) continue;
    const bool in_window =
        breaks[k + 1] > mu - 40.0 * sigma && breaks[k] < mu + 40.0 * sigma;
    const int panels =
        in_window ? std::max(1, static_cast<int>(std::ceil(width / (0.25 * sigma)))) : 1;
    const double h = width / panels;
    for (int q = 0; q < panels; ++q) {
      const double centre = breaks[k] + (q + 0.5) * h;
      for (size_t r = 0; r < rule.nodes.size(); ++r) {
        const double s = centre + 0.5 * h * rule.nodes[r];
        const double z = (s - mu) / sigma;
        sum += 0.5 * h * rule.weights[r] * f(s) * std::exp(-0.5 * z * z) / (sigma * std::sqrt(2 * M_PI));
      }
    }
  }
  return sum;
}

double QuadratureLinkProbability(const LinkModel& model, double target, double mu, double sigma) {
  std::vector<double> breaks = {0.0, 1.0};
  for (int j = 0; j < model.bins(); ++j) breaks.push_back(model.BinCentre(j));
  return QuadratureExpectation([&](double s) { return model.SuccessProbability(target, s); },
                               breaks, mu, sigma);
}

// A model with a bumpy learned table: random per-bin success rates, 40 attempts per bin.
LinkModel BumpyModel(int bins = 10, unsigned seed = 7) {
  LinkModelOptions options;
  options.bins = bins;
  options.prior_strength = 2.0;
  StatusOr<LinkModel> model = LinkModel::Create(options);
  EXPECT_TRUE(model.ok()) << model.status().ToString();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<RegistrationAttempt> attempts;
  for (int i = 0; i < bins; ++i) {
    for (int j = 0; j < bins; ++j) {
      const double rate = uniform(rng);
      for (int k = 0; k < 40; ++k) {
        attempts.push_back({(i + uniform(rng)) / bins, (j + uniform(rng)) / bins,
                            uniform(rng) < rate});
      }
    }
  }
  EXPECT_TRUE(model->RecordAttempts(attempts).ok());
  return *model;
}

bool IsMonotone(const Eigen::MatrixXd& table) {
  for (int i = 0; i < table.rows(); ++i) {
    for (int j = 0; j < table.cols(); ++j) {
      if (i > 0 && table(i, j) < table(i - 1, j)) return false;
      if (j > 0 && table(i, j) < table(i, j - 1)) return false;
    }
  }
  return true;
}

// Σ w (x − m)², the objective the table minimizes over monotone tables.
double WeightedSquaredError(const LinkModel& model, const Eigen::MatrixXd& x) {
  const Eigen::ArrayXXd w = model.attempts().cast<double>().array() + model.options().prior_strength;
  return (w * (x - model.PosteriorMean()).array().square()).sum();
}

TEST(LinkModelTest, DefaultPriorHasTheDocumentedShape) {
  EXPECT_DOUBLE_EQ(DefaultLinkPrior(0.0, 0.7), 0.0);
  EXPECT_DOUBLE_EQ(DefaultLinkPrior(0.3, 0.0), 0.0);
  EXPECT_NEAR(DefaultLinkPrior(0.85, 0.15), 0.02025, 1e-15);  // textureless pairs get little
  EXPECT_DOUBLE_EQ(DefaultLinkPrior(0.5, 0.5), 0.225);
  EXPECT_DOUBLE_EQ(DefaultLinkPrior(1.0, 1.0), 0.9);
  EXPECT_DOUBLE_EQ(DefaultLinkPrior(-3.0, 2.0), DefaultLinkPrior(0.0, 1.0));
  for (int i = 0; i <= 100; ++i) {
    for (int j = 0; j <= 100; ++j) {
      const double p = DefaultLinkPrior(i / 100.0, j / 100.0);
      EXPECT_GE(p, 0.0);
      EXPECT_LE(p, 0.9 + 1e-15);
      EXPECT_EQ(p, DefaultLinkPrior(j / 100.0, i / 100.0));
      if (i > 0) { EXPECT_GE(p, DefaultLinkPrior((i - 1) / 100.0, j / 100.0)); }
      if (j > 0) { EXPECT_GE(p, DefaultLinkPrior(i / 100.0, (j - 1) / 100.0)); }
    }
  }
}

TEST(LinkModelTest, PriorOnlyGivesThePriorTable) {
  const LinkModel model;
  EXPECT_EQ(model.bins(), 10);
  EXPECT_EQ(model.num_attempts(), 0);
  const StatusOr<Eigen::MatrixXd> prior = SampleLinkPrior(10);
  ASSERT_TRUE(prior.ok());
  EXPECT_EQ(model.table(), *prior);
  EXPECT_EQ(model.prior_table(), *prior);
  EXPECT_EQ(model.PosteriorMean(), *prior);
  EXPECT_EQ(model.SuccessProbability(0.55, 0.85), (*prior)(5, 8));

  // A custom prior, sampled from a function, is the table until an attempt is recorded.
  LinkModelOptions options;
  options.bins = 7;
  options.prior_strength = 3.0;
  options.prior_table = *SampleLinkPrior(7, [](double a, double b) { return 0.1 + 0.8 * a * b; });
  const StatusOr<LinkModel> custom = LinkModel::Create(options);
  ASSERT_TRUE(custom.ok()) << custom.status().ToString();
  EXPECT_EQ(custom->table(), options.prior_table);
  EXPECT_DOUBLE_EQ(custom->SuccessProbability(custom->BinCentre(2), custom->BinCentre(5)),
                   0.1 + 0.8 * (2.5 / 7) * (5.5 / 7));
}

TEST(LinkModelTest, SuccessProbabilityIsBilinearBetweenCentresAndFlatBeyondThem) {
  const LinkModel model = BumpyModel(6);
  const Eigen::MatrixXd& g = model.table();
  const auto c = [&](int i) { return model.BinCentre(i); };
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(model.SuccessProbability(c(i), c(j)), g(i, j));
  }
  // A point at fractions (0.3, 0.8) of the cell between centres (2, 4) and (3, 5).
  const double t = 0.3;
  const double s = 0.8;
  const double expected = (1 - t) * ((1 - s) * g(2, 4) + s * g(2, 5)) +
                          t * ((1 - s) * g(3, 4) + s * g(3, 5));
  EXPECT_NEAR(model.SuccessProbability(c(2) + t / 6, c(4) + s / 6), expected, 1e-15);
  // Constant beyond the outer centres, inputs clamped to [0, 1].
  EXPECT_DOUBLE_EQ(model.SuccessProbability(0.0, 0.0), g(0, 0));
  EXPECT_DOUBLE_EQ(model.SuccessProbability(0.04, 1.0), g(0, 5));
  EXPECT_DOUBLE_EQ(model.SuccessProbability(-2.0, 7.0), g(0, 5));
  EXPECT_DOUBLE_EQ(model.SuccessProbability(1.0, c(3)), g(5, 3));
  EXPECT_TRUE(std::isnan(model.SuccessProbability(kNaN, 0.5)));
  EXPECT_TRUE(std::isnan(model.SuccessProbability(0.5, kNaN)));
  // Continuous: no jump across a centre or a bin edge.
  for (double x : {c(1), c(4), 0.5, 1.0 / 3.0}) {
    EXPECT_NEAR(model.SuccessProbability(x - 1e-9, 0.61), model.SuccessProbability(x + 1e-9, 0.61),
                1e-8);
    EXPECT_NEAR(model.SuccessProbability(0.61, x - 1e-9), model.SuccessProbability(0.61, x + 1e-9),
                1e-8);
  }
}

TEST(LinkModelTest, LinkProbabilityMatchesMonteCarlo) {
  const LinkModel model = BumpyModel();
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> normal(0.0, 1.0);
  struct Case {
    double target, mu, sigma;
    int samples;
  };
  std::vector<Case> cases = {{0.62, 0.41, 0.17, 1000000}, {0.15, 1.4, 0.6, 1000000}};
  for (double target : {0.0, 0.37, 0.81, 1.0}) {
    for (double mu : {-0.7, -0.02, 0.23, 0.5, 0.96, 1.3, 4.0}) {
      for (double sigma : {1e-4, 0.03, 0.2, 1.0, 30.0}) cases.push_back({target, mu, sigma, 10000});
    }
  }
  for (const Case& c : cases) {
    double sum = 0.0;
    double sum_squares = 0.0;
    for (int k = 0; k < c.samples; ++k) {
      const double s = std::clamp(c.mu + c.sigma * normal(rng), 0.0, 1.0);
      const double g = model.SuccessProbability(c.target, s);
      sum += g;
      sum_squares += g * g;
    }
    const double mean = sum / c.samples;
    const double variance = std::max(0.0, sum_squares / c.samples - mean * mean);
    const double standard_error = std::sqrt(variance / c.samples);
    const StatusOr<double> p = model.LinkProbability(c.target, c.mu, c.sigma * c.sigma);
    ASSERT_TRUE(p.ok()) << p.status().ToString();
    // An outcome of probability below ~10/N may be missing from the sample (then the sample
    // standard error misses it too); it moves the mean by at most its probability times the
    // range of g.
    const double rare = 10.0 / c.samples * (model.SuccessProbability(c.target, 1.0) -
                                            model.SuccessProbability(c.target, 0.0));
    EXPECT_NEAR(*p, mean, 4.0 * standard_error + rare + 1e-12)
        << "target " << c.target << " mu " << c.mu << " sigma " << c.sigma;
  }
}

TEST(LinkModelTest, LinkProbabilityEqualsFineQuadrature) {
  for (int bins : {10, 3, 2}) {
    const LinkModel model = BumpyModel(bins, 3 + bins);
    for (double target : {0.0, 0.29, 0.5, 0.77, 1.0}) {
      for (double mu : {-2.0, -0.4, 0.0, 0.05, 0.31, 0.5, 0.77, 1.0, 1.2, 3.0}) {
        for (double sigma : {1e-3, 0.01, 0.05, 0.3, 1.0, 5.0, 40.0, 60.0, 1e3, 1e6, 1e8}) {
          const StatusOr<double> p = model.LinkProbability(target, mu, sigma * sigma);
          ASSERT_TRUE(p.ok());
          EXPECT_NEAR(*p, QuadratureLinkProbability(model, target, mu, sigma), 1e-10)
              << "bins " << bins << " target " << target << " mu " << mu << " sigma " << sigma;
        }
      }
    }
  }
}

TEST(LinkModelTest, LinkProbabilityTendsToThePointValueAsSigmaVanishes) {
  const LinkModel model = BumpyModel();
  for (double target : {0.0, 0.44, 1.0}) {
    for (double mu : {-5.0, 0.0, 0.02, model.BinCentre(3), 0.4321, model.BinCentre(9), 0.99, 1.0,
                      8.0}) {
      const double point = model.SuccessProbability(target, std::clamp(mu, 0.0, 1.0));
      // At a kink of g the exact deviation is O(σ) (below), so only σ ≤ 1e-20 is compared here.
      for (double variance : {0.0, 1e-300, 1e-100, 1e-40}) {
        const StatusOr<double> p = model.LinkProbability(target, mu, variance);
        ASSERT_TRUE(p.ok());
        EXPECT_NEAR(*p, point, 1e-14) << "mu " << mu << " variance " << variance;
      }
      EXPECT_EQ(*model.LinkProbability(target, mu, 0.0), point);
      // The PDN variant: saliency only, no variance.
      const StatusOr<double> pdn = model.LinkProbabilityFromMean(target, mu);
      ASSERT_TRUE(pdn.ok());
      EXPECT_EQ(*pdn, point);
    }
  }
  // Away from the knots a linear piece gives g(μ) exactly; at a knot c with slopes β₋, β₊ on
  // either side, E[g] = g(c) + σ φ(0) (β₊ − β₋) while no other knot is within reach.
  const double target = 0.44;
  EXPECT_NEAR(*model.LinkProbability(target, 0.4321, 1e-8),
              model.SuccessProbability(target, 0.4321), 1e-14);
  const auto row = [&](int j) { return model.SuccessProbability(target, model.BinCentre(j)); };
  int kink = 1;  // the interior knot with the largest change of slope
  for (int j = 2; j < 9; ++j) {
    if (std::abs(row(j + 1) - 2 * row(j) + row(j - 1)) >
        std::abs(row(kink + 1) - 2 * row(kink) + row(kink - 1))) {
      kink = j;
    }
  }
  const double c = model.BinCentre(kink);
  const double g = row(kink);
  const double slope_left = (g - row(kink - 1)) / 0.1;
  const double slope_right = (row(kink + 1) - g) / 0.1;
  ASSERT_GT(std::abs(slope_right - slope_left), 0.5);  // a real kink
  for (double sigma : {1e-12, 1e-6, 1e-3}) {
    EXPECT_NEAR(*model.LinkProbability(target, c, sigma * sigma),
                g + sigma * (slope_right - slope_left) / std::sqrt(2 * M_PI), 1e-13)
        << "sigma " << sigma;
  }
}

TEST(LinkModelTest, LinkProbabilityHandlesHugeSigmaAndFarMeans) {
  const LinkModel model = BumpyModel();
  for (double target : {0.1, 0.6}) {
    const double g0 = model.SuccessProbability(target, 0.0);
    const double g1 = model.SuccessProbability(target, 1.0);
    // Mass splits evenly between the two ends.
    EXPECT_EQ(*model.LinkProbability(target, 0.3, kInf), 0.5 * (g0 + g1));
    EXPECT_NEAR(*model.LinkProbability(target, 0.3, 1e300), 0.5 * (g0 + g1), 1e-12);
    EXPECT_NEAR(*model.LinkProbability(target, 0.3, 1e40), 0.5 * (g0 + g1), 1e-12);
    // Means far outside [0, 1]: all the mass at one end.
    EXPECT_NEAR(*model.LinkProbability(target, -1e300, 1.0), g0, 1e-15);
    EXPECT_NEAR(*model.LinkProbability(target, 1e300, 1.0), g1, 1e-15);
    EXPECT_NEAR(*model.LinkProbability(target, -40.0, 1e-3), g0, 1e-15);
    EXPECT_NEAR(*model.LinkProbability(target, 1e308, 1e-300), g1, 1e-15);
    // μ/σ moderate with both huge: only the tails matter.
    EXPECT_NEAR(*model.LinkProbability(target, 1e150, 1e300),
                NormalLower(-1.0) * g0 + NormalUpper(-1.0) * g1, 1e-12);
    // In [0, 1] always.
    for (double sigma : {1e-200, 1e-30, 1e30, 1e200}) {
      for (double mu : {-1e200, -1.0, 0.5, 2.0, 1e200}) {
        const double p = *model.LinkProbability(target, mu, sigma * sigma);
        EXPECT_GE(p, std::min(g0, g1));
        EXPECT_LE(p, std::max(g0, g1));
      }
    }
  }
}

TEST(LinkModelTest, LinkProbabilityIsMonotoneInMeanAndTarget) {
  // g nondecreasing in s and clamp(S) stochastically increasing in μ: P_L nondecreasing in μ,
  // and in the target saliency since g is nondecreasing in it for every s.
  const LinkModel model = BumpyModel();
  for (double sigma : {0.0, 0.02, 0.3, 3.0}) {
    for (double target : {0.2, 0.7}) {
      double previous = -1.0;
      for (int k = 0; k <= 300; ++k) {
        const double p = *model.LinkProbability(target, -1.0 + k * 0.01, sigma * sigma);
        EXPECT_GE(p, previous - 1e-15);
        previous = p;
      }
    }
    for (double mu : {0.1, 0.6}) {
      double previous = -1.0;
      for (int k = 0; k <= 100; ++k) {
        const double p = *model.LinkProbability(k * 0.01, mu, sigma * sigma);
        EXPECT_GE(p, previous - 1e-15);
        previous = p;
      }
    }
  }
}

TEST(LinkModelTest, CensoredNormalExpectationEqualsFineQuadrature) {
  // Non-uniform knots outside [0, 1], values of both signs, slopes of both signs.
  const std::vector<double> knots = {-1.5, -0.2, 0.1, 0.15, 0.9, 2.4, 2.5};
  const std::vector<double> values = {3.0, -1.0, 0.5, 0.45, 2.0, -4.0, 1.0};
  const auto f = [&](double s) {
    s = std::clamp(s, knots.front(), knots.back());
    const size_t i = std::min<size_t>(
        std::upper_bound(knots.begin(), knots.end(), s) - knots.begin(), knots.size() - 1);
    const double t = (s - knots[i - 1]) / (knots[i] - knots[i - 1]);
    return (1 - t) * values[i - 1] + t * values[i];
  };
  for (double mu : {-9.0, -1.5, -0.3, 0.12, 1.0, 2.45, 7.0}) {
    for (double sigma : {0.0, 2e-3, 0.04, 0.5, 2.0, 20.0, 500.0, 1e5}) {
      const StatusOr<double> e = CensoredNormalExpectation(knots, values, mu, sigma);
      ASSERT_TRUE(e.ok()) << e.status().ToString();
      const double reference = sigma == 0.0 ? f(mu) : QuadratureExpectation(f, knots, mu, sigma);
      EXPECT_NEAR(*e, reference, 1e-10) << "mu " << mu << " sigma " << sigma;
    }
  }
  // One knot: a constant; infinite σ: the mean of the end values.
  EXPECT_EQ(*CensoredNormalExpectation({0.3}, {0.7}, 5.0, 2.0), 0.7);
  EXPECT_EQ(*CensoredNormalExpectation(knots, values, 0.2, kInf), 0.5 * (3.0 + 1.0));
  // A linear f with no clamping in reach is E[S] = μ exactly.
  EXPECT_NEAR(*CensoredNormalExpectation({-100.0, 100.0}, {-100.0, 100.0}, 0.37, 1.3), 0.37,
              1e-13);
}

TEST(LinkModelTest, CensoredNormalExpectationRefusesBadArgumentsNamingThem) {
  const auto message = [](const std::vector<double>& knots, const std::vector<double>& values,
                          double mean, double stddev) {
    return CensoredNormalExpectation(knots, values, mean, stddev).status().message();
  };
  EXPECT_NE(message({}, {}, 0.0, 1.0).find("knots must not be empty"), std::string::npos);
  EXPECT_NE(message({0.0, 1.0}, {1.0}, 0.0, 1.0).find("same size, got 2 and 1"), std::string::npos);
  EXPECT_NE(message({0.0, 1.0}, {0.0, 1.0}, kNaN, 1.0).find("mean must be finite, got nan"),
            std::string::npos);
  EXPECT_NE(message({0.0, 1.0}, {0.0, 1.0}, 0.0, -1.0).find("stddev must be >= 0"),
            std::string::npos);
  EXPECT_NE(message({0.0, 1.0}, {0.0, 1.0}, 0.0, kNaN).find("got nan"), std::string::npos);
  EXPECT_NE(message({0.0, 0.5, 0.5}, {0.0, 1.0, 2.0}, 0.0, 1.0).find("knots[2] = 0.5 <= knots[1]"),
            std::string::npos);
  EXPECT_NE(message({0.0, kInf}, {0.0, 1.0}, 0.0, 1.0).find("knots[1] must be finite"),
            std::string::npos);
  EXPECT_NE(message({0.0, 1.0}, {0.0, kNaN}, 0.0, 1.0).find("values[1] must be finite"),
            std::string::npos);
}

TEST(LinkModelTest, LearningDrivesTheTableTowardTheEmpiricalRates) {
  LinkModel model;
  const Eigen::MatrixXd prior = model.prior_table();
  // 500 attempts near (0.85, 0.85), 90% successful; 500 near (0.15, 0.15), 10% successful.
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(model.RecordAttempt(0.81 + 0.08 * (k % 7) / 7.0, 0.85, k % 10 != 0).ok());
    ASSERT_TRUE(model.RecordAttempt(0.15, 0.11 + 0.08 * (k % 5) / 5.0, k % 10 == 0).ok());
  }
  EXPECT_EQ(model.num_attempts(), 1000);
  EXPECT_EQ(model.num_successes(), 500);
  EXPECT_EQ(model.attempts()(8, 8), 500);
  EXPECT_EQ(model.successes()(8, 8), 450);
  EXPECT_EQ(model.attempts()(1, 1), 500);
  EXPECT_EQ(model.successes()(1, 1), 50);
  const double high = model.SuccessProbability(0.85, 0.85);
  const double low = model.SuccessProbability(0.15, 0.15);
  EXPECT_NEAR(high, 0.9, 0.01);
  // The monotone projection pools (0.15, 0.15) with its less tried neighbours above it, whose
  // prior (0.9 · 0.25² = 0.056) is below the data's 10 %.
  EXPECT_NEAR(low, 0.1, 0.02);
  // Moved from the prior toward the data.
  EXPECT_LT(std::abs(high - 0.9), std::abs(prior(8, 8) - 0.9));
  EXPECT_LT(std::abs(low - 0.1), std::abs(prior(1, 1) - 0.1));
  EXPECT_TRUE(IsMonotone(model.table()));
}

TEST(LinkModelTest, LearningRecoversAMonotoneModelFromItsOwnAttempts) {
  // True success probability a·b; its average over bin (i, j) is c_i c_j, the centres' product.
  LinkModel model;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<RegistrationAttempt> attempts;
  for (int k = 0; k < 200000; ++k) {
    const double a = uniform(rng);
    const double b = uniform(rng);
    attempts.push_back({a, b, uniform(rng) < a * b});
  }
  ASSERT_TRUE(model.RecordAttempts(attempts).ok());
  EXPECT_EQ(model.num_attempts(), 200000);
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const double truth = model.BinCentre(i) * model.BinCentre(j);
      const double n = model.attempts()(i, j);
      const double bound = 4.0 * std::sqrt(truth * (1 - truth) / n) + 5.0 / n + 1e-3;
      EXPECT_NEAR(model.table()(i, j), truth, bound) << i << ", " << j;
    }
  }
  EXPECT_TRUE(IsMonotone(model.table()));
}

TEST(LinkModelTest, TableStaysMonotoneAfterAdversarialData) {
  // Anti-monotone truth (1 − a·b), then random noise, one attempt at a time.
  LinkModel model;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int k = 0; k < 3000; ++k) {
    const double a = uniform(rng);
    const double b = uniform(rng);
    ASSERT_TRUE(model.RecordAttempt(a, b, uniform(rng) < 1.0 - a * b).ok());
    if (k % 250 == 0) {
      ASSERT_TRUE(IsMonotone(model.table())) << "after attempt " << k;
    }
  }
  ASSERT_TRUE(IsMonotone(model.table()));
  // The posterior mean itself is far from monotone, so the projection did work.
  EXPECT_FALSE(IsMonotone(model.PosteriorMean()));
  // Successes at the lowest saliency only, failures at the highest.
  for (int k = 0; k < 200; ++k) {
    ASSERT_TRUE(model.RecordAttempt(0.0, 0.0, true).ok());
    ASSERT_TRUE(model.RecordAttempt(1.0, 1.0, false).ok());
  }
  ASSERT_TRUE(IsMonotone(model.table()));
  EXPECT_GE(model.table().minCoeff(), 0.0);
  EXPECT_LE(model.table().maxCoeff(), 1.0);
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 200; ++j) {
      const double g = model.SuccessProbability(i / 200.0, j / 200.0);
      // Bilinear interpolation of a monotone table is monotone; allow rounding on flat parts.
      if (i > 0) {
        EXPECT_GE(g, model.SuccessProbability((i - 1) / 200.0, j / 200.0) - 1e-15);
      }
      if (j > 0) {
        EXPECT_GE(g, model.SuccessProbability(i / 200.0, (j - 1) / 200.0) - 1e-15);
      }
    }
  }
}

TEST(LinkModelTest, TableIsTheWeightedLeastSquaresMonotoneFit) {
  // 2 × 2 with posterior means high, low / low, high: the three lower cells pool to their
  // weighted mean, the top one keeps its value.
  LinkModelOptions options;
  options.bins = 2;
  options.prior_strength = 1.0;
  StatusOr<LinkModel> model = LinkModel::Create(options);
  ASSERT_TRUE(model.ok());
  std::vector<RegistrationAttempt> attempts;
  for (int k = 0; k < 10; ++k) {
    attempts.push_back({0.2, 0.2, true});
    attempts.push_back({0.2, 0.7, false});
    attempts.push_back({0.7, 0.2, false});
    attempts.push_back({0.7, 0.7, true});
  }
  ASSERT_TRUE(model->RecordAttempts(attempts).ok());
  const Eigen::MatrixXd m = model->PosteriorMean();
  const double pooled = (m(0, 0) + m(0, 1) + m(1, 0)) / 3.0;  // equal weights, 11 each
  EXPECT_NEAR(model->table()(0, 0), pooled, 1e-11);
  EXPECT_NEAR(model->table()(0, 1), pooled, 1e-11);
  EXPECT_NEAR(model->table()(1, 0), pooled, 1e-11);
  EXPECT_DOUBLE_EQ(model->table()(1, 1), m(1, 1));

  // Optimality on a bumpy 10 × 10: no monotone table between the fit and another monotone table
  // (the segment stays monotone) has a lower weighted squared error.
  const LinkModel bumpy = BumpyModel();
  ASSERT_FALSE(IsMonotone(bumpy.PosteriorMean()));
  const Eigen::MatrixXd& fit = bumpy.table();
  const double best = WeightedSquaredError(bumpy, fit);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::MatrixXd z(10, 10);  // random monotone table: running maxima of uniform noise
    for (int j = 0; j < 10; ++j) {
      for (int i = 0; i < 10; ++i) {
        z(i, j) = uniform(rng);
        if (i > 0) z(i, j) = std::max(z(i, j), z(i - 1, j));
        if (j > 0) z(i, j) = std::max(z(i, j), z(i, j - 1));
      }
    }
    for (double lambda : {1e-4, 1e-2, 0.3, 1.0}) {
      const Eigen::MatrixXd other = (1 - lambda) * fit + lambda * z;
      EXPECT_GE(WeightedSquaredError(bumpy, other), best - 1e-12) << "trial " << trial;
    }
  }
  // And it beats the simple monotone fixes of the posterior mean.
  Eigen::MatrixXd running_max = bumpy.PosteriorMean();
  for (int j = 0; j < 10; ++j) {
    for (int i = 0; i < 10; ++i) {
      if (i > 0) running_max(i, j) = std::max(running_max(i, j), running_max(i - 1, j));
      if (j > 0) running_max(i, j) = std::max(running_max(i, j), running_max(i, j - 1));
    }
  }
  EXPECT_LT(best, WeightedSquaredError(bumpy, running_max));

  // A monotone posterior mean is its own projection, exactly.
  LinkModel plain;
  ASSERT_TRUE(plain.RecordAttempt(0.95, 0.95, true).ok());
  ASSERT_TRUE(IsMonotone(plain.PosteriorMean()));
  EXPECT_EQ(plain.table(), plain.PosteriorMean());
}

TEST(LinkModelTest, SingleBinModelIsAConstant) {
  LinkModelOptions options;
  options.bins = 1;
  StatusOr<LinkModel> model = LinkModel::Create(options);
  ASSERT_TRUE(model.ok());
  EXPECT_DOUBLE_EQ(model->table()(0, 0), DefaultLinkPrior(0.5, 0.5));
  ASSERT_TRUE(model->RecordAttempt(0.3, 0.9, true).ok());
  const double g = model->table()(0, 0);
  // One attempt: the prior weight stays 5 (a tie), the prior in use is the fitted level's.
  EXPECT_EQ(model->prior_strength(), 5.0);
  EXPECT_DOUBLE_EQ(g, (1.0 + 5.0 * model->fitted_prior()(0, 0)) / 6.0);
  EXPECT_EQ(model->SuccessProbability(0.0, 1.0), g);
  EXPECT_EQ(*model->LinkProbability(0.2, 0.4, 0.3), g);
  EXPECT_EQ(*model->LinkProbability(0.2, 0.4, 0.0), g);
}

TEST(LinkModelTest, RecordAttemptRefusesBadSaliencyNamingTheField) {
  LinkModel model;
  Status status = model.RecordAttempt(kNaN, 0.5, true);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "target_saliency must be in [0, 1], got nan")) << status.message();
  status = model.RecordAttempt(0.5, 1.5, true);
  EXPECT_TRUE(Contains(status, "virtual_saliency must be in [0, 1], got 1.5")) << status.message();
  status = model.RecordAttempt(-0.01, 0.5, false);
  EXPECT_TRUE(Contains(status, "target_saliency")) << status.message();
  EXPECT_EQ(model.num_attempts(), 0);

  // A batch is all or nothing and names the attempt.
  status = model.RecordAttempts({{0.2, 0.3, true}, {0.4, 0.5, false}, {0.6, kInf, true}});
  EXPECT_TRUE(Contains(status, "attempts[2].virtual_saliency must be in [0, 1], got inf"))
      << status.message();
  EXPECT_EQ(model.num_attempts(), 0);
  EXPECT_EQ(model.table(), model.prior_table());
  // Both ends of [0, 1] are valid and land in the outer bins.
  ASSERT_TRUE(model.RecordAttempts({{0.0, 1.0, true}, {1.0, 0.0, false}}).ok());
  EXPECT_EQ(model.attempts()(0, 9), 1);
  EXPECT_EQ(model.attempts()(9, 0), 1);
}

TEST(LinkModelTest, LinkProbabilityRefusesBadArgumentsNamingThem) {
  const LinkModel model;
  EXPECT_TRUE(Contains(model.LinkProbability(kNaN, 0.5, 0.1).status(),
                       "target_saliency must be finite, got nan"));
  EXPECT_TRUE(Contains(model.LinkProbability(0.5, kNaN, 0.1).status(), "mean must be finite, got nan"));
  EXPECT_TRUE(Contains(model.LinkProbability(0.5, -kInf, 0.1).status(), "mean must be finite, got -inf"));
  EXPECT_TRUE(Contains(model.LinkProbability(0.5, 0.5, -0.25).status(),
                       "variance must be >= 0 (or +inf), got -0.25"));
  EXPECT_TRUE(Contains(model.LinkProbability(0.5, 0.5, kNaN).status(), "variance"));
  EXPECT_EQ(model.LinkProbability(0.5, 0.5, -1.0).status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(model.LinkProbabilityFromMean(0.5, kNaN).status(), "mean must be finite"));
  EXPECT_TRUE(Contains(model.LinkProbabilityFromMean(kInf, 0.5).status(), "target_saliency"));
  // A finite target outside [0, 1] is clamped, like SuccessProbability.
  EXPECT_EQ(*model.LinkProbability(1.2, 0.3, 0.01), *model.LinkProbability(1.0, 0.3, 0.01));
}

TEST(LinkModelTest, BadOptionsAreRefusedNamingTheField) {
  const auto message = [](const LinkModelOptions& options) {
    const StatusOr<LinkModel> model = LinkModel::Create(options);
    EXPECT_FALSE(model.ok());
    EXPECT_EQ(model.status().code(), StatusCode::kInvalidArgument);
    return model.status().message();
  };
  LinkModelOptions options;
  EXPECT_TRUE(options.Validate().ok());
  options.bins = 0;
  EXPECT_NE(message(options).find("LinkModelOptions.bins must be in [1, 1000], got 0"),
            std::string::npos);
  options.bins = 1001;
  EXPECT_NE(message(options).find("got 1001"), std::string::npos);
  options = LinkModelOptions();
  options.prior_strength = 0.0;
  EXPECT_NE(message(options).find("LinkModelOptions.prior_strength must be in (0, 1e+09], got 0"),
            std::string::npos);
  options.prior_strength = kNaN;
  EXPECT_NE(message(options).find("LinkModelOptions.prior_strength"), std::string::npos);
  options = LinkModelOptions();
  options.prior_table = Eigen::MatrixXd::Constant(3, 4, 0.5);
  EXPECT_NE(message(options).find("LinkModelOptions.prior_table must be empty or 10 x 10 (bins x "
                                  "bins), got 3 x 4"),
            std::string::npos);
  options.prior_table = Eigen::MatrixXd::Constant(10, 10, 0.5);
  options.prior_table(2, 3) = 1.5;
  EXPECT_NE(message(options).find("LinkModelOptions.prior_table(2, 3) must be in [0, 1], got 1.5"),
            std::string::npos);
  options.prior_table(2, 3) = kNaN;
  EXPECT_NE(message(options).find("prior_table(2, 3) must be in [0, 1], got nan"),
            std::string::npos);
  options.prior_table(2, 3) = 0.4;  // below (1, 3) = 0.5: decreasing in target saliency
  EXPECT_NE(message(options).find("prior_table(2, 3) = 0.4 is below prior_table(1, 3) = 0.5"),
            std::string::npos);
  options.prior_table = Eigen::MatrixXd::Constant(10, 10, 0.5);
  options.prior_table.col(9).setConstant(0.45);  // decreasing in virtual saliency
  EXPECT_NE(message(options).find("prior_table(0, 9) = 0.45 is below prior_table(0, 8) = 0.5"),
            std::string::npos);
  EXPECT_NE(message(options).find("virtual saliency"), std::string::npos);

  EXPECT_TRUE(Contains(SampleLinkPrior(0).status(), "bins must be in [1, 1000], got 0"));
  EXPECT_TRUE(Contains(SampleLinkPrior(5, nullptr).status(), "prior must be a callable"));
}

}  // namespace
}  // namespace oasis
