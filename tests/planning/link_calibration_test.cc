#include "oasis/planning/link_calibration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace oasis {
namespace {

TEST(LinkCalibrationTest, IsTheIdentityWithoutOutcomes) {
  const LinkCalibration calibration;
  for (double p : {0.0, 0.03, 0.25, 0.5, 0.77, 1.0}) EXPECT_NEAR(calibration.Calibrate(p), p, 1e-12);
  EXPECT_EQ(calibration.Calibrate(-1.0), 0.0);
  EXPECT_EQ(calibration.Calibrate(2.0), 1.0);
  EXPECT_TRUE(std::isnan(calibration.Calibrate(std::nan(""))));
}

// Binned: predictions that come true at a third of their stated probability: the map learns the
// factor where the outcomes are, stays monotone, and keeps c(0) = 0 and c(1) = 1.
LinkCalibration Binned() {
  LinkCalibrationOptions options;
  options.form = LinkCalibrationOptions::Form::kBinned;
  return *LinkCalibration::Create(options);
}

TEST(LinkCalibrationTest, LearnsTheObservedFrequencyAndStaysMonotone) {
  LinkCalibration calibration = Binned();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double predicted = uniform(rng);
    ASSERT_TRUE(calibration.Record(predicted, uniform(rng) < predicted / 3.0).ok());
  }
  for (double p : {0.15, 0.45, 0.75}) EXPECT_NEAR(calibration.Calibrate(p), p / 3.0, 0.02) << p;
  double previous = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double c = calibration.Calibrate(k / 1000.0);
    EXPECT_GE(c, previous - 1e-15);
    previous = c;
  }
  EXPECT_EQ(calibration.Calibrate(0.0), 0.0);
  EXPECT_EQ(calibration.Calibrate(1.0), 1.0);
  EXPECT_EQ(calibration.outcomes().predictions(), 20000);
}

// A frequency that falls with the prediction (impossible for a monotone map) is pooled flat.
TEST(LinkCalibrationTest, PoolsViolatorsIntoAMonotoneMap) {
  LinkCalibration calibration = Binned();
  for (int k = 0; k < 500; ++k) {
    ASSERT_TRUE(calibration.Record(0.25, k % 10 < 6).ok());  // 60 %
    ASSERT_TRUE(calibration.Record(0.65, k % 10 < 2).ok());  // 20 %
  }
  const double low = calibration.Calibrate(0.25), high = calibration.Calibrate(0.65);
  EXPECT_NEAR(low, high, 1e-12);
  EXPECT_NEAR(low, 0.4, 0.02);
  for (size_t k = 1; k < calibration.values().size(); ++k) {
    EXPECT_GE(calibration.values()[k], calibration.values()[k - 1]);
  }
}

TEST(LinkCalibrationTest, RefusesBadInputByName) {
  LinkCalibration calibration;
  const Status status = calibration.Record(1.5, true);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("predicted probability must be in [0, 1], got 1.5"), std::string::npos);
  EXPECT_EQ(calibration.outcomes().predictions(), 0);
  LinkCalibrationOptions options;
  options.prior_strength = 0.0;
  auto created = LinkCalibration::Create(options);
  ASSERT_FALSE(created.ok());
  EXPECT_NE(created.status().message().find("LinkCalibrationOptions.prior_strength"), std::string::npos);
  options = LinkCalibrationOptions();
  options.bins = 0;
  EXPECT_FALSE(LinkCalibration::Create(options).ok());
}

