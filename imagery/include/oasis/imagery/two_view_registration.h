// Two-view registration of calibrated images (METHOD §1): ORB features matched with Lowe's ratio
// test, then either
//   essential   5-point RANSAC (cv::findEssentialMat) and pose recovery (cv::recoverPose): the
//               5-DOF measurement of the factor — the baseline's azimuth and elevation in camera
//               a, and the rotation R_ca_cb (docs/conventions.md) — with a covariance estimate;
//   homography  a planar scene (cv::findHomography, RANSAC): H mapping image a's pixels to b's,
//               and the same 5-DOF measurement from its decomposition (cv::decomposeHomographyMat)
//               — of the solutions that keep the points in front of both cameras, the one whose
//               plane normal is closest to camera a's optical axis (a survey camera looks at the
//               seafloor or hull face-on). Use it for planar surfaces: there the 5-point solver
//               has two exact solutions and RANSAC may keep the wrong one.
// Success is decided by the RANSAC inliers. Images that do not overlap (too few matches or
// inliers) give success = false with the reason; bad input gives an error naming it.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "oasis/base/status.h"

namespace oasis::imagery {

struct CameraIntrinsics {
  double fx = 0.0, fy = 0.0, cx = 0.0, cy = 0.0;  // pixels
  // InvalidArgument naming the field: focal lengths must be > 0 and finite, the principal point
  // inside a width × height image.
  Status Validate(int width, int height) const;
  // A guess for an uncalibrated image: f = the larger side, principal point at the centre.
  static CameraIntrinsics Guess(int width, int height);
};

enum class RegistrationModel { kEssential, kHomography };
const char* ToString(RegistrationModel model);
StatusOr<RegistrationModel> ParseRegistrationModel(const std::string& name);  // "essential" | "homography"

struct RegistrationOptions {
  RegistrationModel model = RegistrationModel::kEssential;
  int max_features = 3000;        // ORB keypoints per image, ≥ 8
  double ratio = 0.8;             // Lowe's ratio test, (0, 1)
  double ransac_pixels = 1.5;     // inlier threshold, pixels, > 0
  int min_inliers = 30;           // success needs at least this many, ≥ 5
  Status Validate() const;        // names the field
};

struct TwoViewRegistration {
  bool success = false;
  std::string reason;             // why not, when unsuccessful
  int matches = 0;                // after the ratio test
  int inliers = 0;
  // The measurement, valid when pose_found: the essential matrix gave a pose, or (homography) a
  // decomposition kept the points in front of both cameras with a parallax |t|/d ≥ 0.05 (the
  // baseline over the distance to the plane; less makes the bearing mostly noise).
  bool pose_found = false;
  double azimuth = 0.0, elevation = 0.0;
  Eigen::Quaterniond R_ca_cb = Eigen::Quaterniond::Identity();
  // A rough estimate of its covariance (azimuth, elevation, rotation vector), rad²: RANSAC's
  // pixel threshold over the focal length, averaged down by the inliers (oasis_register prints it).
  Eigen::Matrix<double, 5, 5> covariance = Eigen::Matrix<double, 5, 5>::Zero();
  // Homography: image a → image b, pixels.
  Eigen::Matrix3d homography = Eigen::Matrix3d::Identity();
};

// An image's ORB keypoints and descriptors, detected once and registered many times.
struct ImageFeatures {
  cv::Size image_size;
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // one 32-byte row per keypoint
};

// Detects up to `max_features` ORB features (≥ 1) in an 8-bit grayscale or colour image. With
// `subpixel` each keypoint is moved to its corner's sub-pixel position (cv::cornerSubPix, 7 × 7
// window): ORB's keypoints on coarse pyramid levels are only as exact as their level's pixels,
// and a bearing from a short baseline needs better. InvalidArgument for an empty or non-8-bit
// image.
StatusOr<ImageFeatures> DetectFeatures(const cv::Mat& image, int max_features, bool subpixel = false);

// Registers image b against image a (8-bit, grayscale or colour, the same size). InvalidArgument
// for empty images, different sizes, invalid intrinsics or options (naming what is wrong).
StatusOr<TwoViewRegistration> RegisterImages(const cv::Mat& a, const cv::Mat& b,
                                             const CameraIntrinsics& intrinsics,
                                             const RegistrationOptions& options = {});
// The same from features detected beforehand (options.max_features is then not used).
StatusOr<TwoViewRegistration> RegisterFeatures(const ImageFeatures& a, const ImageFeatures& b,
                                               const CameraIntrinsics& intrinsics,
                                               const RegistrationOptions& options = {});

}  // namespace oasis::imagery
