#include "oasis/imagery/two_view_registration.h"

#include <cmath>
#include <sstream>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace oasis::imagery {
namespace {

Status Invalid(const std::string& field, double value, const std::string& rule) {
  std::ostringstream message;
  message << field << " must be " << rule << ", got " << value;
  return InvalidArgumentError(message.str());
}

cv::Mat Gray(const cv::Mat& image) {
  if (image.channels() != 3) return image;
  cv::Mat gray;
  cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  return gray;
}

// Matches of a to b that pass the ratio test, as pixel pairs.
void Match(const ImageFeatures& a, const ImageFeatures& b, double ratio,
           std::vector<cv::Point2f>* points_a, std::vector<cv::Point2f>* points_b) {
  if (a.descriptors.rows < 2 || b.descriptors.rows < 2) return;
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(a.descriptors, b.descriptors, knn, 2);
  for (const std::vector<cv::DMatch>& pair : knn) {
    if (pair.size() == 2 && pair[0].distance < ratio * pair[1].distance) {
      points_a->push_back(a.keypoints[pair[0].queryIdx].pt);
      points_b->push_back(b.keypoints[pair[0].trainIdx].pt);
    }
  }
}

// Features made elsewhere than DetectFeatures must still be what Match reads.
Status CheckFeatures(const ImageFeatures& features, const char* which) {
  const std::string name = std::string("features ") + which;
  if (features.image_size.width <= 0 || features.image_size.height <= 0) {
    return InvalidArgumentError(name + ": image size must be positive, got " + std::to_string(features.image_size.width) +
                                "x" + std::to_string(features.image_size.height));
  }
  const cv::Mat& d = features.descriptors;
  if (!d.empty() && (d.type() != CV_8UC1 || d.cols != 32)) {
    return InvalidArgumentError(name + ": descriptors must be 32-byte ORB rows (CV_8UC1, 32 columns), got type " +
                                std::to_string(d.type()) + " with " + std::to_string(d.cols) + " columns");
  }
  if (static_cast<size_t>(d.rows) != features.keypoints.size()) {
    return InvalidArgumentError(name + ": " + std::to_string(features.keypoints.size()) + " keypoints but " +
                                std::to_string(d.rows) + " descriptor rows");
  }
  return Status::Ok();
}

// The 5-DOF measurement from the relative pose x_b = R x_a + t: camera b's centre in camera a is
// −Rᵀt, its rotation Rᵀ. A pose with a non-finite entry (OpenCV's decompositions of a degenerate
// matrix) is no pose: pose_found stays false.
void SetRelativePose(const cv::Mat& R, const cv::Mat& t, TwoViewRegistration* result) {
  if (R.empty() || t.empty() || !cv::checkRange(R) || !cv::checkRange(t)) return;
  Eigen::Matrix3d R_b_a;
  Eigen::Vector3d t_b;
  for (int r = 0; r < 3; ++r) {
    t_b(r) = t.at<double>(r);
    for (int c = 0; c < 3; ++c) R_b_a(r, c) = R.at<double>(r, c);
  }
  const Eigen::Vector3d baseline = -R_b_a.transpose() * t_b;
  result->azimuth = std::atan2(baseline.y(), baseline.x());
  result->elevation = std::atan2(baseline.z(), std::hypot(baseline.x(), baseline.y()));
  result->R_ca_cb = Eigen::Quaterniond(R_b_a.transpose()).normalized();
  result->pose_found = true;
}

// The decomposition's translation is t/d, the baseline over the distance to the plane: below this
// (5 cm from 1 m) the bearing is mostly noise (our choice).
constexpr double kMinimumParallax = 0.05;

// A planar scene: H = K (R + t nᵀ/d) K⁻¹ has up to four decompositions; those that keep the
// inliers in front of both cameras leave two, the true one and one whose plane normal swings
// toward the baseline. A survey camera looks at the surface face-on, so the one with the normal
// closest to the optical axis is taken.
void SetPoseFromHomography(const cv::Mat& H, const cv::Matx33d& K, const std::vector<cv::Point2f>& points_a,
                           const std::vector<cv::Point2f>& points_b, TwoViewRegistration* result) {
  std::vector<cv::Mat> rotations, translations, normals;
  cv::decomposeHomographyMat(H, K, rotations, translations, normals);
  std::vector<cv::Point2f> normalized_a, normalized_b;
  cv::undistortPoints(points_a, normalized_a, K, cv::noArray());
  cv::undistortPoints(points_b, normalized_b, K, cv::noArray());
  std::vector<int> visible;
  cv::filterHomographyDecompByVisibleRefpoints(rotations, normals, normalized_a, normalized_b, visible);
  int best = -1;
  for (const int k : visible) {
    // Too little baseline for a bearing, or not finite (a degenerate H decomposes into NaN).
    if (!cv::checkRange(rotations[k]) || !(cv::norm(translations[k]) >= kMinimumParallax)) continue;
    if (best < 0 || std::abs(normals[k].at<double>(2)) > std::abs(normals[best].at<double>(2))) best = k;
  }
  if (best >= 0) SetRelativePose(rotations[best], translations[best], result);
}

}  // namespace

