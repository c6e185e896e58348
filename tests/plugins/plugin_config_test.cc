#include "oasis/plugins/plugin_config.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace oasis {
namespace {

bool Contains(const Status& status, const std::string& text) {
  return status.message().find(text) != std::string::npos;
}

PluginConfig ParseOrDie(const std::string& text) {
  StatusOr<PluginConfig> config = PluginConfig::Parse(text);
  EXPECT_TRUE(config.ok()) << config.status().ToString();
  return config.ok() ? *config : PluginConfig();
}

TEST(PluginConfigTest, ParsesLinesCommentsSpacesAndFlagPrefix) {
  const PluginConfig config = ParseOrDie(
      "# a comment\n"
      "\n"
      "  rate = 2.5  \n"
      "--use_saliency=true\r\n"
      "label=a = b\n"
      "empty=\n");
  EXPECT_EQ(config.values().size(), 4u);
  EXPECT_EQ(*config.GetString("rate"), "2.5");
  EXPECT_EQ(*config.GetString("use_saliency"), "true");
  EXPECT_EQ(*config.GetString("label"), "a = b");
  EXPECT_EQ(*config.GetString("empty"), "");
  EXPECT_FALSE(config.Has("--use_saliency"));
}

TEST(PluginConfigTest, ParseErrorsNameTheLine) {
  StatusOr<PluginConfig> config = PluginConfig::Parse("a=1\nmax_iterations 200\n");
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(config.status().message(), "line 2: 'max_iterations 200' has no '=' (expected key = value)");

  config = PluginConfig::Parse("a b=1\n");
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.status().message(), "line 1: bad key 'a b'");

  config = PluginConfig::Parse("=1\n");
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.status().message(), "line 1: '=1' has no key before '='");

  config = PluginConfig::Parse("rate=1\n# x\nrate=2\n");
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.status().message(), "line 3: key 'rate' repeated (first on line 1)");

  config = PluginConfig::Parse("rate=1\n--rate=2\n");
  ASSERT_FALSE(config.ok());
  EXPECT_TRUE(Contains(config.status(), "key 'rate' repeated")) << config.status().ToString();
}

TEST(PluginConfigTest, TypedGettersParseValues) {
  const PluginConfig config = ParseOrDie(
      "d=-2.5e-3\nd_int=7\nd_plus=+1.5\ni=-12\ni_plus=+3\nb1=true\nb2=NO\nb3=1\nb4=Yes\ns=text\n");
  EXPECT_DOUBLE_EQ(*config.GetDouble("d"), -2.5e-3);
  EXPECT_DOUBLE_EQ(*config.GetDouble("d_int"), 7.0);
  EXPECT_DOUBLE_EQ(*config.GetDouble("d_plus"), 1.5);
  EXPECT_EQ(*config.GetInt("i"), -12);
  EXPECT_EQ(*config.GetInt("i_plus"), 3);
  EXPECT_TRUE(*config.GetBool("b1"));
  EXPECT_FALSE(*config.GetBool("b2"));
  EXPECT_TRUE(*config.GetBool("b3"));
  EXPECT_TRUE(*config.GetBool("b4"));
  EXPECT_EQ(*config.GetString("s"), "text");
}

TEST(PluginConfigTest, DefaultsApplyOnlyToAbsentKeys) {
  const PluginConfig config = ParseOrDie("rate=4\n");
  EXPECT_DOUBLE_EQ(*config.GetDouble("rate", 1.0), 4.0);
  EXPECT_DOUBLE_EQ(*config.GetDouble("other", 1.0), 1.0);
  EXPECT_EQ(*config.GetInt("count", 9), 9);
  EXPECT_TRUE(*config.GetBool("flag", true));
  EXPECT_EQ(*config.GetString("label", "none"), "none");
}

TEST(PluginConfigTest, MissingRequiredKeyIsNotFound) {
  const PluginConfig config;
  for (const Status& status : {config.GetString("k").status(), config.GetDouble("k").status(),
                               config.GetInt("k").status(), config.GetBool("k").status()}) {
    EXPECT_EQ(status.code(), StatusCode::kNotFound);
    EXPECT_EQ(status.message(), "missing config key 'k'");
  }
}

