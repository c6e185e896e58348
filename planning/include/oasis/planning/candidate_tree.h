// CandidateTree: the candidate (partial) revisit paths of a planning event, stored as a tree —
// each candidate is its parent plus one roadmap edge, so no candidate copies Λ or a pose list.
#pragma once

#include <limits>
#include <vector>

namespace oasis {

struct Candidate {
  int parent = -1;               // −1 for the root candidate
  int edge = -1;                 // the roadmap edge from the parent's vertex (−1 for the root)
  int vertex = 0;                // where the candidate ends
  double revisit_distance = 0;   // d(P): metres travelled off the nominal policy
  double path_length = 0;        // metres travelled in all
  double uncertainty = std::numeric_limits<double>::quiet_NaN();  // U at the terminating pose
  // The U the cost scores: `uncertainty`, or Ū_H at the goal when the objective has a horizon.
  double score = std::numeric_limits<double>::quiet_NaN();
  double cost = std::numeric_limits<double>::quiet_NaN();         // C(P)
  bool pruned = false;

  // Only the look-ahead chain was travelled: continuing to explore.
  bool explores() const { return revisit_distance == 0.0; }
};

class CandidateTree {
 public:
  int Add(const Candidate& candidate) {
    candidates_.push_back(candidate);
    return size() - 1;
  }
  const Candidate& operator[](int c) const { return candidates_[c]; }
  Candidate& operator[](int c) { return candidates_[c]; }
  int size() const { return static_cast<int>(candidates_.size()); }
  void Clear() { candidates_.clear(); }

  // The roadmap edges from the root to candidate c, in travel order.
  std::vector<int> EdgesOf(int c) const;

 private:
  std::vector<Candidate> candidates_;
};

}  // namespace oasis
