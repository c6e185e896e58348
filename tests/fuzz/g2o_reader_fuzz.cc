// libFuzzer target: any bytes given to the g2o reader, with both information policies, must give
// a graph or an error that says what is wrong — never a crash, a hang or a sanitizer report — and a
// graph it accepts must write out and read back (reader_checks.h).
#include <cstddef>
#include <cstdint>
#include <string>

#include "reader_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!oasis::fuzz::G2oReaderHolds(std::string(reinterpret_cast<const char*>(data), size))) {
    __builtin_trap();
  }
  return 0;
}
