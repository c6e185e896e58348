// Locating the shared reference data (../shared/data next to the project). Tests that need it
// call OASIS_REQUIRE_SHARED_FILE, which skips the test with a message when the file is absent.
#pragma once

#include <gtest/gtest.h>

#include <string>

namespace oasis::testing {

// The absolute path of `relative` (e.g. "posegraphs/tinyGrid3D.g2o") under the shared data
// folder, or "" when it does not exist.
std::string SharedDataFile(const std::string& relative);

}  // namespace oasis::testing

#define OASIS_REQUIRE_SHARED_FILE(var, relative)                                        \
  const std::string var = ::oasis::testing::SharedDataFile(relative);                   \
  if (var.empty()) {                                                                    \
    GTEST_SKIP() << "shared data file " << (relative) << " not found under "            \
                 << OASIS_SHARED_DATA_DIR << " (it ships beside the project, not in it)"; \
  }
