#include "oasis/planning/candidate_tree.h"

#include <algorithm>

namespace oasis {

std::vector<int> CandidateTree::EdgesOf(int c) const {
  std::vector<int> edges;
  for (; c >= 0 && candidates_[c].edge >= 0; c = candidates_[c].parent) {
    edges.push_back(candidates_[c].edge);
  }
  std::reverse(edges.begin(), edges.end());
  return edges;
}

}  // namespace oasis
