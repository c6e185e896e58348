// Exact decimal text for doubles, shared by the file writers: the shortest text that reads back as
// exactly the same double (std::to_chars), so write → read round trips are exact. And the one
// reader of numbers in text (std::from_chars).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace oasis {

void AppendExactNumber(double value, std::string* text);
// Appends `count` values, each preceded by a space.
void AppendExactNumbers(const double* values, int count, std::string* text);
// The same text as a string, and `count` values joined by `separator` ("1, 0.5").
std::string ExactNumber(double value);
std::string ExactNumberList(const double* values, int count, const std::string& separator);

// The whole of `text` as a number: decimal or exponent form, locale-independent, one leading '+'
// accepted ("+2.5", "1e-3"; "inf" and "nan" read as such, callers refuse them where they must);
// nullopt when any of the text is not part of the number, or it is empty.
std::optional<double> ParseNumber(std::string_view text);
// The whole of `text` as a decimal integer in the range of int ("12", "+3", "-3"; not "1.0").
std::optional<int> ParseInteger(std::string_view text);

}  // namespace oasis
