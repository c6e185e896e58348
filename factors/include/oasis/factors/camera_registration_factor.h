// CameraRegistrationFactor: a 5-DOF monocular registration between the images of vehicle poses a
// and b — the direction of the camera baseline (no scale) and the relative camera rotation.
//
//   T_w_c  = T_w_v · T_v_c                         (camera in world; T_v_c is the extrinsic)
//   T_ca_cb = T_w_ca⁻¹ · T_w_cb = (t, R_ca_cb)       (camera b in camera a)
//   azimuth   = atan2(t_y, t_x)          (camera frame: z optical axis, x right, y down)
//   elevation = atan2(t_z, hypot(t_x, t_y))
//   r = [ wrap(azimuth − azimuth_meas) ; elevation − elevation_meas ; Log(R_meas⁻¹ R_ca_cb) ] ∈ R⁵
//
// wrap maps into (−π, π]; all angles are radians. The information is 5×5 in this order
// (azimuth, elevation, rotation x, y, z). The bearing is singular when the baseline vanishes
// (|t| < 1e-9) or points along the optical axis (hypot(t_x, t_y) < 1e-9 |t|); Evaluate then
// returns false. A survey camera moves across its optical axis, so elevation stays near 0.
//
// Jacobians (left perturbations in the world frame, docs/conventions.md), with R_ca = R_a R_vc,
// R_cb = R_b R_vc and p_cb the world position of camera b:
//   ∂t/∂δp_a = −R_caᵀ    ∂t/∂δθ_a = R_caᵀ [p_cb − p_a]×
//   ∂t/∂δp_b =  R_caᵀ    ∂t/∂δθ_b = −R_caᵀ [p_cb − p_b]×
//   ∂Log/∂δθ_b = Jr⁻¹(φ) R_cbᵀ = −∂Log/∂δθ_a,  φ = Log(R_meas⁻¹ R_ca_cb)
//   ∂az/∂t = (−t_y, t_x, 0)/ρ²    ∂el/∂t = (−t_x t_z, −t_y t_z, ρ²)/(ρ |t|²),  ρ = hypot(t_x, t_y)
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/factors/pose_factor.h"

namespace oasis {

// What a registration of camera b against camera a measures (radians).
struct CameraRegistrationMeasurement {
  double azimuth = 0.0;
  double elevation = 0.0;
  Eigen::Quaterniond R_ca_cb = Eigen::Quaterniond::Identity();

  // InvalidArgument naming the field and its value unless both angles are finite, |elevation| ≤
  // π/2 and R_ca_cb is unit within 1e-6: what CameraRegistrationFactor::Create accepts.
  Status Validate() const;
};

class CameraRegistrationFactor final : public PoseFactor {
 public:
  using Matrix5d = Eigen::Matrix<double, 5, 5>;

  // Fails when the measurement is invalid (CameraRegistrationMeasurement::Validate), T_v_c's
  // rotation is not unit within 1e-6 or its translation not finite, or the information is not
  // symmetric positive definite.
  static StatusOr<CameraRegistrationFactor> Create(const CameraRegistrationMeasurement& measured,
                                                   const Matrix5d& information, const Pose3& T_v_c);

  // The noise-free measurement between vehicle poses T_w_a and T_w_b; fails where the bearing is
  // singular (see above).
  static StatusOr<CameraRegistrationMeasurement> Predict(const Pose3& T_w_a, const Pose3& T_w_b,
                                                         const Pose3& T_v_c);

  const char* type_name() const override { return "camera_registration"; }
  int num_poses() const override { return 2; }
  int residual_dimension() const override { return 5; }
  bool Evaluate(const Pose3* const* poses, double* residual,
                double* const* jacobians) const override;

  const CameraRegistrationMeasurement& measurement() const { return measured_; }
  const Pose3& extrinsic() const { return T_v_c_; }
  const Matrix5d& information() const { return information_; }
  const Matrix5d& sqrt_information() const { return sqrt_information_; }

 private:
  CameraRegistrationFactor(const CameraRegistrationMeasurement& measured,
                           const Matrix5d& information, const Matrix5d& sqrt_information,
                           const Pose3& T_v_c);

  CameraRegistrationMeasurement measured_;
  Eigen::Quaterniond R_cb_ca_measured_;  // R_meas⁻¹, cached
  Pose3 T_v_c_;
  Matrix5d information_;
  Matrix5d sqrt_information_;
};

}  // namespace oasis
