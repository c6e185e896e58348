// CompareRegistrations: the angles between two registrations' baselines and rotations.
#include "oasis/survey/keyframe_imagery.h"

#include <gtest/gtest.h>

#include <cmath>

#include "oasis/base/so3.h"

namespace oasis::survey {
namespace {

TEST(KeyframeImageryTest, CompareRegistrationsGivesTheAnglesBetweenThem) {
  CameraRegistrationMeasurement a;
  a.azimuth = 0.3;
  a.elevation = 0.1;
  a.R_ca_cb = ExpQuaternion(Eigen::Vector3d(0.01, -0.02, 0.5));
  EXPECT_NEAR(CompareRegistrations(a, a).bearing, 0.0, 1e-7);
  EXPECT_NEAR(CompareRegistrations(a, a).rotation, 0.0, 1e-12);

  CameraRegistrationMeasurement b = a;
  b.azimuth = a.azimuth + 0.25;  // along the same elevation: cos θ = cos²e cos Δaz + sin²e
  b.R_ca_cb = a.R_ca_cb * ExpQuaternion(Eigen::Vector3d(0.0, 0.03, 0.04));
  const double expected = std::acos(std::cos(0.1) * std::cos(0.1) * std::cos(0.25) + std::sin(0.1) * std::sin(0.1));
  EXPECT_NEAR(CompareRegistrations(a, b).bearing, expected, 1e-12);
  EXPECT_NEAR(CompareRegistrations(a, b).rotation, 0.05, 1e-12);
  EXPECT_NEAR(CompareRegistrations(b, a).bearing, expected, 1e-12);
}

}  // namespace
}  // namespace oasis::survey
