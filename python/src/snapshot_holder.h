// InformationSnapshot crosses as std::shared_ptr<InformationSnapshot> (pybind11 holds no pointer
// to const); the binding exposes its const members only, so the snapshot stays immutable.
#pragma once

#include <memory>

#include "oasis/core/information_snapshot.h"

namespace oasis::python {

using SnapshotHolder = std::shared_ptr<InformationSnapshot>;

inline SnapshotHolder MutableSnapshot(std::shared_ptr<const InformationSnapshot> snapshot) {
  return std::const_pointer_cast<InformationSnapshot>(std::move(snapshot));
}

}  // namespace oasis::python
