// The strategies compared (METHOD §7).
#pragma once

#include <string>
#include <vector>

#include "oasis/base/status.h"

namespace oasis::survey {

enum class Strategy {
  kOpenLoop,       // the nominal policy only
  kDeterministic,  // DET: preplanned revisits, back along every det_every-th trackline
  kPdn,            // perception-driven navigation: revisit only when U exceeds U_upper
  kProposed,       // the opportunistic RRG planner at every planning event
};
// "open-loop", "det", "pdn", "proposed".
const char* ToString(Strategy strategy);
// InvalidArgument naming the text and the valid names otherwise.
StatusOr<Strategy> ParseStrategy(const std::string& text);
std::vector<Strategy> AllStrategies();

}  // namespace oasis::survey
