#include "oasis/base/key_value_text.h"

#include <string>

namespace oasis {
namespace {

bool IsBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view Trim(std::string_view text) {
  while (!text.empty() && IsBlank(text.front())) text.remove_prefix(1);
  while (!text.empty() && IsBlank(text.back())) text.remove_suffix(1);
  return text;
}

}  // namespace

Status ForEachKeyValue(std::string_view text, const KeyValueOptions& options,
                       const std::function<Status(const KeyValueLine&)>& visit) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
  int line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (options.trailing_comments) line = line.substr(0, line.find('#'));
    line = Trim(line);
    if (line.empty() || line.front() == '#') continue;
    const std::string where = (options.source.empty() ? "" : options.source + ": ") + "line " +
                              std::to_string(line_number) + ": ";
    const std::size_t equals = line.find('=');
    if (equals == std::string_view::npos) {
      return InvalidArgumentError(where + "'" + std::string(line) +
                                  "' has no '=' (expected key = value)");
    }
    KeyValueLine parsed;
    parsed.line = line_number;
    parsed.key = Trim(line.substr(0, equals));
    parsed.value = Trim(line.substr(equals + 1));
    parsed.text = line;
    if (parsed.key.empty()) {
      return InvalidArgumentError(where + "'" + std::string(line) + "' has no key before '='");
    }
    OASIS_RETURN_IF_ERROR(visit(parsed));
  }
  return Status::Ok();
}

}  // namespace oasis
