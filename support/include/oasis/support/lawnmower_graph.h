// A synthetic survey pose graph: a vehicle flies back-and-forth tracklines (boustrophedon) at a
// constant depth; odometry links consecutive keyframes, and loop closures link keyframes on
// adjacent tracklines that lie within `closure_radius`. Measurements are the ground truth
// perturbed by Gaussian noise of the stated standard deviations; the initial estimate is the
// noisy odometry chained from the first pose (dead reckoning, drifting).
//
// Used by the demo, tests and benchmarks, so every run works on data the project makes itself.
#pragma once

#include <cstdint>

#include "oasis/core/g2o_io.h"
#include "oasis/base/status.h"

namespace oasis {

struct LawnmowerGraphOptions {
  int num_poses = 400;              // keyframes, ≥ 2
  int poses_per_trackline = 40;     // ≥ 2
  double keyframe_spacing = 0.5;    // Δd, metres, > 0
  double trackline_spacing = 2.0;   // Δh, metres, > 0
  double depth = -5.0;              // world z, metres
  double odometry_sigma_translation = 0.02;  // metres per keyframe, > 0
  double odometry_sigma_rotation = 0.005;    // radians per keyframe, > 0
  double closure_radius = 2.2;      // metres (> trackline_spacing to link tracklines); 0: none
  int closure_stride = 4;           // keep every n-th candidate closure, ≥ 1
  double closure_sigma_translation = 0.05;
  double closure_sigma_rotation = 0.01;
  std::uint32_t seed = 1;

  Status Validate() const;
};

struct LawnmowerGraph {
  G2oGraph graph;                  // first vertex fixed; vertices hold the dead-reckoning guess
  std::vector<Pose3> ground_truth; // per vertex
};

StatusOr<LawnmowerGraph> GenerateLawnmowerGraph(const LawnmowerGraphOptions& options);

}  // namespace oasis
