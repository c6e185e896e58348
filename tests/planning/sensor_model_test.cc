#include "oasis/planning/sensor_model.h"

#include <cmath>

#include <gtest/gtest.h>

namespace oasis {
namespace {

TEST(SensorModelTest, InformationIsTheInverseSquareOfEachSigma) {
  SensorModel sensors;
  sensors.odometry_sigma = {0.1, 0.2, 0.5, 0.01, 0.02, 0.04};
  sensors.registration_sigma = {0.02, 0.04, 0.1};
  sensors.depth_sigma = 0.5;
  sensors.attitude_sigma = 0.25;
  ASSERT_TRUE(sensors.Validate().ok());
  const Matrix6d odometry = sensors.OdometryInformation();
  for (int k = 0; k < 6; ++k) {
    EXPECT_DOUBLE_EQ(odometry(k, k), 1.0 / std::pow(sensors.odometry_sigma[k], 2));
  }
  EXPECT_EQ((odometry - Matrix6d(odometry.diagonal().asDiagonal())).norm(), 0.0);
  const Eigen::Matrix<double, 5, 5> registration = sensors.RegistrationInformation();
  const double expected[5] = {2500.0, 625.0, 100.0, 100.0, 100.0};
  for (int k = 0; k < 5; ++k) EXPECT_DOUBLE_EQ(registration(k, k), expected[k]);
  EXPECT_DOUBLE_EQ(sensors.DepthInformation(), 4.0);
  EXPECT_TRUE(sensors.AttitudeInformation().isApprox(Eigen::Matrix2d::Identity() * 16.0));
}

TEST(SensorModelTest, ZeroDepthAndAttitudeSigmaMeanNoSuchSensor) {
  SensorModel sensors;
  sensors.depth_sigma = 0.0;
  sensors.attitude_sigma = 0.0;
  ASSERT_TRUE(sensors.Validate().ok());
  EXPECT_EQ(sensors.DepthInformation(), 0.0);
  EXPECT_EQ(sensors.AttitudeInformation().norm(), 0.0);
}

TEST(SensorModelTest, ValidateNamesTheFieldAndValue) {
  SensorModel odometry;
  odometry.odometry_sigma[2] = 0.0;
  EXPECT_EQ(odometry.Validate().message(),
            "SensorModel.odometry_sigma[2] must be finite and > 0, got 0");
  SensorModel registration;
  registration.registration_sigma[1] = std::nan("");
  EXPECT_NE(registration.Validate().message().find("registration_sigma[1]"), std::string::npos);
  SensorModel depth;
  depth.depth_sigma = -0.5;
  EXPECT_EQ(depth.Validate().message(), "SensorModel.depth_sigma must be finite and >= 0, got -0.5");
  SensorModel attitude;
  attitude.attitude_sigma = INFINITY;
  EXPECT_NE(attitude.Validate().message().find("attitude_sigma"), std::string::npos);
}

}  // namespace
}  // namespace oasis
