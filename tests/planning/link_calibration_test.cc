#include "oasis/planning/link_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace oasis {
namespace {

TEST(LinkCalibrationTest, IsTheIdentityWithoutOutcomes) {
  const LinkCalibration calibration;
  for (double p : {0.0, 0.03, 0.25, 0.5, 0.77, 1.0}) EXPECT_NEAR(calibration.Calibrate(p), p, 1e-12);
  EXPECT_EQ(calibration.Calibrate(-1.0), 0.0);
  EXPECT_EQ(calibration.Calibrate(2.0), 1.0);
  EXPECT_TRUE(std::isnan(calibration.Calibrate(std::nan(""))));
}

// Predictions that come true at a third of their stated probability: the map learns the factor
// where the outcomes are, stays monotone, and keeps c(0) = 0 and c(1) = 1.
TEST(LinkCalibrationTest, LearnsTheObservedFrequencyAndStaysMonotone) {
  LinkCalibration calibration;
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
  LinkCalibration calibration;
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

}  // namespace
}  // namespace oasis
