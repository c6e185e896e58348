// Node identifiers: the caller's own ids (g2o vertex ids, keyframe numbers), any int64 value.
#pragma once

#include <cstdint>

namespace oasis {

using NodeId = std::int64_t;

}  // namespace oasis
