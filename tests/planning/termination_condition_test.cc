#include "oasis/planning/termination_condition.h"

#include <gtest/gtest.h>

namespace oasis {
namespace {

TEST(TerminationConditionTest, IterationBudget) {
  TerminationCondition condition = TerminationCondition::Iterations(3);
  ASSERT_TRUE(condition.Validate().ok());
  condition.Start();
  EXPECT_FALSE(condition.ShouldStop(2));
  EXPECT_TRUE(condition.ShouldStop(3));
  EXPECT_EQ(condition.Reason(3), "iterations");
}

TEST(TerminationConditionTest, ExternalStopWinsAtOnce) {
  std::atomic<bool> stop{false};
  TerminationCondition condition = TerminationCondition::AnyOf(
      {TerminationCondition::Iterations(100), TerminationCondition::ExternalStop(&stop)});
  ASSERT_TRUE(condition.Validate().ok());
  condition.Start();
  EXPECT_FALSE(condition.ShouldStop(0));
  stop = true;
  EXPECT_EQ(condition.Reason(0), "external stop");
}

TEST(TerminationConditionTest, AnyOfTakesTheTightestBudgets) {
  const TerminationCondition condition = TerminationCondition::AnyOf(
      {TerminationCondition::Iterations(10), TerminationCondition::Iterations(4),
       TerminationCondition::TimeBudgetMilliseconds(500),
       TerminationCondition::TimeBudgetMilliseconds(200)});
  EXPECT_EQ(*condition.max_iterations(), 4);
  EXPECT_EQ(*condition.time_budget(), std::chrono::milliseconds(200));
}

TEST(TerminationConditionTest, TimeBudgetIsOnTheSteadyClock) {
  TerminationCondition condition = TerminationCondition::TimeBudgetMilliseconds(1);
  condition.Start();
  const auto start = TerminationCondition::Clock::now();
  while (TerminationCondition::Clock::now() - start < std::chrono::milliseconds(2)) {
  }
  EXPECT_EQ(condition.Reason(0), "time budget");
}

TEST(TerminationConditionTest, RefusesBudgetsThatCannotStop) {
  EXPECT_FALSE(TerminationCondition::Iterations(0).Validate().ok());
  EXPECT_FALSE(TerminationCondition::TimeBudgetMilliseconds(0).Validate().ok());
  EXPECT_FALSE(TerminationCondition::ExternalStop(nullptr).Validate().ok());
  EXPECT_FALSE(TerminationCondition::AnyOf({}).Validate().ok());
  const Status zero = TerminationCondition::TimeBudgetMilliseconds(0).Validate();
  EXPECT_NE(zero.message().find("time budget"), std::string::npos) << zero.message();
}

}  // namespace
}  // namespace oasis
