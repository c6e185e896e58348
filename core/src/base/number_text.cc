#include "oasis/core/number_text.h"

#include <charconv>
#include <system_error>

namespace oasis {

void AppendExactNumber(double value, std::string* text) {
  char buffer[32];  // the longest shortest form of a double has 24 characters
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  text->append(buffer, result.ptr);
}

std::string ExactNumber(double value) {
  std::string text;
  AppendExactNumber(value, &text);
  return text;
}

std::string ExactNumberList(const double* values, int count, const std::string& separator) {
  std::string text;
  for (int i = 0; i < count; ++i) {
    if (i > 0) text += separator;
    AppendExactNumber(values[i], &text);
  }
  return text;
}

void AppendExactNumbers(const double* values, int count, std::string* text) {
  for (int i = 0; i < count; ++i) {
    text->push_back(' ');
    AppendExactNumber(values[i], text);
  }
}

namespace {

template <typename T>
std::optional<T> ParseWhole(std::string_view text) {
  if (!text.empty() && text.front() == '+') {  // from_chars refuses a leading '+'
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '-' || text.front() == '+')) return std::nullopt;
  }
  if (text.empty()) return std::nullopt;
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<double> ParseNumber(std::string_view text) { return ParseWhole<double>(text); }
std::optional<int> ParseInteger(std::string_view text) { return ParseWhole<int>(text); }

}  // namespace oasis
