// libFuzzer target: any bytes given to the scenario-file reader must give a valid scenario or an
// error naming the line or the field — never a crash, a hang or a sanitizer report — and a
// scenario it accepts must format and parse back (reader_checks.h).
#include <cstddef>
#include <cstdint>
#include <string>

#include "reader_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!oasis::fuzz::ScenarioReaderHolds(std::string(reinterpret_cast<const char*>(data), size))) {
    __builtin_trap();
  }
  return 0;
}
