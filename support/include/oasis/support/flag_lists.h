// Comma-separated list flags of the programs and benchmarks (--seeds=1,2,3, --rates=0,0.05, ...).
#pragma once

#include <string>
#include <vector>

#include "oasis/base/status.h"

namespace oasis {

// The items of "a,b,,c" without the empty ones: {"a", "b", "c"}.
std::vector<std::string> SplitCommaList(const std::string& text);

// Seeds: non-negative integers. InvalidArgument "--<flag>: 'x' is not a non-negative integer".
// An empty list gives an empty vector (callers that need one say so).
StatusOr<std::vector<unsigned>> ParseSeedList(const std::string& text, const std::string& flag);

// Numbers (strtod syntax, the whole item; an empty item is refused). InvalidArgument
// "--<flag>: 'x' is not a number", and
// "--<flag> is empty" for a list without any.
StatusOr<std::vector<double>> ParseNumberListFlag(const std::string& text, const std::string& flag);

}  // namespace oasis
