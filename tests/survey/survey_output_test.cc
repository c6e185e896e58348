// Median and Quantile of the survey summaries: finite values only, nearest rank for quantiles.
#include "oasis/survey/survey_output.h"

#include <gtest/gtest.h>

#include <cmath>

namespace oasis::survey {
namespace {

TEST(SurveyOutputTest, QuantileTakesTheNearestRankOfTheFiniteValues) {
  const std::vector<double> values = {5.0, 1.0, std::nan(""), 4.0, 2.0, 3.0};  // finite: 1..5
  EXPECT_EQ(Quantile(values, 0.0), 1.0);
  EXPECT_EQ(Quantile(values, 0.5), 3.0);
  EXPECT_EQ(Quantile(values, 0.9), 5.0);   // rank round(0.9 · 4) = 4
  EXPECT_EQ(Quantile(values, 0.6), 3.0);   // rank round(2.4) = 2
  EXPECT_EQ(Quantile(values, 1.0), 5.0);
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
  EXPECT_TRUE(std::isnan(Quantile({std::nan("")}, 0.5)));
  EXPECT_EQ(Median({4.0, 1.0, 3.0, 2.0}), 2.5);  // Median averages the middle pair
}

}  // namespace
}  // namespace oasis::survey
