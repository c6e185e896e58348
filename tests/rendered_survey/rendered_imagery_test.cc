// Rendered survey imagery: the renderer's homography against an independent pinhole projection;
// registrations of rendered pairs with known relative pose against the true 5-DOF relation
// (bearing within 1°, rotation within 0.5°), with and without lighting change; blurred
// (non-salient) surface scoring lower S_L and failing to register; bad input refused by name.
#include "oasis/rendered_survey/rendered_imagery.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "oasis/base/so3.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/imagery/image_saliency.h"
#include "oasis/rendered_survey/survey_texture.h"
#include "oasis/survey/scenario.h"
#include "testing/shared_data.h"

namespace oasis::rendered_survey {
namespace {

constexpr double kDegree = M_PI / 180.0;

survey::World BasinBand() { return survey::World(*survey::BuiltinScenario("basin-band")); }

// The vehicle at chart point (u, v), its attitude the nominal one turned by roll, pitch, yaw.
Pose3 VehicleAt(const survey::World& world, double u, double v, const Eigen::Vector3d& rpy = Eigen::Vector3d::Zero()) {
  return Pose3(world.PositionAt(u, v), world.NominalRotation() * ExpQuaternion(rpy));
}

struct PairCase {
  const char* name;
  double u_a, v_a, u_b, v_b;
  Eigen::Vector3d rpy_b;
};

// Pairs in the salient band like the survey's: along a trackline, across to the next one, and
// diagonal with the attitude changed.
const std::vector<PairCase>& SalientPairs() {
  static const std::vector<PairCase> pairs = {
      {"along-track 0.5 m", 3.0, 0.3, 3.5, 0.3, Eigen::Vector3d::Zero()},
      {"across-track 0.6 m", 5.0, 0.0, 5.0, 0.6, Eigen::Vector3d::Zero()},
      {"diagonal, yaw 8 deg, roll 1 deg", 7.0, 0.6, 7.6, 0.1, Eigen::Vector3d(1.0, 0.0, 8.0) * kDegree},
      {"back along, yaw 180 deg", 2.0, 0.0, 2.8, 0.3, Eigen::Vector3d(0.0, 0.5, 180.0) * kDegree},
  };
  return pairs;
}

// Every pair that registers is within `bearing_bound` and `rotation_bound` (radians) of the
// truth, and at least `min_registered` of them register.
void ExpectPairsRegisterAccurately(const cv::Mat& photograph, double lighting_change, int min_registered,
                                   double bearing_bound = 1.0 * kDegree, double rotation_bound = 0.5 * kDegree) {
  const survey::World world = BasinBand();
  RenderOptions options;
  options.lighting_change = lighting_change;
  const auto renderer = SurveyRenderer::Create(world, photograph, options);
  ASSERT_TRUE(renderer.ok()) << renderer.status().ToString();
  int registered = 0;
  for (const PairCase& pair : SalientPairs()) {
    SCOPED_TRACE(pair.name);
    RenderedImagery imagery(*renderer, 7);
    const Pose3 a = VehicleAt(world, pair.u_a, pair.v_a), b = VehicleAt(world, pair.u_b, pair.v_b, pair.rpy_b);
    ASSERT_TRUE(imagery.Capture(0, a).ok());
    ASSERT_TRUE(imagery.Capture(1, b).ok());
    const auto registration = imagery.Register(0, 1);
    ASSERT_TRUE(registration.ok()) << registration.status().ToString();
    if (!registration->success) {
      std::printf("  %-32s lighting %.1f: not registered (%s)\n", pair.name, lighting_change,
                  registration->reason.c_str());
      continue;
    }
    ++registered;
    const auto truth = CameraRegistrationFactor::Predict(a, b, world.CameraExtrinsic());
    ASSERT_TRUE(truth.ok());
    const survey::RegistrationError error = survey::CompareRegistrations(*truth, registration->measurement);
    const double bearing = error.bearing, rotation = error.rotation;
    std::printf("  %-32s lighting %.1f: %4d inliers, bearing error %.4f deg, rotation error %.4f deg\n", pair.name,
                lighting_change, registration->inliers, bearing / kDegree, rotation / kDegree);
    EXPECT_LT(bearing, bearing_bound);
    EXPECT_LT(rotation, rotation_bound);
  }
  EXPECT_GE(registered, min_registered);
}

TEST(RenderedImageryTest, RendererHomographyMatchesPinholeProjection) {
  const survey::World world = BasinBand();
  const auto renderer = SurveyRenderer::Create(world, GeneratedPhotograph(640, 480, 3));
  ASSERT_TRUE(renderer.ok()) << renderer.status().ToString();
  const SurveyTexture& texture = (*renderer)->texture();
  const imagery::CameraIntrinsics& K = (*renderer)->intrinsics();
  const Pose3 T_w_v = VehicleAt(world, 4.0, 1.2, Eigen::Vector3d(0.02, -0.03, 0.4));
  const Pose3 T_w_c = T_w_v * world.CameraExtrinsic();
  const Eigen::Matrix3d H = (*renderer)->TextureToImage(T_w_v);
  for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(300, 200), Eigen::Vector2d(480, 260), Eigen::Vector2d(410, 150)}) {
    // The texture pixel's surface point, projected by the pinhole model directly.
    const Eigen::Vector3d X = world.SurfacePoint(texture.origin + pixel / texture.pixels_per_metre);
    const Eigen::Vector3d x_c = T_w_c.rotation.conjugate() * (X - T_w_c.translation);
    ASSERT_GT(x_c.z(), 0.0);
    const Eigen::Vector2d expected(K.fx * x_c.x() / x_c.z() + K.cx, K.fy * x_c.y() / x_c.z() + K.cy);
    const Eigen::Vector3d mapped = H * pixel.homogeneous();
    EXPECT_LT((mapped.hnormalized() - expected).norm(), 1e-9) << "texture pixel " << pixel.transpose();
  }
}

