// oasis_register: two-view registration of two images (README.md at the top: Programs).
//
//   oasis_register --a=IMG --b=IMG [--fx= --fy= --cx= --cy=] --model=essential|homography [--json=OUT]
//
// Prints and writes `success`, `inliers`, `matches`; when a pose was found (essential, or the
// homography's decomposition) `azimuth`, `elevation`, `roll`, `pitch`, `yaw` (rad: camera b's
// baseline direction and rotation in camera a) and `covariance` (5×5 row-major, rough); for
// homography `homography` (3×3 row-major, a's pixels to b's). RANSAC's threshold is 1.5 px for
// essential and 3 px for homography. Without intrinsics, f = the larger image side and the
// principal point at the centre. Exit codes: 0 ran (registered or not), 1 bad
// input (a missing or unreadable image, different sizes, bad intrinsics or flags).
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdio>

#include "oasis/base/so3.h"
#include "oasis/support/json_writer.h"
#include "oasis/imagery/image_saliency.h"
#include "oasis/imagery/two_view_registration.h"
#include "oasis/support/program.h"

DEFINE_string(a, "", "first image");
DEFINE_string(b, "", "second image");
DEFINE_double(fx, 0.0, "focal length x, pixels (0: guess)");
DEFINE_double(fy, 0.0, "focal length y, pixels (0: guess)");
DEFINE_double(cx, -1.0, "principal point x, pixels (-1: guess)");
DEFINE_double(cy, -1.0, "principal point y, pixels (-1: guess)");
DEFINE_string(model, "essential", "essential or homography");
DEFINE_string(json, "", "write the result here");

namespace {


}  // namespace

int main(int argc, char** argv) {
  oasis::InitProgram(&argc, &argv, "oasis_register --a=IMG --b=IMG --model=essential|homography [--json=OUT]");
  using namespace oasis::imagery;
  if (FLAGS_a.empty() || FLAGS_b.empty()) return FailProgram(oasis::InvalidArgumentError("--a and --b are required"));
  const auto model = ParseRegistrationModel(FLAGS_model);
  if (!model.ok()) return FailProgram(model.status().WithContext("--model"));
  const auto a = ReadGrayImage(FLAGS_a);
  if (!a.ok()) return FailProgram(a.status());
  const auto b = ReadGrayImage(FLAGS_b);
  if (!b.ok()) return FailProgram(b.status());
  CameraIntrinsics intrinsics = CameraIntrinsics::Guess(a->cols, a->rows);
  if (FLAGS_fx != 0.0) intrinsics.fx = FLAGS_fx;
  if (FLAGS_fy != 0.0) intrinsics.fy = FLAGS_fy;
  if (FLAGS_cx != -1.0) intrinsics.cx = FLAGS_cx;
  if (FLAGS_cy != -1.0) intrinsics.cy = FLAGS_cy;
  RegistrationOptions options;
  options.model = *model;
  if (options.model == RegistrationModel::kHomography) options.ransac_pixels = 3.0;
  const auto result = RegisterImages(*a, *b, intrinsics, options);
  if (!result.ok()) return FailProgram(result.status());

  oasis::JsonWriter json;
  json.BeginObject().Key("model").String(ToString(options.model)).Key("success").Bool(result->success)
      .Key("matches").Int(result->matches).Key("inliers").Int(result->inliers);
  if (!result->success) json.Key("reason").String(result->reason);
  std::printf("%s: %s, %d inliers of %d matches\n", ToString(options.model),
              result->success ? "registered" : ("not registered (" + result->reason + ")").c_str(),
              result->inliers, result->matches);
  // The 5-DOF measurement: from the essential matrix, or from the homography's decomposition
  // when one keeps the points in front of both cameras.
  if (result->pose_found) {
    const Eigen::Vector3d rpy = oasis::RollPitchYaw(result->R_ca_cb.toRotationMatrix());
    json.Key("azimuth").Double(result->azimuth).Key("elevation").Double(result->elevation)
        .Key("roll").Double(rpy.x()).Key("pitch").Double(rpy.y()).Key("yaw").Double(rpy.z());
    json.Key("covariance").BeginArray();
    for (int k = 0; k < 25; ++k) json.Double(result->covariance(k / 5, k % 5));
    json.EndArray();
    std::printf("azimuth %.4f elevation %.4f roll %.4f pitch %.4f yaw %.4f (rad)\n", result->azimuth,
                result->elevation, rpy.x(), rpy.y(), rpy.z());
  }
  if (options.model == RegistrationModel::kHomography) {
    json.Key("homography").BeginArray();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) json.Double(result->homography(r, c));
    }
    json.EndArray();
  }
  json.EndObject();
  if (!FLAGS_json.empty()) {
    const oasis::Status written = json.WriteFile(FLAGS_json);
    if (!written.ok()) return FailProgram(written);
  }
  return 0;
}
