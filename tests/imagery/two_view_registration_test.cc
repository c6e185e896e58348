// Two-view registration on the shared real images (skipped without ../shared): the graffiti pair's
// homography against its ground truth, the Leuven pair's essential registration, and bad input.
#include "oasis/imagery/two_view_registration.h"

#include <gtest/gtest.h>

#include <opencv2/core/persistence.hpp>
#include <opencv2/imgproc.hpp>

#include "oasis/imagery/image_saliency.h"
#include "testing/shared_data.h"

namespace oasis::imagery {
namespace {

cv::Mat ReadOrDie(const std::string& path) {
  auto image = ReadGrayImage(path);
  EXPECT_TRUE(image.ok()) << image.status().ToString();
  return image.ok() ? *image : cv::Mat();
}

// graf1 → graf3 within 2 px of H1to3p over a 20 px grid of graf1.
TEST(TwoViewRegistrationTest, GraffitiHomographyIsWithinTwoPixelsOfTheGroundTruth) {
  OASIS_REQUIRE_SHARED_FILE(graf1, "images/graf1.png");
  OASIS_REQUIRE_SHARED_FILE(graf3, "images/graf3.png");
  OASIS_REQUIRE_SHARED_FILE(truth_file, "images/H1to3p.xml");
  const cv::Mat a = ReadOrDie(graf1), b = ReadOrDie(graf3);
  cv::FileStorage storage(truth_file, cv::FileStorage::READ);
  cv::Mat truth;
  storage["H13"] >> truth;
  ASSERT_EQ(truth.rows, 3);
  RegistrationOptions options;
  options.model = RegistrationModel::kHomography;
  options.ransac_pixels = 3.0;
  auto registered = RegisterImages(a, b, CameraIntrinsics::Guess(a.cols, a.rows), options);
  ASSERT_TRUE(registered.ok()) << registered.status().ToString();
  ASSERT_TRUE(registered->success) << registered->reason;
  Eigen::Matrix3d H_true;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) H_true(r, c) = truth.at<double>(r, c);
  }
  double worst = 0.0;
  for (int y = 0; y < a.rows; y += 20) {
    for (int x = 0; x < a.cols; x += 20) {
      const Eigen::Vector3d p(x, y, 1.0);
      const Eigen::Vector3d q = registered->homography * p, q_true = H_true * p;
      worst = std::max(worst, (q.hnormalized() - q_true.hnormalized()).norm());
    }
  }
  EXPECT_LT(worst, 2.0) << registered->inliers << " inliers";
  RecordProperty("worst_pixels", std::to_string(worst));
}

TEST(TwoViewRegistrationTest, LeuvenPairRegistersWithItsIntrinsics) {
  OASIS_REQUIRE_SHARED_FILE(leuven_a, "images/leuvenA.jpg");
  OASIS_REQUIRE_SHARED_FILE(leuven_b, "images/leuvenB.jpg");
  const CameraIntrinsics intrinsics{651.446, 653.735, 376.275, 280.111};
  auto registered = RegisterImages(ReadOrDie(leuven_a), ReadOrDie(leuven_b), intrinsics);
  ASSERT_TRUE(registered.ok()) << registered.status().ToString();
  EXPECT_TRUE(registered->success) << registered->reason;
  EXPECT_GE(registered->inliers, 50);
  EXPECT_TRUE(registered->pose_found);
}

TEST(TwoViewRegistrationTest, BadInputIsRefusedNamingIt) {
  const cv::Mat a(240, 320, CV_8U, cv::Scalar(0)), b(200, 320, CV_8U, cv::Scalar(0));
  const CameraIntrinsics guess = CameraIntrinsics::Guess(320, 240);
  auto sizes = RegisterImages(a, b, guess);
  EXPECT_EQ(sizes.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(sizes.status().message().find("320x240"), std::string::npos) << sizes.status().ToString();
  EXPECT_NE(sizes.status().message().find("320x200"), std::string::npos) << sizes.status().ToString();
  auto empty = RegisterImages(cv::Mat(), a, guess);
  EXPECT_EQ(empty.status().code(), StatusCode::kInvalidArgument);
  CameraIntrinsics bad = guess;
  bad.fx = -1.0;
  auto intrinsics = RegisterImages(a, a, bad);
  EXPECT_EQ(intrinsics.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(intrinsics.status().message().find("fx"), std::string::npos) << intrinsics.status().ToString();
  bad = guess;
  bad.cy = 1000.0;
  EXPECT_NE(RegisterImages(a, a, bad).status().message().find("cy"), std::string::npos);
  auto missing = ReadGrayImage("/nonexistent/picture.png");
  EXPECT_EQ(missing.status().code(), StatusCode::kNotFound);
  EXPECT_NE(missing.status().message().find("/nonexistent/picture.png"), std::string::npos);
}

// Featureless images, and images of different places, register unsuccessfully, with a reason.
TEST(TwoViewRegistrationTest, ImagesThatDoNotOverlapFailCleanly) {
  const cv::Mat flat(240, 320, CV_8U, cv::Scalar(128));
  auto featureless = RegisterImages(flat, flat, CameraIntrinsics::Guess(320, 240));
  ASSERT_TRUE(featureless.ok());
  EXPECT_FALSE(featureless->success);
  EXPECT_NE(featureless->reason.find("too few matches"), std::string::npos) << featureless->reason;

  cv::Mat noise_a(240, 320, CV_8U), noise_b(240, 320, CV_8U);
  cv::theRNG().state = 7;
  cv::randu(noise_a, 0, 255);
  cv::randu(noise_b, 0, 255);
  cv::GaussianBlur(noise_a, noise_a, cv::Size(0, 0), 1.5);
  cv::GaussianBlur(noise_b, noise_b, cv::Size(0, 0), 1.5);
  auto unrelated = RegisterImages(noise_a, noise_b, CameraIntrinsics::Guess(320, 240));
  ASSERT_TRUE(unrelated.ok());
  EXPECT_FALSE(unrelated->success) << unrelated->inliers << " inliers";
}

}  // namespace
}  // namespace oasis::imagery
