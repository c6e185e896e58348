// KeyframeImagery: the camera of a simulated survey when saliency and registrations come from
// images (oasis_compare --imagery=rendered) instead of the synthetic model (World's saliency map
// plus noise, its registration-probability model and the true 5-DOF relation plus noise).
//
// The simulator captures every keyframe's image from the vehicle's true pose and asks for the
// registrations SLAM proposes; what comes back is all SLAM sees. The implementation with
// OpenCV-rendered images is oasis::rendered_survey
// (simulation/rendered/include/oasis/rendered_survey/rendered_imagery.h).
#pragma once

#include <memory>
#include <string>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"
#include "oasis/base/node_id.h"
#include "oasis/factors/camera_registration_factor.h"
#include "oasis/survey/survey_result.h"

namespace oasis::survey {

struct KeyframeRegistration {
  bool success = false;
  std::string reason;  // why not, when unsuccessful
  int inliers = 0;
  CameraRegistrationMeasurement measurement;  // camera `current` against camera `target`
};

// How far apart two measurements of a registration are: the angle between their baseline
// directions and the angle of the rotation between their R_ca_cb, radians.
struct RegistrationError {
  double bearing = 0.0;
  double rotation = 0.0;
};
RegistrationError CompareRegistrations(const CameraRegistrationMeasurement& a,
                                       const CameraRegistrationMeasurement& b);

class KeyframeImagery {
 public:
  virtual ~KeyframeImagery() = default;
  virtual const char* name() const = 0;
  // Takes keyframe `id`'s image from the true vehicle pose T_w_v and returns its local saliency
  // S_L. Ids are captured in order 0, 1, 2, …
  virtual StatusOr<double> Capture(NodeId id, const Pose3& T_w_v) = 0;
  // Registers the image of keyframe `current` against that of `target` (both captured).
  virtual StatusOr<KeyframeRegistration> Register(NodeId target, NodeId current) = 0;
  virtual ImageryTimings timings() const = 0;
};

}  // namespace oasis::survey
