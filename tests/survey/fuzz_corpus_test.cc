// Replays the fuzzing corpus (tests/fuzz/corpus: the seeds and every input fuzzing found) through
// the g2o and scenario-file readers with the fuzz targets' own checks (tests/fuzz/reader_checks.h),
// so a reader bug fuzzing once found stays fixed in every build, sanitizers included.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../fuzz/reader_checks.h"
#include "testing/program.h"

namespace oasis {
namespace {

int ReplayCorpus(const std::string& folder, bool (*holds)(const std::string&)) {
  int files = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(OASIS_SOURCE_DIR) + "/tests/fuzz/corpus/" + folder)) {
    if (!entry.is_regular_file()) continue;
    ++files;
    EXPECT_TRUE(holds(testing::ReadFile(entry.path().string()))) << entry.path();
  }
  return files;
}

TEST(FuzzCorpusTest, G2oReaderHoldsOnEveryCorpusFile) {
  EXPECT_GE(ReplayCorpus("g2o", fuzz::G2oReaderHolds), 3);
}

TEST(FuzzCorpusTest, ScenarioReaderHoldsOnEveryCorpusFile) {
  EXPECT_GE(ReplayCorpus("scenario", fuzz::ScenarioReaderHolds), 3);
}

}  // namespace
}  // namespace oasis
