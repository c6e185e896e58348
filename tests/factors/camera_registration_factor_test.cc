#include "oasis/factors/camera_registration_factor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "oasis/base/so3.h"
#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::JacobiansMatchNumeric;
using testing::PassesGradientChecker;
using testing::RandomInformation;
using testing::RandomPose;
using testing::ValueOrDie;
using Matrix5d = CameraRegistrationFactor::Matrix5d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Camera z (optical axis) along vehicle −z: x stays, y and z flip.
Pose3 DownLookingCamera() {
  return Pose3(Eigen::Vector3d(0.4, -0.1, 0.3),
               Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX())));
}

// Camera z along vehicle +y (facing a hull beside it), image down (camera y) along vehicle −z,
// camera x along vehicle x: Rx(−π/2).
Pose3 HullCamera() {
  return Pose3(Eigen::Vector3d(0.2, 0.5, -0.1),
               Eigen::Quaterniond(Eigen::AngleAxisd(-0.5 * kPi, Eigen::Vector3d::UnitX())));
}

Eigen::Quaterniond Yaw(double angle) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}

// A pair of vehicle poses whose cameras overlap, for each camera mounting: `a` random and `b`
// displaced across the optical axis with a small rotation.
struct PosePair {
  Pose3 a;
  Pose3 b;
};

PosePair SurveyPair(unsigned seed, const Pose3& T_v_c) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  PosePair pair;
  pair.a = Pose3(Eigen::Vector3d(5 * uniform(rng), 5 * uniform(rng), -10 + uniform(rng)),
                 Yaw(kPi * uniform(rng)) *
                     ExpQuaternion(0.1 * Eigen::Vector3d(uniform(rng), uniform(rng), 0.0)));
  // A 0.5–1.5 m displacement in camera a's x-y plane (plus a little along its axis).
  const double direction = kPi * uniform(rng);
  const double length = 1.0 + 0.5 * uniform(rng);
  const Eigen::Vector3d t_ca(length * std::cos(direction), length * std::sin(direction),
                             0.2 * uniform(rng));
  const Pose3 T_w_ca = pair.a * T_v_c;
  const Pose3 T_ca_cb(
      t_ca, ExpQuaternion(0.2 * Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng))));
  pair.b = T_w_ca * T_ca_cb * T_v_c.Inverse();
  return pair;
}

CameraRegistrationMeasurement Perturbed(const CameraRegistrationMeasurement& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-0.05, 0.05);
  CameraRegistrationMeasurement noisy = m;
  noisy.azimuth += uniform(rng);
  noisy.elevation += uniform(rng);
  noisy.R_ca_cb =
      ExpQuaternion(Eigen::Vector3d(uniform(rng), uniform(rng), uniform(rng))) * m.R_ca_cb;
  return noisy;
}

CameraRegistrationFactor MakeFactor(const PosePair& poses, const Pose3& T_v_c, unsigned seed,
                                    const Matrix5d& information) {
  const CameraRegistrationMeasurement predicted =
      ValueOrDie(CameraRegistrationFactor::Predict(poses.a, poses.b, T_v_c));
  return ValueOrDie(
      CameraRegistrationFactor::Create(Perturbed(predicted, seed), information, T_v_c));
}

