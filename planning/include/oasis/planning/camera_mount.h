// The camera mountings of the survey vehicles, as vehicle-to-camera extrinsics T_v_c (camera
// frame: z the optical axis, x right, y down; docs/conventions.md).
//   down:    looking at the seafloor: optical axis along the vehicle's −z (a rotation of π about x)
//   forward: looking ahead (at a hull the vehicle faces): optical axis along the vehicle's +x,
//            image x along −y, image y along −z
#pragma once

#include <string>

#include "oasis/core/pose3.h"
#include "oasis/core/status.h"

namespace oasis {

enum class CameraMount { kDown, kForward };

// Parses "down" or "forward"; InvalidArgument names the text.
StatusOr<CameraMount> ParseCameraMount(const std::string& name);
Pose3 CameraExtrinsic(CameraMount mount);

}  // namespace oasis
