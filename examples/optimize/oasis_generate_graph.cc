// oasis_generate_graph: writes a synthetic lawnmower survey pose graph (g2o) with its ground
// truth (TUM), for demos and experiments on data the project makes itself.
//
//   oasis_generate_graph --output=survey.g2o [--ground_truth=truth.txt] [--poses=400] [--seed=1]
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>

#include "oasis/core/g2o_io.h"
#include "oasis/core/tum_io.h"
#include "oasis/support/lawnmower_graph.h"
#include "oasis/support/program.h"

DEFINE_string(output, "", "write the pose graph here (g2o); required");
DEFINE_string(ground_truth, "", "write the true trajectory here (TUM)");
DEFINE_int32(poses, 400, "number of keyframes");
DEFINE_int32(poses_per_trackline, 40, "keyframes per trackline");
DEFINE_double(odometry_sigma_translation, 0.02, "odometry noise per keyframe, metres");
DEFINE_double(odometry_sigma_rotation, 0.005, "odometry noise per keyframe, radians");
DEFINE_int32(seed, 1, "random seed");

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "write a synthetic lawnmower survey pose graph: --output=F.g2o");
  if (FLAGS_output.empty()) {
    std::fprintf(stderr, "oasis_generate_graph: --output is required\n");
    return 1;
  }
  oasis::LawnmowerGraphOptions options;
  options.num_poses = FLAGS_poses;
  options.poses_per_trackline = FLAGS_poses_per_trackline;
  options.odometry_sigma_translation = FLAGS_odometry_sigma_translation;
  options.odometry_sigma_rotation = FLAGS_odometry_sigma_rotation;
  options.seed = static_cast<std::uint32_t>(FLAGS_seed);
  auto generated = oasis::GenerateLawnmowerGraph(options);
  if (!generated.ok()) {
    std::fprintf(stderr, "oasis_generate_graph: %s\n", generated.status().message().c_str());
    return 1;
  }
  oasis::Status status = oasis::WriteG2oFile(FLAGS_output, generated->graph);
  if (status.ok() && !FLAGS_ground_truth.empty()) {
    std::vector<std::pair<double, oasis::Pose3>> stamped;
    for (size_t i = 0; i < generated->ground_truth.size(); ++i) {
      stamped.emplace_back(static_cast<double>(i), generated->ground_truth[i]);
    }
    status = oasis::WriteTumTrajectoryFile(FLAGS_ground_truth, stamped);
  }
  if (!status.ok()) {
    std::fprintf(stderr, "oasis_generate_graph: %s\n", status.message().c_str());
    return 1;
  }
  std::printf("wrote %s: %zu vertices, %zu edges\n", FLAGS_output.c_str(),
              generated->graph.vertices.size(), generated->graph.edges.size());
  return 0;
}