// Predictions that come true as stated where the GP knows the saliency, and far more often where
// it knows nothing (σ(1.5 + 1.2 logit p)): each context learns its own map, and neither spoils the
// other's.
TEST(LinkCalibrationTest, CalibratesEachContextApart) {
  LinkCalibration calibration;
  ASSERT_EQ(calibration.options().form, LinkCalibrationOptions::Form::kBinned);
  const PriorLevel truth{1.5, 1.2};
  ASSERT_EQ(calibration.options().contexts, 3);
  EXPECT_EQ(calibration.ContextOf(0.0), 0);
  EXPECT_EQ(calibration.ContextOf(0.5), 1);
  EXPECT_EQ(calibration.ContextOf(1.0), 2);
  EXPECT_EQ(calibration.ContextOf(std::nan("")), 2);  // unknown: as if nothing were known
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const double known = uniform(rng), unknown = 0.3 * uniform(rng);
    ASSERT_TRUE(calibration.Record(known, uniform(rng) < known, 0.05).ok());
    ASSERT_TRUE(calibration.Record(unknown, uniform(rng) < truth.Apply(unknown), 0.95).ok());
  }
  for (double p : {0.15, 0.45, 0.75}) EXPECT_NEAR(calibration.Calibrate(p, 0.05), p, 0.02) << p;
  for (double p : {0.05, 0.15, 0.25}) {
    EXPECT_NEAR(calibration.Calibrate(p, 0.95), truth.Apply(p), 0.03) << p;
  }
  for (double p : {0.15, 0.45}) EXPECT_NEAR(calibration.Calibrate(p, 0.5), p, 1e-12);  // no outcomes
  EXPECT_EQ(calibration.outcomes(0).predictions(), 20000);
  EXPECT_EQ(calibration.outcomes(1).predictions(), 0);
  EXPECT_EQ(calibration.predictions(), 40000);
  LinkCalibrationOptions options;
  options.contexts = 0;
  const StatusOr<LinkCalibration> refused = LinkCalibration::Create(options);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("LinkCalibrationOptions.contexts must be in [1, 100], got 0"),
            std::string::npos)
      << refused.status().message();
}

LinkCalibration OfForm(LinkCalibrationOptions::Form form) {
  LinkCalibrationOptions options;
  options.form = form;
  return *LinkCalibration::Create(options);
}

// Logit-linear: a map too flat is steepened from a few hundred outcomes (closer than a binned map,
// whose bins each hold a few dozen of them beside w at the identity), stays increasing, keeps
// c(0) = 0 and c(1) = 1, and is the identity without outcomes.
TEST(LinkCalibrationTest, LogitLinearLearnsFromFewOutcomes) {
  LinkCalibration calibration = OfForm(LinkCalibrationOptions::Form::kLogitLinear);
  for (double p : {0.03, 0.4, 0.9}) EXPECT_NEAR(calibration.Calibrate(p), p, 1e-12);
  const PriorLevel truth{0.8, 1.8};
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  LinkCalibration binned = Binned();
  for (int k = 0; k < 300; ++k) {
    const double predicted = 0.05 + 0.9 * uniform(rng);
    const bool success = uniform(rng) < truth.Apply(predicted);
    ASSERT_TRUE(calibration.Record(predicted, success).ok());
    ASSERT_TRUE(binned.Record(predicted, success).ok());
  }
  double logit_error = 0.0, binned_error = 0.0;
  for (double p : {0.15, 0.3, 0.5, 0.7}) {
    logit_error = std::max(logit_error, std::abs(calibration.Calibrate(p) - truth.Apply(p)));
    binned_error = std::max(binned_error, std::abs(binned.Calibrate(p) - truth.Apply(p)));
  }
  EXPECT_LT(logit_error, 0.06);
  EXPECT_LT(logit_error, binned_error);
  double previous = 0.0;
  for (int k = 0; k <= 1000; ++k) {
    const double c = calibration.Calibrate(k / 1000.0);
    EXPECT_GE(c, previous);
    previous = c;
  }
  EXPECT_EQ(calibration.Calibrate(0.0), 0.0);
  EXPECT_EQ(calibration.Calibrate(1.0), 1.0);
  LinkCalibrationOptions options;
  options.logit_penalty = -1.0;
  const StatusOr<LinkCalibration> refused = LinkCalibration::Create(options);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("logit_penalty"), std::string::npos);
}

