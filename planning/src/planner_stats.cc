#include "oasis/planning/planner_stats.h"

#include <cstdio>

namespace oasis {

const char* ToString(PlanAction action) {
  return action == PlanAction::kRevisit ? "revisit" : "explore";
}

std::string PlannerStats::ToString() const {
  char line[256];
  std::snprintf(line, sizeof(line),
                "%s: U %.4g over %.2f m; %lld propagated, %lld processed, %d iterations, %d "
                "vertices, %d edges, %.3f s (best after %.3f s, iteration %d)",
                oasis::ToString(action), predicted_uncertainty, predicted_length,
                candidates_propagated, candidates_processed, iterations, vertices, edges,
                total_seconds, seconds_to_best, iterations_to_best);
  return line;
}

}  // namespace oasis