Status CameraIntrinsics::Validate(int width, int height) const {
  if (!(fx > 0.0 && std::isfinite(fx))) return Invalid("intrinsics fx", fx, "> 0");
  if (!(fy > 0.0 && std::isfinite(fy))) return Invalid("intrinsics fy", fy, "> 0");
  if (!(cx >= 0.0 && cx <= width)) return Invalid("intrinsics cx", cx, "in [0, " + std::to_string(width) + "]");
  if (!(cy >= 0.0 && cy <= height)) return Invalid("intrinsics cy", cy, "in [0, " + std::to_string(height) + "]");
  return Status::Ok();
}

CameraIntrinsics CameraIntrinsics::Guess(int width, int height) {
  const double f = std::max(width, height);
  return CameraIntrinsics{f, f, 0.5 * width, 0.5 * height};
}

const char* ToString(RegistrationModel model) {
  return model == RegistrationModel::kEssential ? "essential" : "homography";
}

StatusOr<RegistrationModel> ParseRegistrationModel(const std::string& name) {
  if (name == "essential") return RegistrationModel::kEssential;
  if (name == "homography") return RegistrationModel::kHomography;
  return InvalidArgumentError("registration model '" + name + "' is not essential or homography");
}

Status RegistrationOptions::Validate() const {
  if (max_features < 8) return Invalid("RegistrationOptions.max_features", max_features, ">= 8");
  if (!(ratio > 0.0 && ratio < 1.0)) return Invalid("RegistrationOptions.ratio", ratio, "in (0, 1)");
  if (!(ransac_pixels > 0.0)) return Invalid("RegistrationOptions.ransac_pixels", ransac_pixels, "> 0");
  if (min_inliers < 5) return Invalid("RegistrationOptions.min_inliers", min_inliers, ">= 5");
  return Status::Ok();
}

StatusOr<ImageFeatures> DetectFeatures(const cv::Mat& image, int max_features, bool subpixel) {
  if (image.empty()) return InvalidArgumentError("the image is empty");
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3)) {
    return InvalidArgumentError("the image must be 8-bit grayscale or colour, got OpenCV depth " +
                                std::to_string(image.depth()) + " with " + std::to_string(image.channels()) +
                                " channels");
  }
  if (max_features < 1) return Invalid("max_features", max_features, ">= 1");
  ImageFeatures features;
  features.image_size = image.size();
  const cv::Mat gray = Gray(image);
  cv::ORB::create(max_features)->detectAndCompute(gray, cv::noArray(), features.keypoints, features.descriptors);
  if (subpixel && !features.keypoints.empty()) {
    std::vector<cv::Point2f> corners;
    for (const cv::KeyPoint& keypoint : features.keypoints) corners.push_back(keypoint.pt);
    cv::cornerSubPix(gray, corners, cv::Size(3, 3), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 20, 0.01));
    for (size_t k = 0; k < corners.size(); ++k) features.keypoints[k].pt = corners[k];
  }
  return features;
}

