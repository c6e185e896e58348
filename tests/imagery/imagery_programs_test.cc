// oasis_register and oasis_saliency as programs: their JSON on the shared images, and bad input
// (a missing image, images of different sizes, bad intrinsics, an unknown model) refused with exit
// code 1 naming it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "testing/program.h"
#include "testing/shared_data.h"

namespace oasis {
namespace {

using testing::ProgramRun;

TEST(OasisRegisterTest, WritesTheHomographyAndTheEssentialMeasurement) {
  OASIS_REQUIRE_SHARED_FILE(graf1, "images/graf1.png");
  OASIS_REQUIRE_SHARED_FILE(graf3, "images/graf3.png");
  OASIS_REQUIRE_SHARED_FILE(leuven_a, "images/leuvenA.jpg");
  OASIS_REQUIRE_SHARED_FILE(leuven_b, "images/leuvenB.jpg");
  const std::string homography = testing::ScratchFile("imagery_programs_test_", "h.json");
  ProgramRun run = testing::RunProgram(
      "oasis_register", "--a=" + graf1 + " --b=" + graf3 + " --model=homography --json=" + homography);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  nlohmann::json json = testing::ParseJson(testing::ReadFile(homography));
  EXPECT_EQ(testing::JsonAt(json, "/success"), true);
  EXPECT_EQ(testing::JsonAt(json, "/homography").size(), 9u) << json;  // 3 × 3, row-major

  const std::string essential = testing::ScratchFile("imagery_programs_test_", "e.json");
  run = testing::RunProgram("oasis_register", "--a=" + leuven_a + " --b=" + leuven_b +
                                                  " --fx=651.446 --fy=653.735 --cx=376.275 "
                                                  "--cy=280.111 --model=essential --json=" + essential);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  json = testing::ParseJson(testing::ReadFile(essential));
  EXPECT_GE(testing::JsonNumber(json, "/inliers"), 50.0);
  for (const char* key : {"/azimuth", "/elevation", "/roll", "/pitch", "/yaw"}) {
    EXPECT_TRUE(std::isfinite(testing::JsonNumber(json, key))) << key;
  }
}

TEST(OasisRegisterTest, RefusesBadInputNamingIt) {
  OASIS_REQUIRE_SHARED_FILE(graf1, "images/graf1.png");
  OASIS_REQUIRE_SHARED_FILE(leuven_a, "images/leuvenA.jpg");
  ProgramRun run = testing::RunProgram("oasis_register", "--a=/nonexistent.png --b=" + graf1);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("/nonexistent.png"), std::string::npos) << run.output;
  run = testing::RunProgram("oasis_register", "--a=" + graf1 + " --b=" + leuven_a);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("different sizes"), std::string::npos) << run.output;
  run = testing::RunProgram("oasis_register", "--a=" + graf1 + " --b=" + graf1 + " --fx=-5");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("fx"), std::string::npos) << run.output;
  run = testing::RunProgram("oasis_register", "--a=" + graf1 + " --b=" + graf1 + " --model=affine");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("affine"), std::string::npos) << run.output;
}

TEST(OasisSaliencyTest, PrintsLocalAndGlobalSaliency) {
  OASIS_REQUIRE_SHARED_FILE(aero1, "images/aero1.jpg");
  OASIS_REQUIRE_SHARED_FILE(aero3, "images/aero3.jpg");
  const std::string out = testing::ScratchFile("imagery_programs_test_", "s.json");
  ProgramRun run = testing::RunProgram("oasis_saliency", "--image=" + aero1 + " --against=" + aero3 + " --json=" + out);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json json = testing::ParseJson(testing::ReadFile(out));
  const double local = testing::JsonNumber(json, "/local_saliency");
  EXPECT_GT(local, 0.0);
  EXPECT_LE(local, 1.0);
  EXPECT_GT(testing::JsonNumber(json, "/global_saliency"), 0.0);
  run = testing::RunProgram("oasis_saliency", "--image=/missing.jpg");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("/missing.jpg"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace oasis