TEST(ProbabilityBinsTest, TalliesPerBin) {
  auto bins = ProbabilityBins::Create(4);
  ASSERT_TRUE(bins.ok());
  ASSERT_TRUE(bins->Add(0.1, true).ok());
  ASSERT_TRUE(bins->Add(0.2, false).ok());
  ASSERT_TRUE(bins->Add(1.0, true).ok());  // the last bin is closed
  EXPECT_EQ(bins->bins()[0].predictions, 2);
  EXPECT_NEAR(bins->bins()[0].mean_predicted(), 0.15, 1e-15);
  EXPECT_NEAR(bins->bins()[0].observed(), 0.5, 1e-15);
  EXPECT_EQ(bins->bins()[3].successes, 1);
  EXPECT_TRUE(std::isnan(bins->bins()[1].observed()));
  EXPECT_EQ(bins->predictions(), 3);
  EXPECT_FALSE(ProbabilityBins::Create(0).ok());
  ProbabilityBins::Bin pooled = bins->bins()[0];
  pooled += bins->bins()[0];
  EXPECT_EQ(pooled.predictions, 4);
  EXPECT_EQ(pooled.successes, 2);
  EXPECT_NEAR(pooled.mean_predicted(), 0.15, 1e-15);
}

// The reference: Σ C(n, k) p^k (1 − p)^(n−k) over the k with |k/n − p| ≤ tolerance, C(n, k)
// from Pascal's triangle.
double BinomialWithin(int n, double p, double tolerance) {
  std::vector<double> row{1.0};
  for (int m = 1; m <= n; ++m) {
    std::vector<double> next(m + 1, 1.0);
    for (int k = 1; k < m; ++k) next[k] = row[k - 1] + row[k];
    row = next;
  }
  double sum = 0.0;
  for (int k = 0; k <= n; ++k) {
    if (std::abs(static_cast<double>(k) / n - p) <= tolerance + 1e-12) {
      sum += row[k] * std::pow(p, k) * std::pow(1.0 - p, n - k);
    }
  }
  return sum;
}

ProbabilityBins::Bin BinOf(int n, double predicted) {
  ProbabilityBins bins;
  for (int k = 0; k < n; ++k) EXPECT_TRUE(bins.Add(predicted, k % 2 == 0).ok());
  return bins.bins()[std::min(static_cast<int>(predicted * 10), 9)];
}

// How likely calibrated predictions meet a reliability bound: the exact binomial sum per bin,
// multiplied over the bins that have enough attempts.
TEST(CalibratedChanceWithinTest, IsTheProductOfTheBinsExactBinomialSums) {
  const ProbabilityBins::Bin twenty_at_half = BinOf(20, 0.5);
  EXPECT_NEAR(CalibratedChanceWithin({twenty_at_half}, 20, 0.10), 772616.0 / 1048576.0, 1e-12);
  const ProbabilityBins::Bin thirty_seven = BinOf(37, 0.3), few = BinOf(12, 0.75), none;
  const double expected = BinomialWithin(20, twenty_at_half.mean_predicted(), 0.10) *
                          BinomialWithin(37, thirty_seven.mean_predicted(), 0.10);
  EXPECT_NEAR(CalibratedChanceWithin({twenty_at_half, few, thirty_seven, none}, 20, 0.10), expected, 1e-12);
  // With the few counted as well, their factor joins the product.
  EXPECT_NEAR(CalibratedChanceWithin({twenty_at_half, few, thirty_seven}, 10, 0.10),
              expected * BinomialWithin(12, few.mean_predicted(), 0.10), 1e-12);
  EXPECT_EQ(CalibratedChanceWithin({few}, 20, 0.10), 1.0);
  // Larger bins are held to the bound more surely.
  EXPECT_GT(CalibratedChanceWithin({BinOf(400, 0.5)}, 20, 0.10), 0.9999);
}

}  // namespace
}  // namespace oasis
