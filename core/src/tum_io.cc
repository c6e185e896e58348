#include "oasis/core/tum_io.h"

#include <cmath>
#include <ostream>
#include <sstream>

#include "oasis/core/atomic_file.h"
#include "oasis/core/number_text.h"

namespace oasis {
namespace {

Status CheckFinite(const std::vector<std::pair<double, Pose3>>& stamped_poses) {
  for (std::size_t i = 0; i < stamped_poses.size(); ++i) {
    const auto& [time, pose] = stamped_poses[i];
    if (!std::isfinite(time) || !pose.translation.allFinite() ||
        !pose.rotation.coeffs().allFinite()) {
      return InvalidArgumentError("pose " + std::to_string(i) + " (time " + std::to_string(time) +
                                  ") has a non-finite value");
    }
  }
  return Status::Ok();
}

}  // namespace

Status WriteTumTrajectory(std::ostream& out,
                          const std::vector<std::pair<double, Pose3>>& stamped_poses) {
  OASIS_RETURN_IF_ERROR(CheckFinite(stamped_poses));
  std::string line;
  for (const auto& [time, pose] : stamped_poses) {
    double parameters[kPoseAmbientSize];
    pose.ToParameters(parameters);
    line.clear();
    AppendExactNumber(time, &line);
    AppendExactNumbers(parameters, kPoseAmbientSize, &line);
    out << line << '\n';
  }
  if (!out) return UnavailableError("write error");
  return Status::Ok();
}

Status WriteTumTrajectoryFile(const std::string& path,
                              const std::vector<std::pair<double, Pose3>>& stamped_poses) {
  std::ostringstream text;
  OASIS_RETURN_IF_ERROR(WriteTumTrajectory(text, stamped_poses).WithContext(path));
  return WriteFileAtomically(path, text.str());
}

}  // namespace oasis
