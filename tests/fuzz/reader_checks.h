// The properties the readers must have for any input, shared by the fuzz targets (which trap when
// one fails) and the unit test that replays the corpus: the reader returns a result or an error
// that says what is wrong, and what it accepts survives writing out and reading back.
#pragma once

#include <sstream>
#include <string>

#include "oasis/core/g2o_io.h"
#include "oasis/survey/scenario_file.h"

namespace oasis::fuzz {

// With both information policies.
inline bool G2oReaderHolds(const std::string& text) {
  for (const InformationPolicy policy : {InformationPolicy::kStrict, InformationPolicy::kRepair}) {
    std::istringstream in(text);
    G2oReadOptions options;
    options.information = policy;
    const auto graph = ReadG2o(in, options);
    if (!graph.ok()) {
      if (graph.status().message().empty()) return false;
      continue;
    }
    std::ostringstream out;
    if (!WriteG2o(out, *graph).ok()) continue;  // non-finite numbers are refused on write
    std::istringstream again(out.str());
    if (!ReadG2o(again, options).ok()) return false;
  }
  return true;
}

// A scenario it accepts is valid and formats to a file that parses back.
inline bool ScenarioReaderHolds(const std::string& text) {
  std::istringstream in(text);
  const auto scenario = survey::ParseScenario(in, "fuzz.scenario");
  if (!scenario.ok()) return !scenario.status().message().empty();
  if (!scenario->Validate().ok()) return false;
  std::istringstream again(survey::FormatScenario(*scenario));
  return survey::ParseScenario(again, "formatted.scenario").ok();
}

}  // namespace oasis::fuzz
