// The camera mountings of the survey vehicles, as vehicle-to-camera extrinsics T_v_c (camera
// frame: z the optical axis, x right, y down; docs/conventions.md).
//   down:    looking at the seafloor: optical axis along the vehicle's −z (a rotation of π about x)
//   forward: looking ahead (at a hull the vehicle faces): optical axis along the vehicle's +x,
//            image x along −y, image y along −z
#pragma once

#include <string_view>

#include "oasis/base/pose3.h"
#include "oasis/base/status.h"

namespace oasis {

enum class CameraMount { kDown, kForward };

// "down" / "forward", and back: InvalidArgument naming the text.
const char* ToString(CameraMount mount);
StatusOr<CameraMount> ParseCameraMount(std::string_view text);
Pose3 CameraExtrinsic(CameraMount mount);

}  // namespace oasis
