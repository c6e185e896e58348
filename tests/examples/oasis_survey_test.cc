// The oasis_survey and oasis_compare programs: refused inputs (exit 1, the key, line or value
// named) and a short comparison end to end (compare.json with every strategy's medians), also
// with rendered imagery (the texture picture and the image costs).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "testing/program.h"

namespace oasis {
namespace {

using testing::ProgramRun;

std::string WriteScenario(const std::string& name, const std::string& contents) {
  return testing::WriteScratchFile("oasis_survey_test_", name, contents);
}

// --help shows the program's own flags, not gflags' and glog's (--helpfull has those).
TEST(OasisSurveyTest, HelpListsTheProgramsOwnFlags) {
  const ProgramRun help = testing::RunProgram("oasis_compare", "--help");
  EXPECT_EQ(help.exit_code, 0) << help.output;
  EXPECT_NE(help.output.find("all strategies over seeds"), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("-scenario_file"), std::string::npos) << help.output;
  EXPECT_EQ(help.output.find("-logtostderr"), std::string::npos) << help.output;
  EXPECT_EQ(help.output.find("-flagfile"), std::string::npos) << help.output;
  const ProgramRun full = testing::RunProgram("oasis_compare", "--helpfull");
  EXPECT_NE(full.output.find("-logtostderr"), std::string::npos) << full.output;
}

TEST(OasisSurveyTest, RefusesABadScenarioFileNamingTheLineAndKey) {
  const std::string file = WriteScenario("bad.scenario", "base = basin-band\ntrackline_spacing = wide\n");
  const ProgramRun run = testing::RunProgram("oasis_survey", "--scenario_file=" + file);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("line 2"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("trackline_spacing"), std::string::npos) << run.output;
}

TEST(OasisSurveyTest, RefusesAnInvalidValueNamingTheField) {
  const std::string file = WriteScenario("invalid.scenario", "base = basin-band\nfootprint = -2\n");
  const ProgramRun run = testing::RunProgram("oasis_survey", "--scenario_file=" + file);
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_NE(run.output.find("footprint"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("-2"), std::string::npos) << run.output;
}

TEST(OasisSurveyTest, RefusesUnknownScenarioAndStrategy) {
  ProgramRun run = testing::RunProgram("oasis_survey", "--scenario=atlantis");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("atlantis"), std::string::npos) << run.output;
  run = testing::RunProgram("oasis_survey", "--strategy=random-walk");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("random-walk"), std::string::npos) << run.output;
  run = testing::RunProgram("oasis_compare", "--seeds=1,x");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("'x'"), std::string::npos) << run.output;
  run = testing::RunProgram("oasis_compare", "--iterations=0");  // the scenario's own check
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("iterations"), std::string::npos) << run.output;
}

TEST(OasisSurveyTest, CompareWritesEveryStrategysMedians) {
  const std::string file = WriteScenario(
      "tiny.scenario",
      "base = basin-band\nname = tiny\nlength_u = 4\nlength_v = 1.2\niterations = 3\nbudget_ms = 0\n"
      "uncertainty_threshold = 2e-5\n");
  const std::string out = testing::ScratchFile("oasis_survey_test_", "compare");
  std::filesystem::remove_all(out);
  const ProgramRun run = testing::RunProgram(
      "oasis_compare", "--scenario_file=" + file + " --seeds=1,2 --jobs=2 --iterations=4 --out=" + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json json = testing::ParseJson(testing::ReadFile(out + "/compare.json"));
  // --iterations overrides the file's 3; its budget_ms = 0 stays.
  EXPECT_EQ(testing::JsonNumber(json, "/iterations"), 4.0);
  EXPECT_EQ(testing::JsonNumber(json, "/budget_ms"), 0.0);
  EXPECT_NE(run.output.find("at most 4 iterations, no time cap"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("wall s"), std::string::npos) << run.output;
  for (const std::string strategy : {"open-loop", "det", "pdn", "proposed"}) {
    SCOPED_TRACE(strategy);
    EXPECT_TRUE(testing::JsonAt(json, "/strategies/" + strategy + "/median").is_object());
    EXPECT_EQ(testing::JsonAt(json, "/strategies/" + strategy + "/runs").size(), 2u);
  }
  EXPECT_TRUE(testing::FileExists(out + "/pdn-seed1/saliency_map.csv"));
  EXPECT_TRUE(testing::FileExists(out + "/proposed-seed2/summary.json"));
  EXPECT_NE(run.output.find("proposed"), std::string::npos) << run.output;
}

TEST(OasisSurveyTest, RefusesBadImageryFlagsNamingThem) {
  ProgramRun run = testing::RunProgram("oasis_survey", "--imagery=painted");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("--imagery must be synthetic or rendered, got 'painted'"), std::string::npos)
      << run.output;
  run = testing::RunProgram("oasis_compare", "--imagery=rendered --texture=/no/such/photo.png");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("/no/such/photo.png"), std::string::npos) << run.output;
  run = testing::RunProgram("oasis_survey", "--imagery=rendered --texture=generated --lighting_change=2");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("lighting_change"), std::string::npos) << run.output;
}

TEST(OasisSurveyTest, CompareWithRenderedImageryWritesTheTextureAndImageCosts) {
  const std::string file = WriteScenario(
      "tiny-rendered.scenario",
      "base = basin-band\nname = tiny\nlength_u = 4\nlength_v = 1.2\niterations = 3\nbudget_ms = 0\n"
      "uncertainty_threshold = 2e-5\n");
  const std::string out = testing::ScratchFile("oasis_survey_test_", "compare-rendered");
  std::filesystem::remove_all(out);
  const ProgramRun run = testing::RunProgram(
      "oasis_compare", "--scenario_file=" + file +
                           " --strategies=open-loop,det --seeds=1 --imagery=rendered --texture=generated --out=" + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(testing::FileExists(out + "/texture.png"));
  EXPECT_NE(run.output.find("rendered imagery, all seeds"), std::string::npos) << run.output;
  const nlohmann::json summary = testing::ParseJson(testing::ReadFile(out + "/det-seed1/summary.json"));
  EXPECT_EQ(testing::JsonAt(summary, "/imagery/mode"), "rendered");
  EXPECT_GT(testing::JsonNumber(summary, "/loop_closures"), 0.0);  // the images did register
  EXPECT_GT(testing::JsonNumber(summary, "/imagery/registrations"), 0.0);
}

}  // namespace
}  // namespace oasis
