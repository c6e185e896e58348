// Exact decimal text for doubles, shared by the file writers: the shortest text that reads back as
// exactly the same double (std::to_chars), so write → read round trips are exact. And the one
// reader of numbers in text (std::from_chars).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
// The whole of `text` as a decimal integer in the range of the type ("12", "+3", "-3"; not "1.0";
// no sign for the unsigned one).
std::optional<int> ParseInteger(std::string_view text);
std::optional<std::int64_t> ParseInteger64(std::string_view text);
std::optional<std::uint32_t> ParseUnsigned32(std::string_view text);

// "a, b, c": the comma-separated items, each trimmed of blanks (an empty item stays, as "").
std::vector<std::string_view> SplitList(std::string_view text);

}  // namespace oasis
