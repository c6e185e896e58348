#include "oasis/core/tum_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

namespace fs = std::filesystem;

using StampedPoses = std::vector<std::pair<double, Pose3>>;

StampedPoses RandomTrajectory() {
  StampedPoses poses;
  for (unsigned i = 0; i < 10; ++i) {
    poses.emplace_back(1.6e9 + 0.1 * i, testing::RandomPose(i, 100.0));
  }
  return poses;
}

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string TempPath(const std::string& name) {
  const fs::path path = fs::path(::testing::TempDir()) / ("oasis_tum_io_test_" + name);
  fs::remove(path);
  return path.string();
}

TEST(TumIoTest, WritesTimeTranslationAndQuaternionScalarLast) {
  const Pose3 pose(Eigen::Vector3d(1, -2, 3.5), Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5));
  std::ostringstream out;
  ASSERT_TRUE(WriteTumTrajectory(out, {{0.25, pose}, {2, Pose3()}}).ok());
  EXPECT_EQ(out.str(), "0.25 1 -2 3.5 0.5 -0.5 0.5 0.5\n2 0 0 0 0 0 0 1\n");
}

TEST(TumIoTest, NumbersReadBackExactly) {
  const StampedPoses poses = RandomTrajectory();
  std::ostringstream out;
  ASSERT_TRUE(WriteTumTrajectory(out, poses).ok());
  std::istringstream in(out.str());
  for (const auto& [time, pose] : poses) {
    double values[8];
    for (double& value : values) ASSERT_TRUE(in >> value);
    EXPECT_EQ(values[0], time);
    double parameters[kPoseAmbientSize];
    pose.ToParameters(parameters);
    for (int i = 0; i < kPoseAmbientSize; ++i) EXPECT_EQ(values[1 + i], parameters[i]);
  }
  double extra;
  EXPECT_FALSE(in >> extra);
}

TEST(TumIoTest, FileHasOneLinePerPose) {
  const std::string path = TempPath("trajectory.txt");
  ASSERT_TRUE(WriteTumTrajectoryFile(path, RandomTrajectory()).ok());
  std::ostringstream expected;
  ASSERT_TRUE(WriteTumTrajectory(expected, RandomTrajectory()).ok());
  EXPECT_EQ(ReadWholeFile(path), expected.str());
  fs::remove(path);
}

TEST(TumIoTest, RefusesNonFiniteAndKeepsTheOldFile) {
  const std::string path = TempPath("keep.txt");
  { std::ofstream(path) << "old\n"; }
  StampedPoses poses = RandomTrajectory();
  poses[4].first = std::numeric_limits<double>::quiet_NaN();
  const Status status = WriteTumTrajectoryFile(path, poses);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find("pose 4"), std::string::npos) << status.message();
  EXPECT_EQ(ReadWholeFile(path), "old\n");
  fs::remove(path);
}

TEST(TumIoTest, FailedWriteLeavesNoFile) {
  const std::string missing_dir = TempPath("no_such_dir");
  fs::remove_all(missing_dir);
  const std::string path = missing_dir + "/trajectory.txt";
  const Status status = WriteTumTrajectoryFile(path, RandomTrajectory());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.message().find(path), std::string::npos) << status.message();
  EXPECT_FALSE(fs::exists(missing_dir));
}

TEST(TumIoTest, ReadsBackWhatItWrote) {
  const std::string path = TempPath("read_back.txt");
  const StampedPoses poses = RandomTrajectory();
  ASSERT_TRUE(WriteTumTrajectoryFile(path, poses).ok());
  auto read = ReadTumTrajectoryFile(path);
  ASSERT_TRUE(read.ok()) << read.status().ToString();
  ASSERT_EQ(read->size(), poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ((*read)[i].first, poses[i].first);
    EXPECT_LT((*read)[i].second.Minus(poses[i].second).norm(), 1e-15);
  }
  fs::remove(path);
}

TEST(TumIoTest, ReadRefusesABadLineNamingIt) {
  const std::string path = TempPath("bad_read.txt");
  { std::ofstream(path) << "# header\n0 0 0 0 0 0 0 1\n1 0 0 0 0 0 nan 1\n"; }
  auto read = ReadTumTrajectoryFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("line 3"), std::string::npos) << read.status().message();
  { std::ofstream(path) << "0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0\n"; }
  read = ReadTumTrajectoryFile(path);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.status().message().find("line 2"), std::string::npos) << read.status().message();
  fs::remove(path);
}

}  // namespace
}  // namespace oasis
