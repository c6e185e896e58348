#include "oasis/factors/robust_loss.h"

#include <cmath>
#include <sstream>

namespace oasis {

Status RobustLoss::Validate() const {
  if (type != Type::kNone && !(scale > 0.0 && std::isfinite(scale))) {
    std::ostringstream message;
    message << "RobustLoss.scale must be positive and finite for " << ToString(type) << ", got "
            << scale;
    return InvalidArgumentError(message.str());
  }
  return Status::Ok();
}

// Same kernels as Ceres' HuberLoss and CauchyLoss with parameter a = scale.
double RobustLoss::Cost(double s) const {
  const double b = scale * scale;
  switch (type) {
    case Type::kNone: return s;
    case Type::kHuber: return s <= b ? s : 2.0 * scale * std::sqrt(s) - b;
    case Type::kCauchy: return b * std::log1p(s / b);
  }
  return s;
}

double RobustLoss::Weight(double s) const {
  const double b = scale * scale;
  switch (type) {
    case Type::kNone: return 1.0;
    case Type::kHuber: return s <= b ? 1.0 : scale / std::sqrt(s);
    case Type::kCauchy: return 1.0 / (1.0 + s / b);
  }
  return 1.0;
}

const char* ToString(RobustLoss::Type type) {
  switch (type) {
    case RobustLoss::Type::kNone: return "none";
    case RobustLoss::Type::kHuber: return "huber";
    case RobustLoss::Type::kCauchy: return "cauchy";
  }
  return "unknown";
}

StatusOr<RobustLoss::Type> ParseRobustLossType(const std::string& name) {
  if (name == "none") return RobustLoss::Type::kNone;
  if (name == "huber") return RobustLoss::Type::kHuber;
  if (name == "cauchy") return RobustLoss::Type::kCauchy;
  return InvalidArgumentError("unknown robust loss '" + name + "' (expected none, huber, cauchy)");
}

}  // namespace oasis