TEST(CameraRegistrationFactorTest, MountingsPointTheOpticalAxisAsIntended) {
  EXPECT_TRUE((DownLookingCamera().rotation * Eigen::Vector3d::UnitZ())
                  .isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE(
      (HullCamera().rotation * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(CameraRegistrationFactorTest, PredictGivesTheBearingInCameraA) {
  // Down-looking camera at the vehicle origin: camera x = vehicle x, camera y = −vehicle y.
  const Pose3 T_v_c(Eigen::Vector3d::Zero(), DownLookingCamera().rotation);
  const Pose3 a;
  auto forward = CameraRegistrationFactor::Predict(
      a, Pose3(Eigen::Vector3d(1, 0, 0), Eigen::Quaterniond::Identity()), T_v_c);
  ASSERT_TRUE(forward.ok());
  EXPECT_NEAR(forward->azimuth, 0.0, 1e-15);
  EXPECT_NEAR(forward->elevation, 0.0, 1e-15);
  auto left = CameraRegistrationFactor::Predict(
      a, Pose3(Eigen::Vector3d(0, 1, 0), Eigen::Quaterniond::Identity()), T_v_c);
  ASSERT_TRUE(left.ok());
  EXPECT_NEAR(left->azimuth, -0.5 * kPi, 1e-15);
  // Moving forward and down: the baseline leans 45° along the optical axis.
  auto descending = CameraRegistrationFactor::Predict(
      a, Pose3(Eigen::Vector3d(1, 0, -1), Eigen::Quaterniond::Identity()), T_v_c);
  ASSERT_TRUE(descending.ok());
  EXPECT_NEAR(descending->azimuth, 0.0, 1e-15);
  EXPECT_NEAR(descending->elevation, 0.25 * kPi, 1e-15);
  // A yaw of b shows as the relative camera rotation about the optical axis (camera z = −z_v).
  auto turned =
      CameraRegistrationFactor::Predict(a, Pose3(Eigen::Vector3d(1, 0, 0), Yaw(0.3)), T_v_c);
  ASSERT_TRUE(turned.ok());
  EXPECT_TRUE(LogQuaternion(turned->R_ca_cb).isApprox(Eigen::Vector3d(0, 0, -0.3), 1e-12));
}

TEST(CameraRegistrationFactorTest, PredictRefusesASingularBaseline) {
  const Pose3 T_v_c = DownLookingCamera();
  const Pose3 a = RandomPose(3);
  auto same = CameraRegistrationFactor::Predict(a, a, T_v_c);
  ASSERT_FALSE(same.ok());
  EXPECT_NE(same.status().message().find("baseline"), std::string::npos);
  // b straight below a: the baseline is the optical axis of the down-looking camera.
  auto below = CameraRegistrationFactor::Predict(
      Pose3(), Pose3(Eigen::Vector3d(0, 0, -2), Eigen::Quaterniond::Identity()), T_v_c);
  EXPECT_FALSE(below.ok());
}

TEST(CameraRegistrationFactorTest, ResidualIsZeroAtThePrediction) {
  for (const Pose3& T_v_c : {DownLookingCamera(), HullCamera(), RandomPose(7, 0.5)}) {
    for (unsigned seed = 0; seed < 10; ++seed) {
      const PosePair poses = SurveyPair(seed, T_v_c);
      auto predicted = CameraRegistrationFactor::Predict(poses.a, poses.b, T_v_c);
      ASSERT_TRUE(predicted.ok());
      auto factor = CameraRegistrationFactor::Create(*predicted, RandomInformation(seed, 5), T_v_c);
      ASSERT_TRUE(factor.ok());
      EXPECT_LT(testing::Residual(*factor, {poses.a, poses.b}).norm(), 1e-12) << "seed " << seed;
    }
  }
}

TEST(CameraRegistrationFactorTest, JacobiansMatchNumericDifferentiationDownLooking) {
  const Pose3 T_v_c = DownLookingCamera();
  for (unsigned seed = 0; seed < 30; ++seed) {
    const PosePair poses = SurveyPair(seed, T_v_c);
    const auto factor = MakeFactor(poses, T_v_c, seed, RandomInformation(seed, 5));
    EXPECT_TRUE(JacobiansMatchNumeric(factor, {poses.a, poses.b})) << "seed " << seed;
  }
}

TEST(CameraRegistrationFactorTest, JacobiansMatchNumericDifferentiationHullNormal) {
  const Pose3 T_v_c = HullCamera();
  for (unsigned seed = 0; seed < 30; ++seed) {
    const PosePair poses = SurveyPair(seed + 1000, T_v_c);
    const auto factor = MakeFactor(poses, T_v_c, seed, RandomInformation(seed, 5));
    EXPECT_TRUE(JacobiansMatchNumeric(factor, {poses.a, poses.b})) << "seed " << seed;
  }
}

TEST(CameraRegistrationFactorTest, JacobiansMatchNumericDifferentiationGenericPoses) {
  for (unsigned seed = 0; seed < 30; ++seed) {
    const Pose3 T_v_c = RandomPose(seed + 500, 0.5);
    const PosePair poses{RandomPose(seed), RandomPose(seed + 100)};
    const auto factor = MakeFactor(poses, T_v_c, seed, RandomInformation(seed, 5));
    EXPECT_TRUE(JacobiansMatchNumeric(factor, {poses.a, poses.b})) << "seed " << seed;
  }
}

TEST(CameraRegistrationFactorTest, PassesCeresGradientChecker) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    for (const Pose3& T_v_c : {DownLookingCamera(), HullCamera(), RandomPose(seed + 500, 0.5)}) {
      const PosePair poses = SurveyPair(seed, T_v_c);
      auto factor = std::make_shared<CameraRegistrationFactor>(
          MakeFactor(poses, T_v_c, seed, RandomInformation(seed, 5)));
      EXPECT_TRUE(PassesGradientChecker(factor, {poses.a, poses.b})) << "seed " << seed;
    }
  }
}

TEST(CameraRegistrationFactorTest, WhitenedCostIsTheInformationWeightedError) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    const Pose3 T_v_c = HullCamera();
    const PosePair poses = SurveyPair(seed, T_v_c);
    const Matrix5d information = RandomInformation(seed, 5);
    const auto raw = MakeFactor(poses, T_v_c, seed, Matrix5d::Identity());
    const auto weighted = MakeFactor(poses, T_v_c, seed, information);
    const Eigen::VectorXd e = testing::Residual(raw, {poses.a, poses.b});
    const Eigen::VectorXd r = testing::Residual(weighted, {poses.a, poses.b});
    EXPECT_NEAR(r.squaredNorm(), e.dot(information * e), 1e-9 * (1.0 + r.squaredNorm()));
  }
}

