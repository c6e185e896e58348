// The prior strength chosen by the beta-binomial evidence of the outcomes.
#include "oasis/planning/prior_strength.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "oasis/planning/link_calibration.h"
#include "oasis/planning/link_model.h"

namespace oasis {
namespace {

// The probability of one sequence of outcomes (the successes first) under Beta(w m, w (1 − m)):
// the product of the predictive probabilities (a + k)/(a + b + t) after t outcomes, k successes.
// Every order has the same probability, which is B(s + a, n − s + b)/B(a, b).
double SequentialLogEvidence(int successes, int attempts, double mean, double strength) {
  const double a = strength * mean, b = strength * (1.0 - mean);
  double log_probability = 0.0;
  for (int t = 0; t < attempts; ++t) {
    const int k = std::min(t, successes);  // successes so far
    const double success = (a + k) / (a + b + t);
    log_probability += std::log(t < successes ? success : 1.0 - success);
  }
  return log_probability;
}

TEST(PriorStrengthTest, EvidenceIsTheProbabilityOfTheOutcomesSequentially) {
  for (const double mean : {0.02, 0.3, 0.5, 0.85}) {
    for (const double strength : {0.25, 1.0, 7.0, 64.0}) {
      for (const auto& [successes, attempts] : std::vector<std::pair<int, int>>{{0, 1}, {1, 1}, {3, 10}, {40, 45}, {0, 30}}) {
        const BinOutcomes bin{attempts, successes, mean};
        EXPECT_NEAR(BetaBinomialLogEvidence(bin, strength),
                    SequentialLogEvidence(successes, attempts, mean, strength), 1e-10)
            << successes << "/" << attempts << " at m " << mean << ", w " << strength;
      }
    }
  }
  EXPECT_EQ(BetaBinomialLogEvidence(BinOutcomes{0, 0, 0.4}, 3.0), 0.0);
}

// Outcomes at the prior means, bin for bin, say the prior is right (the strongest candidate);
// outcomes far from them say it is not (a weak one).
TEST(PriorStrengthTest, AgreeingOutcomesHoldThePriorAndContradictingOnesLetItGo) {
  std::vector<BinOutcomes> agreeing, contradicting;
  for (const double mean : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    agreeing.push_back({200, static_cast<int>(std::lround(200 * mean)), mean});
    contradicting.push_back({200, static_cast<int>(std::lround(200 * (1.0 - mean) * 0.9)), mean});
  }
  const std::vector<double>& candidates = DefaultPriorStrengthCandidates();
  EXPECT_EQ(MostLikelyPriorStrength(agreeing, candidates, 5.0), candidates.back());
  EXPECT_LE(MostLikelyPriorStrength(contradicting, candidates, 5.0), 1.0);
}

// One attempt per bin has the evidence of its prior mean whatever the strength: no candidate
// beats the fallback, which is kept (also with no candidates).
TEST(PriorStrengthTest, TiesKeepTheFallback) {
  const std::vector<BinOutcomes> single = {{1, 1, 0.2}, {1, 0, 0.6}, {0, 0, 0.9}};
  EXPECT_EQ(MostLikelyPriorStrength(single, DefaultPriorStrengthCandidates(), 5.0), 5.0);
  EXPECT_EQ(MostLikelyPriorStrength({{50, 10, 0.5}}, {}, 3.0), 3.0);
}

// The link model's prior table (0.9 · min(a, b)², 0.27 at (0.55, 0.55)) contradicted by attempts
// that succeed 90 % of the time: the fitted model gives way, a fixed strength holds back. (The
// prior's level is held, so that only its strength can give way: prior_level_test.cc fits both.)
TEST(PriorStrengthTest, TheLinkModelGivesWayToAttemptsThatContradictItsPrior) {
  LinkModelOptions fitted_options;
  fitted_options.fit_prior_level = false;
  StatusOr<LinkModel> fitted_or = LinkModel::Create(fitted_options);
  ASSERT_TRUE(fitted_or.ok());
  LinkModel& fitted = *fitted_or;
  LinkModelOptions fixed_options = fitted_options;
  fixed_options.fit_prior_strength = false;
  StatusOr<LinkModel> fixed = LinkModel::Create(fixed_options);
  ASSERT_TRUE(fixed.ok());
  ASSERT_TRUE(fitted.options().fit_prior_strength);
  for (int k = 0; k < 20; ++k) {
    const bool success = k % 10 != 0;
    ASSERT_TRUE(fitted.RecordAttempt(0.55, 0.55, success).ok());
    ASSERT_TRUE(fixed->RecordAttempt(0.55, 0.55, success).ok());
  }
  EXPECT_EQ(fixed->prior_strength(), 5.0);
  EXPECT_LT(fitted.prior_strength(), 5.0);
  // The posterior mean uses the strength in use, exactly.
  const double w = fitted.prior_strength();
  const double p = fitted.prior_table()(5, 5);
  EXPECT_NEAR(fitted.PosteriorMean()(5, 5), (18 + w * p) / (20 + w), 1e-15);
  EXPECT_GT(fitted.SuccessProbability(0.55, 0.55), fixed->SuccessProbability(0.55, 0.55) + 0.05);
  EXPECT_LT(std::abs(fitted.SuccessProbability(0.55, 0.55) - 0.9),
            std::abs(fixed->SuccessProbability(0.55, 0.55) - 0.9));
}

// The calibration keeps its fixed w by default; fitted, predictions that come true at half their
// stated probability choose a weak prior at the identity.
TEST(PriorStrengthTest, TheCalibrationFitsItsStrengthOnlyWhenAsked) {
  LinkCalibrationOptions options;
  options.form = LinkCalibrationOptions::Form::kBinned;  // the form with a prior strength
  options.prior_strength = 10.0;
  StatusOr<LinkCalibration> fixed_or = LinkCalibration::Create(options);
  ASSERT_TRUE(fixed_or.ok());
  LinkCalibration& fixed = *fixed_or;
  options.fit_prior_strength = true;
  StatusOr<LinkCalibration> fitted = LinkCalibration::Create(options);
  ASSERT_TRUE(fitted.ok());
  for (int k = 0; k < 400; ++k) {
    const double predicted = 0.3 + 0.4 * (k % 5) / 4.0;  // 0.3 … 0.7
    // The r-th outcome of each prediction succeeds at the frequency predicted / 2, evenly spread.
    const double r = k / 5, frequency = predicted / 2.0;
    const bool success = std::floor((r + 1) * frequency) > std::floor(r * frequency);
    ASSERT_TRUE(fixed.Record(predicted, success).ok());
    ASSERT_TRUE(fitted->Record(predicted, success).ok());
  }
  EXPECT_EQ(fixed.prior_strength(), 10.0);
  EXPECT_LT(fitted->prior_strength(), 10.0);
  EXPECT_LT(std::abs(fitted->Calibrate(0.5) - 0.25), std::abs(fixed.Calibrate(0.5) - 0.25));
}

}  // namespace
}  // namespace oasis