// The hull: a forward camera facing the vertical plane y = 0 from the standoff.
TEST(RenderedImageryTest, HullViewsProjectAndRegister) {
  const survey::World world(*survey::BuiltinScenario("hull-patches"));  // a salient patch over chart u -0.5-2 m, v 1-4 m
  const auto renderer = SurveyRenderer::Create(world, GeneratedPhotograph(1024, 768, 2));
  ASSERT_TRUE(renderer.ok()) << renderer.status().ToString();
  const Pose3 a = VehicleAt(world, 0.5, 2.0), b = VehicleAt(world, 0.5, 2.6, Eigen::Vector3d(0.0, 0.0, 3.0) * kDegree);
  // The image centre sees the hull point straight ahead of the camera.
  const Pose3 T_w_c = a * world.CameraExtrinsic();
  const Eigen::Vector3d axis = T_w_c.rotation * Eigen::Vector3d::UnitZ();
  const double range = -T_w_c.translation.y() / axis.y();
  const Eigen::Vector3d hit = T_w_c.translation + range * axis;
  EXPECT_NEAR(range, world.scenario().standoff, 1e-12);
  const SurveyTexture& texture = (*renderer)->texture();
  const Eigen::Vector2d pixel = (world.MapOf(hit) - texture.origin) * texture.pixels_per_metre;
  const Eigen::Vector3d mapped = (*renderer)->TextureToImage(a) * pixel.homogeneous();
  EXPECT_LT((mapped.hnormalized() - Eigen::Vector2d((*renderer)->intrinsics().cx, (*renderer)->intrinsics().cy)).norm(),
            1e-6);

  RenderedImagery imagery(*renderer, 5);
  ASSERT_TRUE(imagery.Capture(0, a).ok());
  ASSERT_TRUE(imagery.Capture(1, b).ok());
  const auto registration = imagery.Register(0, 1);
  ASSERT_TRUE(registration.ok());
  ASSERT_TRUE(registration->success) << registration->reason;
  const auto truth = CameraRegistrationFactor::Predict(a, b, world.CameraExtrinsic());
  ASSERT_TRUE(truth.ok());
  const survey::RegistrationError error = survey::CompareRegistrations(*truth, registration->measurement);
  EXPECT_LT(error.bearing, 1.0 * kDegree);
  EXPECT_LT(error.rotation, 0.5 * kDegree);
}

