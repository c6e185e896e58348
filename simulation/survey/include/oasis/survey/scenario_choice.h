// The scenario a program runs: a built-in one by name or a scenario file (the programs' shared
// --scenario / --scenario_file handling).
#pragma once

#include <string>

#include "oasis/survey/scenario.h"

namespace oasis::survey {

// Exactly one of `name` and `file` may be non-empty; both empty gives `default_name`.
// InvalidArgument when both are given; the errors of BuiltinScenario and ReadScenarioFile.
StatusOr<Scenario> ChooseScenario(const std::string& name, const std::string& file,
                                  const std::string& default_name);

}  // namespace oasis::survey
