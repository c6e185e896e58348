#include "oasis/planning/termination_condition.h"

#include <algorithm>
#include <sstream>

namespace oasis {

TerminationCondition TerminationCondition::Iterations(int iterations) {
  TerminationCondition condition;
  condition.max_iterations_ = iterations;
  return condition;
}

TerminationCondition TerminationCondition::TimeBudget(Clock::duration budget) {
  TerminationCondition condition;
  condition.time_budget_ = budget;
  return condition;
}

TerminationCondition TerminationCondition::TimeBudgetMilliseconds(double milliseconds) {
  return TimeBudget(std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double, std::milli>(milliseconds)));
}

TerminationCondition TerminationCondition::ExternalStop(const std::atomic<bool>* flag) {
  TerminationCondition condition;
  if (flag == nullptr) {
    condition.has_null_flag_ = true;
  } else {
    condition.stop_flags_.push_back(flag);
  }
  return condition;
}

TerminationCondition TerminationCondition::AnyOf(
    const std::vector<TerminationCondition>& conditions) {
  TerminationCondition combined;
  for (const TerminationCondition& condition : conditions) {
    if (condition.max_iterations_) {
      combined.max_iterations_ =
          std::min(combined.max_iterations_.value_or(*condition.max_iterations_),
                   *condition.max_iterations_);
    }
    if (condition.time_budget_) {
      combined.time_budget_ =
          std::min(combined.time_budget_.value_or(*condition.time_budget_), *condition.time_budget_);
    }
    combined.stop_flags_.insert(combined.stop_flags_.end(), condition.stop_flags_.begin(),
                                condition.stop_flags_.end());
    combined.has_null_flag_ |= condition.has_null_flag_;
  }
  return combined;
}

Status TerminationCondition::Validate() const {
  std::ostringstream message;
  if (max_iterations_ && *max_iterations_ <= 0) {
    message << "termination: iteration budget must be positive, got " << *max_iterations_;
  } else if (time_budget_ && time_budget_->count() <= 0) {
    message << "termination: time budget must be positive, got "
            << std::chrono::duration<double, std::milli>(*time_budget_).count() << " ms";
  } else if (has_null_flag_) {
    message << "termination: external stop flag is null";
  } else if (!max_iterations_ && !time_budget_ && stop_flags_.empty()) {
    message << "termination: no iteration budget, time budget or stop flag: it would never stop";
  } else {
    return Status::Ok();
  }
  return InvalidArgumentError(message.str());
}

void TerminationCondition::Start() { start_ = Clock::now(); }

bool TerminationCondition::ShouldStop(int iterations_done) const {
  return !Reason(iterations_done).empty();
}

bool TerminationCondition::Stopped() const {
  for (const std::atomic<bool>* flag : stop_flags_) {
    if (flag->load(std::memory_order_relaxed)) return true;
  }
  return false;
}

bool TerminationCondition::OutOfTime() const { return time_budget_ && Clock::now() - start_ >= *time_budget_; }

bool TerminationCondition::Interrupted() const { return Stopped() || OutOfTime(); }

std::string TerminationCondition::Reason(int iterations_done) const {
  if (Stopped()) return "external stop";
  if (max_iterations_ && iterations_done >= *max_iterations_) return "iterations";
  if (OutOfTime()) return "time budget";
  return "";
}

}  // namespace oasis