// Features from elsewhere than DetectFeatures are checked before they are read.
TEST(RenderedImageryTest, InconsistentFeaturesAreRefused) {
  auto good = imagery::DetectFeatures(GeneratedPhotograph(320, 240, 4), 200);
  ASSERT_TRUE(good.ok());
  ASSERT_GT(good->keypoints.size(), 1u);
  imagery::ImageFeatures missing_rows = *good;
  missing_rows.keypoints.pop_back();
  const imagery::CameraIntrinsics K = imagery::CameraIntrinsics::Guess(320, 240);
  auto refused = imagery::RegisterFeatures(*good, missing_rows, K);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("features b"), std::string::npos) << refused.status().ToString();
  imagery::ImageFeatures wrong_type = *good;
  good->descriptors.convertTo(wrong_type.descriptors, CV_32F);
  refused = imagery::RegisterFeatures(wrong_type, *good, K);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.status().message().find("features a: descriptors"), std::string::npos)
      << refused.status().ToString();
}

TEST(RenderedImageryTest, SalientPairsOfGeneratedTextureRegisterWithinOneDegree) {
  ExpectPairsRegisterAccurately(GeneratedPhotograph(1024, 768, 1), 0.0, 4);
}

TEST(RenderedImageryTest, SalientPairsOfAerialPhotographRegisterWithinOneDegree) {
  OASIS_REQUIRE_SHARED_FILE(aero1, "images/aero1.jpg");
  ExpectPairsRegisterAccurately(*imagery::ReadGrayImage(aero1), 0.0, 4);
}

// Darker images have fewer ORB corners (its corner test has a fixed threshold), so a pair may
// stop registering, and one with few inliers is less exact: the bound is 2° and 1° here.
TEST(RenderedImageryTest, SalientPairsRegisterUnderLightingChange) {
  OASIS_REQUIRE_SHARED_FILE(aero1, "images/aero1.jpg");
  ExpectPairsRegisterAccurately(*imagery::ReadGrayImage(aero1), 0.3, 2, 2.0 * kDegree, 1.0 * kDegree);
}

// Two views of basin-band 1.5 m apart, barely overlapping (keyframes 38 and 215 of a rendered
// survey, seed 2, at their true poses): the homography found between them decomposes into NaN
// rotations and translations. That is no pose, not a NaN bearing passed on to SLAM.
TEST(RenderedImageryTest, AHomographyThatDecomposesIntoNanGivesNoPose) {
  OASIS_REQUIRE_SHARED_FILE(aero1, "images/aero1.jpg");
  const survey::World world = BasinBand();
  const auto renderer = SurveyRenderer::Create(world, *imagery::ReadGrayImage(aero1), RenderOptions());
  ASSERT_TRUE(renderer.ok()) << renderer.status().ToString();
  RenderedImagery imagery(*renderer, 2);
  const Pose3 a(Eigen::Vector3d(1.5946589047644002, 0.60389405349694214, -4.9960793836512885),
                Eigen::Quaterniond(0.99999935412060947, 0.0011279404446858053, 0.00013640444122730541,
                                   3.0042397076284323e-05));
  const Pose3 b(Eigen::Vector3d(0.55223499571935908, 1.627597156324931, -5.094902107492115),
                Eigen::Quaterniond(0.99997710112131288, -0.00486977074171704, -0.00088632459873180976,
                                   -0.0046148666984552828));
  ASSERT_TRUE(imagery.Capture(0, a).ok());
  ASSERT_TRUE(imagery.Capture(1, b).ok());
  const auto registration = imagery.Register(0, 1);
  ASSERT_TRUE(registration.ok()) << registration.status().ToString();
  EXPECT_FALSE(registration->success);
  EXPECT_NE(registration->reason.find("no pose"), std::string::npos) << registration->reason;
  EXPECT_TRUE(std::isfinite(registration->measurement.azimuth));
  EXPECT_TRUE(std::isfinite(registration->measurement.elevation));
}

