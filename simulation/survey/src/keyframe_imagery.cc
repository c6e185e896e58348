#include "oasis/survey/keyframe_imagery.h"

#include <algorithm>
#include <cmath>

namespace oasis::survey {
namespace {

Eigen::Vector3d BaselineDirection(const CameraRegistrationMeasurement& m) {
  return Eigen::Vector3d(std::cos(m.elevation) * std::cos(m.azimuth), std::cos(m.elevation) * std::sin(m.azimuth),
                         std::sin(m.elevation));
}

}  // namespace

RegistrationError CompareRegistrations(const CameraRegistrationMeasurement& a,
                                       const CameraRegistrationMeasurement& b) {
  RegistrationError error;
  error.bearing = std::acos(std::clamp(BaselineDirection(a).dot(BaselineDirection(b)), -1.0, 1.0));
  error.rotation = a.R_ca_cb.angularDistance(b.R_ca_cb);
  return error;
}

}  // namespace oasis::survey
