#include "oasis/survey/strategy.h"

namespace oasis::survey {

const char* ToString(Strategy strategy) {
  switch (strategy) {
    case Strategy::kOpenLoop: return "open-loop";
    case Strategy::kDeterministic: return "det";
    case Strategy::kPdn: return "pdn";
    case Strategy::kProposed: return "proposed";
  }
  return "unknown";
}

std::vector<Strategy> AllStrategies() {
  return {Strategy::kOpenLoop, Strategy::kDeterministic, Strategy::kPdn, Strategy::kProposed};
}

StatusOr<Strategy> ParseStrategy(const std::string& text) {
  for (Strategy strategy : AllStrategies()) {
    if (text == ToString(strategy)) return strategy;
  }
  return InvalidArgumentError("unknown strategy '" + text +
                              "' (expected open-loop, det, pdn or proposed)");
}

}  // namespace oasis::survey
