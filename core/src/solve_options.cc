#include "oasis/core/solve_options.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace oasis {

Status SolveOptions::Validate() const {
  std::ostringstream message;
  if (max_iterations < 1 || max_iterations > 10000) {
    message << "SolveOptions.max_iterations must be in [1, 10000], got " << max_iterations;
  } else if (!(function_tolerance > 0.0 && function_tolerance < 1.0)) {
    message << "SolveOptions.function_tolerance must be in (0, 1), got " << function_tolerance;
  } else if (!(gradient_tolerance >= 0.0 && gradient_tolerance < 1.0)) {
    message << "SolveOptions.gradient_tolerance must be in [0, 1), got " << gradient_tolerance;
  } else if (!(parameter_tolerance >= 0.0 && parameter_tolerance < 1.0)) {
    message << "SolveOptions.parameter_tolerance must be in [0, 1), got " << parameter_tolerance;
  } else if (!(initial_trust_region_radius > 0.0 && initial_trust_region_radius <= 1e32)) {
    message << "SolveOptions.initial_trust_region_radius must be in (0, 1e32], got "
            << initial_trust_region_radius;
  } else if (num_threads < 1 || num_threads > 256) {
    message << "SolveOptions.num_threads must be in [1, 256], got " << num_threads;
  } else {
    return Status::Ok();
  }
  return InvalidArgumentError(message.str());
}

std::string SolveSummary::ToString() const {
  char line[256];
  std::snprintf(line, sizeof(line),
                "%s: cost %.6g -> %.6g in %d iterations, %.3f s (%d nodes, %d factors)",
                termination.c_str(), initial_cost, final_cost, iterations, total_seconds,
                num_nodes, num_factors);
  return line;
}

}  // namespace oasis
