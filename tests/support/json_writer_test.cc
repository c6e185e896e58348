#include "oasis/support/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace oasis {
namespace {

TEST(JsonWriterTest, WritesNestedValuesInTheOrderGiven) {
  JsonWriter json;
  json.BeginObject()
      .Key("name").String("tab\tquote\"backslash\\ newline\n")
      .Key("count").Int(-3)
      .Key("ok").Bool(true)
      .Key("nothing").Null()
      .Key("rows").BeginArray()
      .BeginObject().Key("x").Double(0.1 + 0.2).EndObject()
      .BeginArray().Int(1).Int(2).EndArray()
      .EndArray()
      .Key("after").Double(2.5)
      .EndObject();
  const nlohmann::json parsed = nlohmann::json::parse(json.str());
  EXPECT_EQ(parsed["name"], "tab\tquote\"backslash\\ newline\n");
  EXPECT_EQ(parsed["count"], -3);
  EXPECT_EQ(parsed["ok"], true);
  EXPECT_TRUE(parsed["nothing"].is_null());
  EXPECT_EQ(parsed["rows"][0]["x"].get<double>(), 0.1 + 0.2);  // exact, shortest text
  EXPECT_EQ(parsed["rows"][1], nlohmann::json::array({1, 2}));
  EXPECT_EQ(parsed["after"], 2.5);
  // The keys keep the order they were written in.
  std::vector<std::string> keys;
  for (const auto& [key, value] : json.document().items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "count", "ok", "nothing", "rows", "after"}));
}

// Bytes that are not UTF-8 are replaced, not thrown on (a whole survey ran before the write).
TEST(JsonWriterTest, TextThatIsNotUtf8IsWrittenWithReplacements) {
  JsonWriter json;
  json.BeginObject().Key("name").String("caf\xE9").EndObject();
  const nlohmann::json parsed = nlohmann::json::parse(json.str());
  EXPECT_EQ(parsed["name"], "caf\xEF\xBF\xBD");
}

TEST(JsonWriterTest, NonFiniteNumbersAreNull) {
  JsonWriter json;
  json.BeginArray()
      .Double(std::nan(""))
      .Double(std::numeric_limits<double>::infinity())
      .Double(-std::numeric_limits<double>::infinity())
      .EndArray();
  EXPECT_EQ(nlohmann::json::parse(json.str()), nlohmann::json::parse("[null, null, null]"));
}

}  // namespace
}  // namespace oasis
