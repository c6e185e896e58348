// TerminationCondition: when a planner's anytime loop stops (OMPL's contract). A condition is
// any combination of an iteration budget, a time budget on the steady clock and an external stop
// flag; the loop polls ShouldStop() once per iteration, so an event ends at most one iteration
// after its budget. Build with the named constructors and combine with AnyOf().
#pragma once

#include <atomic>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "oasis/base/status.h"

namespace oasis {

class TerminationCondition {
 public:
  using Clock = std::chrono::steady_clock;

  // Stop after `iterations` iterations (> 0).
  static TerminationCondition Iterations(int iterations);
  // Stop once `budget` (> 0) has elapsed since Start().
  static TerminationCondition TimeBudget(Clock::duration budget);
  static TerminationCondition TimeBudgetMilliseconds(double milliseconds);
  // Stop as soon as *flag is true (the flag must outlive the solve).
  static TerminationCondition ExternalStop(const std::atomic<bool>* flag);
  // Stops when any of `conditions` would.
  static TerminationCondition AnyOf(const std::vector<TerminationCondition>& conditions);

  // InvalidArgument for a non-positive budget or iteration count, a null flag, or a condition
  // with nothing that could ever stop it.
  Status Validate() const;

  // Starts the clock of the time budget.
  void Start();
  // True when the loop must stop after `iterations_done` iterations.
  bool ShouldStop(int iterations_done) const;
  // True when the time budget is spent or a stop flag is raised: what may end an iteration midway
  // (the iteration budget counts whole iterations only).
  bool Interrupted() const;
  // "iterations", "time budget" or "external stop": which part stopped it ("" if none).
  std::string Reason(int iterations_done) const;

  std::optional<int> max_iterations() const { return max_iterations_; }
  std::optional<Clock::duration> time_budget() const { return time_budget_; }

 private:
  bool Stopped() const;    // a stop flag is set
  bool OutOfTime() const;  // the time budget has run out
  std::optional<int> max_iterations_;
  std::optional<Clock::duration> time_budget_;
  std::vector<const std::atomic<bool>*> stop_flags_;
  bool has_null_flag_ = false;
  Clock::time_point start_ = Clock::now();
};

}  // namespace oasis