TEST(RenderedImageryTest, BlurredSurfaceScoresLowerAndDoesNotRegister) {
  OASIS_REQUIRE_SHARED_FILE(aero1, "images/aero1.jpg");
  const survey::World world = BasinBand();  // salient for v < 0.9, background 0.15 beyond
  const auto renderer = SurveyRenderer::Create(world, *imagery::ReadGrayImage(aero1));
  ASSERT_TRUE(renderer.ok()) << renderer.status().ToString();
  double salient_sum = 0.0, blurred_sum = 0.0;
  int blurred_registered = 0;
  const std::vector<double> us = {2.0, 4.0, 6.0, 8.0};
  for (const double u : us) {
    RenderedImagery salient(*renderer, 1), blurred(*renderer, 1);
    const auto s = salient.Capture(0, VehicleAt(world, u, 0.0));
    const auto b = blurred.Capture(0, VehicleAt(world, u, 3.0));
    ASSERT_TRUE(s.ok() && b.ok());
    salient_sum += *s;
    blurred_sum += *b;
    ASSERT_TRUE(blurred.Capture(1, VehicleAt(world, u, 3.6)).ok());
    const auto registration = blurred.Register(0, 1);
    ASSERT_TRUE(registration.ok());
    blurred_registered += registration->success;
    std::printf("  u = %.0f: S_L salient %.3f, blurred %.3f; blurred pair %s (%s)\n", u, *s, *b,
                registration->success ? "registered" : "not registered", registration->reason.c_str());
  }
  EXPECT_LT(blurred_sum, salient_sum - 0.05 * us.size());
  EXPECT_EQ(blurred_registered, 0);
}

TEST(RenderedImageryTest, ImagesThatDoNotOverlapDoNotRegister) {
  const survey::World world = BasinBand();
  const auto renderer = SurveyRenderer::Create(world, GeneratedPhotograph(1024, 768, 1));
  ASSERT_TRUE(renderer.ok());
  RenderedImagery imagery(*renderer, 1);
  ASSERT_TRUE(imagery.Capture(0, VehicleAt(world, 1.0, 0.0)).ok());
  ASSERT_TRUE(imagery.Capture(1, VehicleAt(world, 8.0, 0.0)).ok());
  const auto registration = imagery.Register(0, 1);
  ASSERT_TRUE(registration.ok());
  EXPECT_FALSE(registration->success);
  EXPECT_FALSE(registration->reason.empty());
}

TEST(RenderedImageryTest, BadInputIsRefusedByName) {
  const survey::World world = BasinBand();
  const auto empty = SurveyRenderer::Create(world, cv::Mat());
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.status().message().find("photograph is empty"), std::string::npos) << empty.status().ToString();
  RenderOptions options;
  options.lighting_change = 1.5;
  const auto bad = SurveyRenderer::Create(world, GeneratedPhotograph(64, 64, 1), options);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("lighting_change must be in [0, 1], got 1.5"), std::string::npos)
      << bad.status().ToString();
  options = RenderOptions();
  options.texture.blur_sigma = 0.0;
  const auto blur = SurveyRenderer::Create(world, GeneratedPhotograph(64, 64, 1), options);
  ASSERT_FALSE(blur.ok());
  EXPECT_NE(blur.status().message().find("blur_sigma"), std::string::npos) << blur.status().ToString();
  const auto huge = MakeSurveyTexture(world, GeneratedPhotograph(64, 64, 1), Eigen::Vector2d(0, 0),
                                      Eigen::Vector2d(1e4, 1e4), 100.0);
  ASSERT_FALSE(huge.ok());
  EXPECT_NE(huge.status().message().find("64 megapixels"), std::string::npos) << huge.status().ToString();

  const auto renderer = SurveyRenderer::Create(world, GeneratedPhotograph(256, 256, 1));
  ASSERT_TRUE(renderer.ok());
  RenderedImagery imagery(*renderer, 1);
  EXPECT_FALSE(imagery.Capture(3, VehicleAt(world, 1.0, 0.0)).ok());  // out of order
  ASSERT_TRUE(imagery.Capture(0, VehicleAt(world, 1.0, 0.0)).ok());
  const auto missing = imagery.Register(0, 5);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("keyframe 5 has no image"), std::string::npos)
      << missing.status().ToString();
}

}  // namespace
}  // namespace oasis::rendered_survey
