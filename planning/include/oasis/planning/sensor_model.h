// SensorModel: the 1σ noise of the survey vehicle's sensors, as standard deviations, and the
// information matrices the factors and the planner take from them. One value serves the
// planner's model of the vehicle (ActiveSlamSettings::sensors) and a simulated vehicle's true
// noise (survey::Scenario::sensors).
#pragma once

#include <array>

#include <Eigen/Core>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis {

struct SensorModel {
  // Odometry per Δd of travel (one keyframe step): x, y, z (m), roll, pitch, yaw (rad), in the
  // vehicle frame. Each > 0.
  std::array<double, 6> odometry_sigma = {0.05, 0.05, 0.01, 0.002, 0.002, 0.01};
  // A monocular camera registration: azimuth, elevation of the baseline, and the relative
  // rotation's three angles (one σ for the three), radians. Each > 0.
  std::array<double, 3> registration_sigma = {0.02, 0.02, 0.01};
  // Depth (pressure) sensor, metres; 0: the vehicle has none. ≥ 0.
  double depth_sigma = 0.01;
  // Roll and pitch from the attitude sensor, radians; 0: none. ≥ 0.
  double attitude_sigma = 0.002;

  // InvalidArgument naming the first invalid field and its value ("SensorModel.odometry_sigma[2]
  // must be finite and > 0, got 0").
  Status Validate() const;

  Matrix6d OdometryInformation() const;  // diag(1/σ²) per Δd step
  // diag(1/σ_az², 1/σ_el², 1/σ_rot², 1/σ_rot², 1/σ_rot²), the 5-DOF registration's order.
  Eigen::Matrix<double, 5, 5> RegistrationInformation() const;
  double DepthInformation() const;               // 1/σ², 0 without a depth sensor
  Eigen::Matrix2d AttitudeInformation() const;   // I/σ², 0 without an attitude sensor
};

}  // namespace oasis
