#include "oasis/base/key_value_text.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace oasis {
namespace {

std::vector<std::string> Lines(const std::string& text, const KeyValueOptions& options) {
  std::vector<std::string> lines;
  const Status status = ForEachKeyValue(text, options, [&](const KeyValueLine& line) {
    lines.push_back(std::to_string(line.line) + ":" + std::string(line.key) + "=" +
                    std::string(line.value));
    return Status::Ok();
  });
  EXPECT_TRUE(status.ok()) << status.ToString();
  return lines;
}

TEST(KeyValueTextTest, ReadsKeysAndValuesWithTheirLines) {
  const std::string text =
      "\xEF\xBB\xBF# header\r\n\n  alpha = 0.5 \r\n\tname=a # b\nempty =\n# last";
  EXPECT_EQ(Lines(text, KeyValueOptions{}),
            (std::vector<std::string>{"3:alpha=0.5", "4:name=a # b", "5:empty="}));
  KeyValueOptions comments;
  comments.trailing_comments = true;
  EXPECT_EQ(Lines(text, comments), (std::vector<std::string>{"3:alpha=0.5", "4:name=a", "5:empty="}));
}

TEST(KeyValueTextTest, ALineWithoutEqualsOrKeyIsNamed) {
  const auto fails = [](const std::string& text, const std::string& source) {
    KeyValueOptions options;
    options.source = source;
    return ForEachKeyValue(text, options, [](const KeyValueLine&) { return Status::Ok(); });
  };
  EXPECT_EQ(fails("a = 1\nrate 2\n", "").message(),
            "line 2: 'rate 2' has no '=' (expected key = value)");
  EXPECT_EQ(fails("= 2\n", "my.scenario").message(), "my.scenario: line 1: '= 2' has no key before '='");
  // The visitor's own error comes back as it is, and stops the reading.
  int visited = 0;
  const Status stopped = ForEachKeyValue("a=1\nb=2\n", KeyValueOptions{}, [&](const KeyValueLine&) {
    ++visited;
    return InvalidArgumentError("no");
  });
  EXPECT_EQ(stopped.message(), "no");
  EXPECT_EQ(visited, 1);
}

}  // namespace
}  // namespace oasis
