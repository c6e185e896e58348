#include "oasis/base/number_text.h"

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
std::optional<std::int64_t> ParseInteger64(std::string_view text) {
  return ParseWhole<std::int64_t>(text);
}
std::optional<std::uint32_t> ParseUnsigned32(std::string_view text) {
  return ParseWhole<std::uint32_t>(text);  // from_chars refuses a '-' for unsigned types
}

std::vector<std::string_view> SplitList(std::string_view text) {
  const auto trim = [](std::string_view item) {
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!item.empty() && blank(item.front())) item.remove_prefix(1);
    while (!item.empty() && blank(item.back())) item.remove_suffix(1);
    return item;
  };
  std::vector<std::string_view> items;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    items.push_back(trim(text.substr(start, comma == std::string_view::npos ? comma : comma - start)));
    if (comma == std::string_view::npos) return items;
    start = comma + 1;
  }
}

}  // namespace oasis
