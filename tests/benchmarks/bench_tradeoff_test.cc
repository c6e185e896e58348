// bench_tradeoff as a program: a tiny sweep reports every strategy with exactly one default point,
// its shards merge into the report the unsharded sweep makes (equal but for the measured CPU
// seconds), and bad shards, merges and flags are refused by name.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "testing/program.h"

namespace oasis {
namespace {

using testing::ProgramRun;

std::string TinyScenario() {
  return testing::WriteScratchFile("bench_tradeoff_test_", "tiny.scenario",
                                   "base = basin-band\nname = tiny\nlength_u = 4\nlength_v = 1.8\nthreshold = 2e-5\n");
}

// The sweep's flags: α 0.5 (the scenario's 0.9 is added as the default), two PDN triggers of which
// 1 is the default, one DET period that is not.
std::string SweepFlags(const std::string& scenario) {
  return "--scenario_file=" + scenario +
         " --seeds=1,2 --alphas=0.5 --pdn_triggers=0.8,1 --det_every=1 --iterations=3 --jobs=2";
}

std::string Directory(const std::string& name) {
  const std::string path = testing::ScratchFile("bench_tradeoff_test_", name);
  std::filesystem::remove_all(path);
  return path;
}

// The report without its CPU times, which differ between runs.
nlohmann::json WithoutCpuSeconds(nlohmann::json json) {
  if (json.is_object()) {
    json.erase("cpu_seconds");
    for (auto& [key, value] : json.items()) value = WithoutCpuSeconds(value);
  } else if (json.is_array()) {
    for (nlohmann::json& value : json) value = WithoutCpuSeconds(value);
  }
  return json;
}

// Each strategy's points' settings, and whether each is the strategy's default.
std::map<std::string, bool> Settings(const nlohmann::json& report) {
  std::map<std::string, bool> settings;
  const nlohmann::json strategies = testing::JsonAt(report, "/strategies");
  for (const auto& [strategy, points] : strategies.items()) {
    for (const nlohmann::json& point : points) {
      settings[strategy + ":" + point.at("setting").get<std::string>()] = point.at("default").get<bool>();
    }
  }
  return settings;
}

TEST(BenchTradeoffTest, ShardsMergeIntoTheUnshardedReport) {
  const std::string scenario = TinyScenario();
  const std::string whole = Directory("whole");
  const ProgramRun unsharded = testing::RunProgram("bench_tradeoff", SweepFlags(scenario) + " --out=" + whole);
  ASSERT_EQ(unsharded.exit_code, 0) << unsharded.output;
  const nlohmann::json report = testing::ParseJson(testing::ReadFile(whole + "/tradeoff.json"));
  EXPECT_TRUE(testing::FileExists(whole + "/runs-1-of-1.csv"));
  // 1 open-loop + 2 DET (1 and the default 2) + 2 PDN + 2 proposed (0.5 and the default 0.9).
  const std::map<std::string, bool> expected = {
      {"open-loop:", true},         {"det:det_every=1", false},  {"det:det_every=2", true},
      {"pdn:pdn_trigger=0.8", false}, {"pdn:pdn_trigger=1", true}, {"proposed:alpha=0.5", false},
      {"proposed:alpha=0.9", true}};
  EXPECT_EQ(Settings(report), expected) << report.dump(2);
  EXPECT_NE(unsharded.output.find("proposed front at pdn's default path"), std::string::npos) << unsharded.output;

  std::string shard_directories;
  for (int k = 1; k <= 3; ++k) {
    const std::string directory = Directory("shard" + std::to_string(k));
    const ProgramRun shard = testing::RunProgram(
        "bench_tradeoff", SweepFlags(scenario) + " --shard=" + std::to_string(k) + "/3 --out=" + directory);
    ASSERT_EQ(shard.exit_code, 0) << shard.output;
    EXPECT_FALSE(testing::FileExists(directory + "/tradeoff.json"));  // a shard only writes its runs
    shard_directories += " " + directory;
  }
  const std::string merged = Directory("merged");
  const ProgramRun merge = testing::RunProgram("bench_tradeoff", "--merge --out=" + merged + shard_directories);
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_NE(merge.output.find("merged 3 run files, 14 runs"), std::string::npos) << merge.output;
  EXPECT_EQ(WithoutCpuSeconds(testing::ParseJson(testing::ReadFile(merged + "/tradeoff.json"))),
            WithoutCpuSeconds(report));

  // Two of the three shards: the missing one is named and nothing is written.
  const std::string partial = Directory("partial");
  const std::string two = shard_directories.substr(0, shard_directories.rfind(' '));
  const ProgramRun incomplete = testing::RunProgram("bench_tradeoff", "--merge --out=" + partial + two);
  EXPECT_EQ(incomplete.exit_code, 1) << incomplete.output;
  EXPECT_NE(incomplete.output.find("shard 3/3 is missing"), std::string::npos) << incomplete.output;
  EXPECT_FALSE(testing::FileExists(partial + "/tradeoff.json"));
}

TEST(BenchTradeoffTest, RefusesBadShardsAndSettingsByName) {
  const std::string scenario = TinyScenario();
  const std::string out = Directory("refused");
  struct Case {
    std::string flags, expected;
  };
  for (const Case& bad : {Case{"--shard=4/3", "--shard: '4/3' is not K/N"},
                          Case{"--shard=x", "--shard: 'x' is not K/N"},
                          Case{"--alphas=0.5,1.5", "--alphas"},
                          Case{"--pdn_triggers=0", "pdn_trigger"},
                          Case{"--det_every=1.5", "--det_every"},
                          Case{"--seeds=1,x", "x"}}) {
    const ProgramRun run = testing::RunProgram(
        "bench_tradeoff", "--scenario_file=" + scenario + " --iterations=3 --out=" + out + " " + bad.flags);
    EXPECT_EQ(run.exit_code, 1) << bad.flags << "\n" << run.output;
    EXPECT_NE(run.output.find(bad.expected), std::string::npos) << bad.flags << "\n" << run.output;
  }
  const ProgramRun no_out = testing::RunProgram("bench_tradeoff", "--scenario_file=" + scenario);
  EXPECT_EQ(no_out.exit_code, 1);
  EXPECT_NE(no_out.output.find("--out=DIR is required"), std::string::npos) << no_out.output;
  const ProgramRun nothing = testing::RunProgram("bench_tradeoff", "--merge " + out + "/none");
  EXPECT_EQ(nothing.exit_code, 1);
  EXPECT_NE(nothing.output.find("is not a directory"), std::string::npos) << nothing.output;
}

}  // namespace
}  // namespace oasis
