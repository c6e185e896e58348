// Exact decimal text for doubles, shared by the file writers: the shortest text that reads back as
// exactly the same double (std::to_chars), so write → read round trips are exact.
#pragma once

#include <string>

namespace oasis {

void AppendExactNumber(double value, std::string* text);
// Appends `count` values, each preceded by a space.
void AppendExactNumbers(const double* values, int count, std::string* text);
// The same text as a string, and `count` values joined by `separator` ("1, 0.5").
std::string ExactNumber(double value);
std::string ExactNumberList(const double* values, int count, const std::string& separator);

}  // namespace oasis
