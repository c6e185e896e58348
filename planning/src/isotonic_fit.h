// Weighted least-squares nondecreasing fit (pool adjacent violators), shared by the link model's
// monotone table and the link calibration. Internal to oasis::planning.
#pragma once

#include <vector>

namespace oasis::planning_internal {

struct PooledBlock {
  double mean;
  double weight;
  int count;
};

// Replaces v[0], v[s], …, v[(n−1)s] by their weighted least-squares nondecreasing fit with weights
// w (same layout, each > 0), in place. A nondecreasing input is left exactly as it is. `blocks`
// is scratch.
inline void FitNondecreasing(double* v, const double* w, int n, int stride,
                             std::vector<PooledBlock>* blocks) {
  blocks->clear();
  for (int i = 0; i < n; ++i) {
    blocks->push_back({v[i * stride], w[i * stride], 1});
    while (blocks->size() > 1 && (*blocks)[blocks->size() - 2].mean > blocks->back().mean) {
      const PooledBlock last = blocks->back();
      blocks->pop_back();
      PooledBlock& merged = blocks->back();
      const double weight = merged.weight + last.weight;
      merged.mean += (last.mean - merged.mean) * (last.weight / weight);
      merged.weight = weight;
      merged.count += last.count;
    }
  }
  int i = 0;
  for (const PooledBlock& block : *blocks) {
    for (int c = 0; c < block.count; ++c, ++i) v[i * stride] = block.mean;
  }
}

}  // namespace oasis::planning_internal
