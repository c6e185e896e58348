// Private to oasis::plot: axis range padding and tick positions at "nice" 1-2-5 steps with their
// labels.
#pragma once

#include <string>
#include <vector>

namespace oasis::plot::internal {

// [min, max] widened by `fraction` of its span on both sides; a degenerate range (min == max)
// becomes value ± 5% of |value| (± 0.5 at zero). Expects finite min <= max.
void PadRange(double fraction, double* min, double* max);

// The multiples of a 1-2-5 step (1, 2 or 5 times a power of ten) within [min, max], about
// `target_count` of them; `step` receives the step. Empty for an empty or non-finite range.
std::vector<double> NiceTicks(double min, double max, int target_count, double* step);

// Labels of `ticks` (spaced by `step`) with as many decimals as the step needs, in scientific
// notation for very large or very small magnitudes.
std::vector<std::string> TickLabels(const std::vector<double>& ticks, double step);

}  // namespace oasis::plot::internal
