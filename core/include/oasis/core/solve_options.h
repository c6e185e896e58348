// Options and summary of a pose-graph optimization (PoseGraph::Optimize).
#pragma once

#include <string>

#include "oasis/base/status.h"

namespace oasis {

struct SolveOptions {
  enum class TrustRegion { kLevenbergMarquardt, kDogleg };

  // Maximum number of solver iterations. Default 100, range [1, 10000].
  int max_iterations = 100;
  // Stop when the relative cost decrease of a step is below this. Default 1e-6 (Ceres' default),
  // range (0, 1).
  double function_tolerance = 1e-6;
  // Stop when the max-norm of the projected gradient is below this. Default 1e-10, range [0, 1).
  double gradient_tolerance = 1e-10;
  // Stop when the relative step size is below this. Default 1e-8, range [0, 1).
  double parameter_tolerance = 1e-8;
  // Trust-region strategy. Default Levenberg–Marquardt.
  TrustRegion trust_region = TrustRegion::kLevenbergMarquardt;
  // Initial trust-region radius (Levenberg–Marquardt: 1/μ of the first damping). Default 1e8
  // (our choice; Ceres' default is 1e4), range (0, 1e32]. Starting close to Gauss–Newton halves
  // the iterations on the public 3-D datasets, from the chordal and from the odometry guess
  // alike (bench_backend); a rejected step shrinks the radius as usual.
  double initial_trust_region_radius = 1e8;
  // Threads for Jacobian evaluation and the linear solver. Default 1, range [1, 256].
  int num_threads = 1;
  // Log Ceres' per-iteration progress through glog. Default false.
  bool log_progress = false;

  // Names the first invalid field and its value.
  Status Validate() const;
};

struct SolveSummary {
  // "CONVERGENCE", "NO_CONVERGENCE" (iteration limit) or "FAILURE".
  std::string termination;
  // True when the result is usable (converged or stopped at the iteration limit).
  bool usable = false;
  int num_nodes = 0;
  int num_factors = 0;
  // ½ Σ ρ(‖whitened residual‖²) before and after.
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int iterations = 0;
  // Time inside the solver (Ceres' total), and for the whole Optimize call including set-up.
  double solve_seconds = 0.0;
  double total_seconds = 0.0;
  // Ceres' own report, for diagnostics.
  std::string solver_report;

  // One line: "CONVERGENCE: cost 1.2e+03 -> 6.8e+02 in 12 iterations, 0.41 s (2500 nodes, 4949 factors)".
  std::string ToString() const;
};

}  // namespace oasis
