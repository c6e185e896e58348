// The prior's fitted level: identity without outcomes, the maximizer of the penalized likelihood
// (its gradient, by central differences, vanishes there), the transform it recovers from many
// outcomes, and the link model whose populated salient bins stop being held down by empty ones.
#include "oasis/planning/prior_level.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "oasis/planning/link_model.h"

namespace oasis {
namespace {

TEST(PriorLevelTest, WithoutOutcomesThePriorIsKept) {
  const PriorLevel level = FitPriorLevel({{0, 0, 0.3}, {0, 0, 0.7}}, 1.0, PriorLevel{0.4, 2.0});
  EXPECT_NEAR(level.level, 0.0, 1e-9);
  EXPECT_NEAR(level.slope, 1.0, 1e-9);
  for (double p : {0.01, 0.2, 0.5, 0.93}) EXPECT_NEAR(PriorLevel{}.Apply(p), p, 1e-15);
  const PriorLevel raised{1.5, 0.7};
  EXPECT_EQ(raised.Apply(0.0), 0.0);  // certain priors stay certain
  EXPECT_EQ(raised.Apply(1.0), 1.0);
  EXPECT_GT(raised.Apply(0.3), 0.3);
}

TEST(PriorLevelTest, TheFitMaximizesThePenalizedLikelihood) {
  const std::vector<BinOutcomes> bins = {{40, 2, 0.03}, {25, 9, 0.2}, {12, 10, 0.5}, {6, 6, 0.8}};
  const double penalty = 1.0;
  const PriorLevel fitted = FitPriorLevel(bins, penalty);
  const double h = 1e-5;
  const auto at = [&](double a, double b) { return PriorLevelLogLikelihood(bins, PriorLevel{a, b}, penalty); };
  const double d_level = (at(fitted.level + h, fitted.slope) - at(fitted.level - h, fitted.slope)) / (2 * h);
  const double d_slope = (at(fitted.level, fitted.slope + h) - at(fitted.level, fitted.slope - h)) / (2 * h);
  EXPECT_NEAR(d_level, 0.0, 1e-5);
  EXPECT_NEAR(d_slope, 0.0, 1e-5);
  const double best = at(fitted.level, fitted.slope);
  for (double da : {-0.1, 0.1}) {
    for (double db : {-0.1, 0.1}) EXPECT_LT(at(fitted.level + da, fitted.slope + db), best);
  }
  EXPECT_GT(fitted.level, 0.0);  // the outcomes beat the prior at every bin: it rises
  // Warm-started anywhere, the same maximum (it is concave).
  const PriorLevel again = FitPriorLevel(bins, penalty, PriorLevel{-3.0, 4.0});
  EXPECT_NEAR(again.level, fitted.level, 1e-8);
  EXPECT_NEAR(again.slope, fitted.slope, 1e-8);
}

TEST(PriorLevelTest, ManyOutcomesRecoverTheTransform) {
  const PriorLevel truth{1.2, 1.6};
  std::mt19937 rng(11);
  std::vector<BinOutcomes> bins;
  for (double p : {0.01, 0.05, 0.1, 0.2, 0.35, 0.5, 0.7, 0.9}) {
    std::binomial_distribution<int> draw(4000, truth.Apply(p));
    bins.push_back({4000, draw(rng), p});
  }
  const PriorLevel fitted = FitPriorLevel(bins, 1.0);
  EXPECT_NEAR(fitted.level, truth.level, 0.05);
  EXPECT_NEAR(fitted.slope, truth.slope, 0.05);
}

TEST(PriorLevelTest, TheSlopeStaysPositive) {
  // Outcomes that fall as the prior rises: the best increasing transform is as flat as allowed.
  const PriorLevel fitted = FitPriorLevel({{200, 150, 0.05}, {200, 20, 0.9}}, 1e-3);
  EXPECT_GE(fitted.slope, kMinPriorSlope);
  EXPECT_LT(fitted.slope, 0.2);
}

// Attempts that succeed 85 % of the time in one salient bin, whose higher neighbours hold the low
// default prior (0.9 min(a, b)²): held at their prior, those neighbours pull the bin down through
// the monotone projection; with the prior's level fitted, they rise with it instead.
TEST(PriorLevelTest, EmptySalientBinsFollowTheFilledOnes) {
  LinkModelOptions held;
  held.fit_prior_level = false;
  StatusOr<LinkModel> fixed = LinkModel::Create(held);
  ASSERT_TRUE(fixed.ok());
  LinkModel fitted;
  ASSERT_TRUE(fitted.options().fit_prior_level);
  for (int k = 0; k < 60; ++k) {
    const bool success = k % 20 >= 3;  // 85 %
    ASSERT_TRUE(fixed->RecordAttempt(0.75, 0.75, success).ok());
    ASSERT_TRUE(fitted.RecordAttempt(0.75, 0.75, success).ok());
    // And the featureless attempts that fail, as they do.
    ASSERT_TRUE(fixed->RecordAttempt(0.15, 0.15, false).ok());
    ASSERT_TRUE(fitted.RecordAttempt(0.15, 0.15, false).ok());
  }
  const double observed = 0.85;
  EXPECT_LT(std::abs(fitted.SuccessProbability(0.75, 0.75) - observed),
            std::abs(fixed->SuccessProbability(0.75, 0.75) - observed));
  EXPECT_GT(fitted.SuccessProbability(0.75, 0.95), fixed->SuccessProbability(0.75, 0.95));
  EXPECT_GT(fitted.prior_level().level, 0.0);
  // The fitted prior is the transform of the configured one, and still monotone.
  for (int i = 0; i < fitted.bins(); ++i) {
    for (int j = 0; j < fitted.bins(); ++j) {
      EXPECT_NEAR(fitted.fitted_prior()(i, j), fitted.prior_level().Apply(fitted.prior_table()(i, j)), 1e-15);
      if (j > 0) {
        EXPECT_GE(fitted.fitted_prior()(i, j), fitted.fitted_prior()(i, j - 1));
      }
    }
  }
}

}  // namespace
}  // namespace oasis