TEST(PluginConfigTest, BadValuesNameKeyAndValue) {
  const PluginConfig config = ParseOrDie(
      "rate=2.5x\nnan=nan\ninf=inf\nhuge=1e400\nempty=\nsigns=+-3\n"
      "count=1.5\nbig=99999999999\nhex=0x10\nflag=maybe\n");
  auto expect_bad = [](const Status& status, const std::string& message) {
    EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << status.ToString();
    EXPECT_EQ(status.message(), message);
  };
  expect_bad(config.GetDouble("rate").status(), "config key 'rate': '2.5x' is not a finite number");
  expect_bad(config.GetDouble("nan").status(), "config key 'nan': 'nan' is not a finite number");
  expect_bad(config.GetDouble("inf", 0.0).status(),
             "config key 'inf': 'inf' is not a finite number");
  expect_bad(config.GetDouble("huge").status(),
             "config key 'huge': '1e400' is not a finite number");
  expect_bad(config.GetDouble("empty").status(), "config key 'empty': '' is not a finite number");
  expect_bad(config.GetInt("signs").status(),
             "config key 'signs': '+-3' is not an integer in the range of int");
  expect_bad(config.GetInt("count").status(),
             "config key 'count': '1.5' is not an integer in the range of int");
  expect_bad(config.GetInt("big", 1).status(),
             "config key 'big': '99999999999' is not an integer in the range of int");
  expect_bad(config.GetInt("hex").status(),
             "config key 'hex': '0x10' is not an integer in the range of int");
  expect_bad(config.GetBool("flag", false).status(),
             "config key 'flag': 'maybe' is not a bool (true, false, 1, 0, yes, no)");
}

TEST(PluginConfigTest, CheckAllKeysUsedNamesUnreadKeys) {
  const PluginConfig config = ParseOrDie("rate=1\nrtae=2\nlabel=x\n");
  ASSERT_TRUE(config.GetDouble("rate", 0.0).ok());
  EXPECT_EQ(config.UnusedKeys(), (std::vector<std::string>{"label", "rtae"}));
  const Status status = config.CheckAllKeysUsed();
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(status.message(), "unknown config keys (never read): 'label', 'rtae'");

  // A read with a bad value or a default still counts as a read.
  ASSERT_FALSE(config.GetInt("label", 0).ok());
  ASSERT_TRUE(config.GetString("rtae", "").ok());
  EXPECT_TRUE(config.CheckAllKeysUsed().ok());
  EXPECT_TRUE(PluginConfig().CheckAllKeysUsed().ok());
}

TEST(PluginConfigTest, SetValidatesKeyAndValue) {
  PluginConfig config;
  EXPECT_TRUE(config.Set("a.b-c_1", "v").ok());
  EXPECT_TRUE(config.Set("a.b-c_1", "w").ok());  // replaces
  EXPECT_EQ(*config.GetString("a.b-c_1"), "w");
  EXPECT_EQ(config.Set("", "v").code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(config.Set("a=b", "v").message(), "bad config key 'a=b' (allowed: [A-Za-z0-9_.-]+)");
  EXPECT_EQ(config.Set("k", "two\nlines").message(), "config key 'k': value has a line break");
  EXPECT_FALSE(config.Has("k"));
}

TEST(PluginConfigTest, ToStringRoundTrips) {
  PluginConfig config;
  ASSERT_TRUE(config.Set("b", "2").ok());
  ASSERT_TRUE(config.Set("a", "x = y").ok());
  ASSERT_TRUE(config.Set("c", "").ok());
  EXPECT_EQ(config.ToString(), "a=x = y\nb=2\nc=\n");
  EXPECT_EQ(ParseOrDie(config.ToString()).values(), config.values());
}

TEST(PluginConfigTest, FromFile) {
  const std::string good = ::testing::TempDir() + "/plugin_config_test_good.conf";
  const std::string bad = ::testing::TempDir() + "/plugin_config_test_bad.conf";
  std::ofstream(good) << "# settings\nrate=3\n";
  std::ofstream(bad) << "rate=3\nrate\n";

  StatusOr<PluginConfig> config = PluginConfig::FromFile(good);
  ASSERT_TRUE(config.ok()) << config.status().ToString();
  EXPECT_EQ(*config->GetInt("rate"), 3);

  config = PluginConfig::FromFile(bad);
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.status().message(), bad + ": line 2: 'rate' has no '=' (expected key = value)");

  config = PluginConfig::FromFile(::testing::TempDir() + "/no_such_plugin_config.conf");
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.status().code(), StatusCode::kNotFound);
  EXPECT_TRUE(Contains(config.status(), "no_such_plugin_config.conf"));
}

}  // namespace
}  // namespace oasis
