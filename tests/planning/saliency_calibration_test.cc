#include "oasis/planning/saliency_calibration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace oasis {
namespace {

TEST(SaliencyCalibrationTest, IsTheGpsPredictionWithoutKeyframes) {
  const SaliencyCalibration calibration;
  for (double mu : {-0.4, 0.0, 0.03, 0.5, 0.97, 1.0, 1.3}) {
    const SaliencyPrediction out = calibration.Calibrate({mu, 0.02}, 0.2);
    EXPECT_NEAR(out.mean, mu, 1e-12) << mu;
    EXPECT_EQ(out.variance, 0.02) << mu;
  }
  EXPECT_TRUE(std::isnan(calibration.Calibrate({std::nan(""), 0.1}, 0.0).mean));
  EXPECT_EQ(calibration.observations(), 0);
}

// A GP that predicts salient ground at 70 % of its saliency, and background right, with the
// image's noise beyond its variance: the map learns the means the images had and the spread
// beyond the GP's variance, and stays nondecreasing and continuous.
TEST(SaliencyCalibrationTest, LearnsTheMeasuredMeanAndTheSpreadBeyondTheGp) {
  SaliencyCalibration calibration;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.05);
  const double gp_variance = 0.001;  // the GP claims σ 0.03; the images scatter with σ 0.05
  for (int k = 0; k < 20000; ++k) {
    const double truth = uniform(rng);
    const double predicted = 0.7 * truth;
    const double measured = std::clamp(truth + noise(rng), 0.0, 1.0);
    ASSERT_TRUE(calibration.Record({predicted, gp_variance}, 0.1, measured).ok());
  }
  for (double mu : {0.15, 0.35, 0.55}) {
    const SaliencyPrediction out = calibration.Calibrate({mu, gp_variance}, 0.1);
    EXPECT_NEAR(out.mean, mu / 0.7, 0.02) << mu;
    // Within a bin of width 0.1 in μ the truth spans 0.1/0.7: uniform spread (0.1/0.7)²/12, plus
    // the noise 0.05², less the GP's 0.001.
    const double expected_excess = 0.0025 + (0.1 / 0.7) * (0.1 / 0.7) / 12.0 - gp_variance;
    EXPECT_NEAR(out.variance - gp_variance, expected_excess, 0.0006) << mu;
  }
  double previous = calibration.Calibrate({-0.2, 0.0}, 0.1).mean;
  for (int k = 1; k <= 1000; ++k) {
    const double mean = calibration.Calibrate({-0.2 + 1.4 * k / 1000.0, 0.0}, 0.1).mean;
    EXPECT_GE(mean, previous - 1e-15);
    EXPECT_LT(mean - previous, 0.02) << "a jump at step " << k;
    previous = mean;
  }
  // Beyond the outer knots the offset of the outermost one is kept.
  const SaliencyPrediction low = calibration.Calibrate({-0.3, 0.0}, 0.1);
  const double first_offset = calibration.means()[0] - calibration.knots()[0];
  EXPECT_NEAR(low.mean, -0.3 + first_offset, 1e-12);
  EXPECT_EQ(calibration.observations(), 20000);
}

// Means that fall as the prediction rises are pooled flat, so P_L stays nondecreasing in μ.
TEST(SaliencyCalibrationTest, PoolsViolatorsIntoANondecreasingMean) {
  SaliencyCalibration calibration;
  for (int k = 0; k < 400; ++k) {
    ASSERT_TRUE(calibration.Record({0.25, 0.0}, 0.0, 0.6).ok());
    ASSERT_TRUE(calibration.Record({0.65, 0.0}, 0.0, 0.2).ok());
  }
  const double low = calibration.Calibrate({0.25, 0.0}, 0.0).mean;
  const double high = calibration.Calibrate({0.65, 0.0}, 0.0).mean;
  EXPECT_NEAR(low, high, 1e-12);
  EXPECT_NEAR(low, 0.4, 0.01);
  for (size_t k = 1; k < calibration.means().size(); ++k) {
    EXPECT_GE(calibration.means()[k], calibration.means()[k - 1]);
  }
}

// Keyframes where the GP knew nothing do not move the map of ground it knew.
TEST(SaliencyCalibrationTest, CalibratesEachContextApart) {
  SaliencyCalibration calibration;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(calibration.Record({0.05, 0.09}, 0.95, 0.8).ok());  // unknown: salient after all
    ASSERT_TRUE(calibration.Record({0.05, 0.001}, 0.01, 0.05).ok());  // known: as predicted
  }
  EXPECT_EQ(calibration.ContextOf(0.95), 2);
  EXPECT_EQ(calibration.ContextOf(std::nan("")), 2);
  EXPECT_EQ(calibration.observations(0), 1000);
  EXPECT_EQ(calibration.observations(2), 1000);
  EXPECT_NEAR(calibration.Calibrate({0.05, 0.09}, 0.95).mean, 0.8, 0.01);
  EXPECT_NEAR(calibration.Calibrate({0.05, 0.001}, 0.01).mean, 0.05, 1e-3);
  EXPECT_NEAR(calibration.Calibrate({0.05, 0.03}, 0.5).mean, 0.05, 1e-12);  // nothing recorded
}

TEST(SaliencyCalibrationTest, RefusesBadInputByNameAndRecordsNothing) {
  SaliencyCalibration calibration;
  Status status = calibration.Record({0.3, 0.01}, 0.1, 1.5);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("measured saliency must be in [0, 1], got 1.5"), std::string::npos);
  status = calibration.Record({std::nan(""), 0.01}, 0.1, 0.5);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("predicted mean must be finite"), std::string::npos);
  status = calibration.Record({0.3, -1.0}, 0.1, 0.5);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("predicted variance must be >= 0, got -1"), std::string::npos);
  EXPECT_EQ(calibration.observations(), 0);
  SaliencyCalibrationOptions options;
  options.prior_strength = -2.0;
  auto created = SaliencyCalibration::Create(options);
  ASSERT_FALSE(created.ok());
  EXPECT_NE(created.status().message().find("SaliencyCalibrationOptions.prior_strength must be in (0"),
            std::string::npos);
  options = SaliencyCalibrationOptions();
  options.contexts = 0;
  created = SaliencyCalibration::Create(options);
  ASSERT_FALSE(created.ok());
  EXPECT_NE(created.status().message().find("SaliencyCalibrationOptions.contexts"), std::string::npos);
}

}  // namespace
}  // namespace oasis
