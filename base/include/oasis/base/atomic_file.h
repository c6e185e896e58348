// Writing result files whole or not at all: the contents go to "<path>.tmp.<pid>" and are renamed
// onto `path` only once fully written, so a failure never leaves a partial result behind.
#pragma once

#include <string>

#include "oasis/base/status.h"

namespace oasis {

// Unavailable names the path and the reason when the file cannot be written.
Status WriteFileAtomically(const std::string& path, const std::string& contents);

}  // namespace oasis