TEST(CameraRegistrationFactorTest, ResidualIgnoresTheScaleOfTheScene) {
  const Pose3 T_v_c = DownLookingCamera();
  const PosePair poses = SurveyPair(4, T_v_c);
  const auto factor = MakeFactor(poses, T_v_c, 4, RandomInformation(4, 5));
  auto scaled = [](const Pose3& T, double s) { return Pose3(s * T.translation, T.rotation); };
  auto scaled_factor = CameraRegistrationFactor::Create(factor.measurement(), factor.information(),
                                                        scaled(T_v_c, 3.0));
  ASSERT_TRUE(scaled_factor.ok());
  EXPECT_LT((testing::Residual(factor, {poses.a, poses.b}) -
             testing::Residual(*scaled_factor, {scaled(poses.a, 3.0), scaled(poses.b, 3.0)}))
                .norm(),
            1e-10);
}

TEST(CameraRegistrationFactorTest, AzimuthErrorIsWrapped) {
  // Baseline (−1, ±ε, 0) in camera a: azimuth just below π; measured just above −π.
  const Pose3 T_v_c;
  const Pose3 b(Eigen::Vector3d(-1.0, std::tan(0.01), 0.0), Eigen::Quaterniond::Identity());
  auto predicted = CameraRegistrationFactor::Predict(Pose3(), b, T_v_c);
  ASSERT_TRUE(predicted.ok());
  EXPECT_NEAR(predicted->azimuth, kPi - 0.01, 1e-12);
  CameraRegistrationMeasurement measured = *predicted;
  measured.azimuth = -kPi + 0.01;
  auto factor = CameraRegistrationFactor::Create(measured, Matrix5d::Identity(), T_v_c);
  ASSERT_TRUE(factor.ok());
  EXPECT_NEAR(testing::Residual(*factor, {Pose3(), b})(0), -0.02, 1e-12);
  // An azimuth given with extra turns means the same.
  measured.azimuth = predicted->azimuth + 4.0 * kPi;
  auto turns = CameraRegistrationFactor::Create(measured, Matrix5d::Identity(), T_v_c);
  ASSERT_TRUE(turns.ok());
  EXPECT_NEAR(testing::Residual(*turns, {Pose3(), b})(0), 0.0, 1e-12);
}

TEST(CameraRegistrationFactorTest, EvaluateFailsWhereTheBearingIsUndefined) {
  auto factor = CameraRegistrationFactor::Create({}, Matrix5d::Identity(), DownLookingCamera());
  ASSERT_TRUE(factor.ok());
  const Pose3 a = RandomPose(11);
  const Pose3 below = a * Pose3(Eigen::Vector3d(0, 0, -1), Eigen::Quaterniond::Identity());
  for (const Pose3& b : {a, below}) {
    const Pose3* poses[] = {&a, &b};
    double residual[5];
    EXPECT_FALSE(factor->Evaluate(poses, residual, nullptr));
  }
}

TEST(CameraRegistrationFactorTest, RefusesBadInputNamingTheField) {
  const Pose3 T_v_c = DownLookingCamera();
  const Matrix5d information = RandomInformation(1, 5);
  auto expect_refused = [&](const CameraRegistrationMeasurement& m, const Matrix5d& info,
                            const Pose3& extrinsic, const std::string& field) {
    auto factor = CameraRegistrationFactor::Create(m, info, extrinsic);
    ASSERT_FALSE(factor.ok()) << field;
    EXPECT_EQ(factor.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(factor.status().message().find(field), std::string::npos)
        << factor.status().message();
  };
  // A bad measurement: refused alike by the measurement's own Validate (what the survey's front
  // end checks) and by Create.
  auto expect_invalid = [&](const CameraRegistrationMeasurement& m, const std::string& field) {
    const Status valid = m.Validate();
    ASSERT_FALSE(valid.ok()) << field;
    EXPECT_EQ(valid.code(), StatusCode::kInvalidArgument);
    EXPECT_NE(valid.message().find(field), std::string::npos) << valid.message();
    expect_refused(m, information, T_v_c, field);
  };
  CameraRegistrationMeasurement m;
  m.azimuth = kNaN;
  expect_invalid(m, "azimuth");
  m = {};
  m.elevation = kNaN;
  expect_invalid(m, "elevation");
  m.elevation = 2.0;
  expect_invalid(m, "elevation");
  m = {};
  m.R_ca_cb = Eigen::Quaterniond(1.0, 0.1, 0.0, 0.0);
  expect_invalid(m, "R_ca_cb");
  m = {};
  EXPECT_TRUE(m.Validate().ok());
  expect_refused(m, information, Pose3(T_v_c.translation, Eigen::Quaterniond(0.0, 0.0, 0.0, 2.0)),
                 "T_v_c");
  expect_refused(m, information, Pose3(Eigen::Vector3d(kNaN, 0, 0), T_v_c.rotation), "T_v_c");
  Matrix5d indefinite = information;
  indefinite(3, 3) = -1.0;
  expect_refused(m, indefinite, T_v_c, "positive definite");
  Matrix5d asymmetric = information;
  asymmetric(0, 4) += 1.0;
  expect_refused(m, asymmetric, T_v_c, "symmetric");
  EXPECT_TRUE(CameraRegistrationFactor::Create(m, information, T_v_c).ok());
}

}  // namespace
}  // namespace oasis
