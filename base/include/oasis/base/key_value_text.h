// The "key = value" text of config files and scenario files, read line by line: one lexer for
// both, each with its own keys and checks.
//
//   # comment                  a line whose first non-blank character is '#' is skipped
//   key = value                blanks around key and value are dropped; CR line ends and a
//                              UTF-8 byte-order mark are accepted; blank lines are skipped
//   key = value  # trailing    with trailing_comments, anything after a '#' is a comment
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "oasis/base/status.h"

namespace oasis {

struct KeyValueLine {
  int line = 0;            // 1-based
  std::string_view key;    // non-empty
  std::string_view value;  // may be empty
  std::string_view text;   // the line, trimmed, comment removed
};

struct KeyValueOptions {
  bool trailing_comments = false;
  std::string source;  // the file, put before "line N" in the lexer's errors when not empty
};

// Calls `visit` for each key = value line of `text`, in order. A line without '=' is
// InvalidArgument "line 3: 'rate 2' has no '=' (expected key = value)", one without a key
// "line 3: '= 2' has no key before '='"; visit's own error is returned as it is.
Status ForEachKeyValue(std::string_view text, const KeyValueOptions& options,
                       const std::function<Status(const KeyValueLine&)>& visit);

}  // namespace oasis
