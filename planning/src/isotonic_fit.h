// Weighted least-squares nondecreasing fit (pool adjacent violators), shared by the link model's
// monotone table and the link and saliency calibrations. Internal to oasis::planning.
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

// The binned monotone regression of outcomes on predictions over [0, 1] with w pseudo-
// observations per bin at the identity (LinkCalibration, SaliencyCalibration): bin k of the
// `count` equal bins holds n_k predictions summing to Σp_k and outcomes summing to Σy_k; its
// centre is c_k = (k/count + (k + 1)/count)/2. Writes the knots x_k = (Σp_k + w c_k)/(n_k + w), the values
// y_k = (Σy_k + w c_k)/(n_k + w) projected onto nondecreasing sequences (weights n_k + w), and
// those weights.
inline void FitBinnedMonotoneMap(int count, const int* n, const double* predicted_sum,
                                 const double* outcome_sum, double w, std::vector<double>* knots,
                                 std::vector<double>* values, std::vector<double>* weights) {
  knots->resize(count);
  values->resize(count);
  weights->resize(count);
  for (int k = 0; k < count; ++k) {
    const double centre =
        0.5 * (static_cast<double>(k) / count + static_cast<double>(k + 1) / count);
    (*weights)[k] = n[k] + w;
    (*knots)[k] = (predicted_sum[k] + w * centre) / (*weights)[k];
    (*values)[k] = (outcome_sum[k] + w * centre) / (*weights)[k];
  }
  std::vector<PooledBlock> blocks;
  FitNondecreasing(values->data(), weights->data(), count, 1, &blocks);
}

}  // namespace oasis::planning_internal
