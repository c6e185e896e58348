// Writing trajectories in the TUM RGB-D benchmark format: one line per pose,
//
//   time x y z qx qy qz qw
//
// (seconds, metres, Hamilton quaternion with the scalar last; docs/conventions.md, "Time"), every
// number in the shortest form that reads back as exactly the same double. No header line.
#pragma once

#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis {

// (time, T_w_v) in the order given. Refuses a non-finite number before writing anything.
Status WriteTumTrajectory(std::ostream& out,
                          const std::vector<std::pair<double, Pose3>>& stamped_poses);
// As WriteTumTrajectory, atomically (WriteFileAtomically, atomic_file.h): `path` gets the whole
// file or is left as it was. Messages start with the path.
Status WriteTumTrajectoryFile(const std::string& path,
                              const std::vector<std::pair<double, Pose3>>& stamped_poses);

// Reads a TUM trajectory: blank lines and lines starting with '#' are skipped; any other line
// must hold 8 finite numbers with a unit quaternion (within 1e-3, then normalized). Errors name
// the line ("line 12: ..."); nothing partial is returned.
StatusOr<std::vector<std::pair<double, Pose3>>> ReadTumTrajectoryFile(const std::string& path);

}  // namespace oasis