StatusOr<TwoViewRegistration> RegisterImages(const cv::Mat& a, const cv::Mat& b,
                                             const CameraIntrinsics& intrinsics,
                                             const RegistrationOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());  // before detecting: max_features
  StatusOr<ImageFeatures> features_a = DetectFeatures(a, options.max_features);
  if (!features_a.ok()) return features_a.status().WithContext("image a");
  StatusOr<ImageFeatures> features_b = DetectFeatures(b, options.max_features);
  if (!features_b.ok()) return features_b.status().WithContext("image b");
  return RegisterFeatures(*features_a, *features_b, intrinsics, options);
}

StatusOr<TwoViewRegistration> RegisterFeatures(const ImageFeatures& a, const ImageFeatures& b,
                                               const CameraIntrinsics& intrinsics,
                                               const RegistrationOptions& options) {
  OASIS_RETURN_IF_ERROR(options.Validate());
  OASIS_RETURN_IF_ERROR(CheckFeatures(a, "a"));
  OASIS_RETURN_IF_ERROR(CheckFeatures(b, "b"));
  if (a.image_size != b.image_size) {
    std::ostringstream message;
    message << "images of different sizes: a is " << a.image_size.width << "x" << a.image_size.height
            << ", b is " << b.image_size.width << "x" << b.image_size.height;
    return InvalidArgumentError(message.str());
  }
  OASIS_RETURN_IF_ERROR(intrinsics.Validate(a.image_size.width, a.image_size.height));

  TwoViewRegistration result;
  std::vector<cv::Point2f> points_a, points_b;
  Match(a, b, options.ratio, &points_a, &points_b);
  result.matches = static_cast<int>(points_a.size());
  if (result.matches < options.min_inliers) {
    result.reason = "too few matches: " + std::to_string(result.matches) + " (need " +
                    std::to_string(options.min_inliers) + ")";
    return result;
  }
  cv::Mat inlier_mask;
  const cv::Matx33d K(intrinsics.fx, 0, intrinsics.cx, 0, intrinsics.fy, intrinsics.cy, 0, 0, 1);
  if (options.model == RegistrationModel::kHomography) {
    cv::Mat H = cv::findHomography(points_a, points_b, cv::RANSAC, options.ransac_pixels, inlier_mask);
    if (!H.empty()) {
      result.inliers = cv::countNonZero(inlier_mask);
      // Refit to the inliers within a third of the threshold (least squares + LM), then decompose.
      std::vector<cv::Point2f> mapped, close_a, close_b;
      cv::perspectiveTransform(points_a, mapped, H);
      for (size_t k = 0; k < points_a.size(); ++k) {
        if (cv::norm(mapped[k] - points_b[k]) < options.ransac_pixels / 3.0) {
          close_a.push_back(points_a[k]);
          close_b.push_back(points_b[k]);
        }
      }
      // The refit can fail (an empty matrix, e.g. for nearly collinear inliers): keep RANSAC's H.
      if (static_cast<int>(close_a.size()) >= options.min_inliers) {
        const cv::Mat refit = cv::findHomography(close_a, close_b, 0);
        if (!refit.empty()) H = refit;
      }
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) result.homography(r, c) = H.at<double>(r, c);
      }
      if (!close_a.empty()) SetPoseFromHomography(H, K, close_a, close_b, &result);
    }
  } else {
    const cv::Mat E = cv::findEssentialMat(points_a, points_b, K, cv::RANSAC, 0.999, options.ransac_pixels,
                                           inlier_mask);
    if (E.rows == 3 && E.cols == 3) {
      cv::Mat R, t;
      result.inliers = cv::recoverPose(E, points_a, points_b, K, R, t, inlier_mask);
      SetRelativePose(R, t, &result);
    }
  }
  // An estimate: RANSAC's pixel threshold over the focal length, averaged down by the inliers.
  const double sigma = options.ransac_pixels / std::sqrt(intrinsics.fx * intrinsics.fy) /
                       std::sqrt(std::max(result.inliers, 1));
  result.covariance = Eigen::Matrix<double, 5, 5>::Identity() * (sigma * sigma);
  result.covariance.topLeftCorner<2, 2>() *= 4.0;  // the bearing is the weaker part
  result.success = result.inliers >= options.min_inliers;
  if (!result.success) {
    result.reason = "too few inliers: " + std::to_string(result.inliers) + " of " +
                    std::to_string(result.matches) + " matches (need " + std::to_string(options.min_inliers) + ")";
  }
  return result;
}

}  // namespace oasis::imagery
