#include "oasis/core/tum_io.h"

#include <array>
#include <cmath>
#include <fstream>
#include <ostream>
#include <sstream>

#include "oasis/base/atomic_file.h"
#include "oasis/base/number_text.h"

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

StatusOr<std::vector<std::pair<double, Pose3>>> ReadTumTrajectoryFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return NotFoundError(path + ": cannot open");
  std::vector<std::pair<double, Pose3>> stamped;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    std::string first;
    if (!(fields >> first) || first[0] == '#') continue;
    std::array<double, 8> values;
    std::istringstream all(line);
    int count = 0;
    for (std::string token; all >> token; ++count) {
      const std::optional<double> parsed = ParseNumber(token);
      const double value = parsed.value_or(std::nan(""));
      if (count >= 8 || !std::isfinite(value)) {
        return InvalidArgumentError(path + ": line " + std::to_string(number) +
                                    ": expected 8 finite numbers (time x y z qx qy qz qw), got '" +
                                    line + "'");
      }
      values[count] = value;
    }
    if (count != 8) {
      return InvalidArgumentError(path + ": line " + std::to_string(number) + ": expected 8 numbers, got " +
                                  std::to_string(count));
    }
    Pose3 pose = Pose3::FromParameters(values.data() + 1);
    const Status valid = CheckPose(pose, "pose", 1e-3);
    if (!valid.ok()) return valid.WithContext(path + ": line " + std::to_string(number));
    pose.rotation.normalize();
    stamped.emplace_back(values[0], pose);
  }
  return stamped;
}

}  // namespace oasis
