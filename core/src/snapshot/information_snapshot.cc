#include "oasis/core/information_snapshot.h"

#include <string>

namespace oasis {

StatusOr<int> InformationSnapshot::IndexOf(NodeId id) const {
  const auto it = index_of_.find(id);
  if (it == index_of_.end()) {
    return NotFoundError("node " + std::to_string(id) + " is not in the snapshot");
  }
  return it->second;
}

Matrix6d InformationSnapshot::InformationBlock(int i, int j) const {
  const int row_begin = tangent_offset(i);
  const int row_end = row_begin + kPoseTangentSize;
  Matrix6d block = Matrix6d::Zero();
  for (int c = 0; c < kPoseTangentSize; ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(information_, tangent_offset(j) + c); it;
         ++it) {
      if (it.row() >= row_end) break;  // rows are sorted
      if (it.row() >= row_begin) block(it.row() - row_begin, c) = it.value();
    }
  }
  return block;
}

}  // namespace oasis
