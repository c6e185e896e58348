// RobustLoss: an optional robust kernel ρ applied to a factor's squared whitened residual s,
// cost ½ ρ(s) instead of ½ s. Eigen-only, so the snapshot and the planner weight a factor's
// information exactly as the optimizer weighs its residual (Λ_f = ρ'(s) Jᵀ J, IRLS weight).
#pragma once

#include <string>

#include "oasis/base/status.h"

namespace oasis {

struct RobustLoss {
  enum class Type { kNone, kHuber, kCauchy };

  Type type = Type::kNone;
  // The residual norm (in whitened units, i.e. "sigmas") where the kernel departs from the
  // quadratic. Must be > 0 when type != kNone. Default 1.
  double scale = 1.0;

  static RobustLoss None() { return RobustLoss{}; }
  static RobustLoss Huber(double scale) { return RobustLoss{Type::kHuber, scale}; }
  static RobustLoss Cauchy(double scale) { return RobustLoss{Type::kCauchy, scale}; }

  Status Validate() const;
  // ρ'(s): the weight of the factor's information at squared whitened residual s.
  double Weight(double squared_norm) const;
  // ρ(s).
  double Cost(double squared_norm) const;
};

const char* ToString(RobustLoss::Type type);
// Parses "none", "huber", "cauchy".
StatusOr<RobustLoss::Type> ParseRobustLossType(const std::string& name);

}  // namespace oasis
