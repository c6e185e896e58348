#include "testing/shared_data.h"

#include <fstream>

namespace oasis::testing {

std::string SharedDataFile(const std::string& relative) {
  const std::string path = std::string(OASIS_SHARED_DATA_DIR) + "/" + relative;
  std::ifstream file(path);
  return file.good() ? path : std::string();
}

}  // namespace oasis::testing
