#include "oasis/core/number_text.h"

#include <charconv>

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

}  // namespace oasis
