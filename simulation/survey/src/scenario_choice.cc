#include "oasis/survey/scenario_choice.h"

#include "oasis/survey/scenario_file.h"

namespace oasis::survey {

StatusOr<Scenario> ChooseScenario(const std::string& name, const std::string& file,
                                  const std::string& default_name) {
  if (!name.empty() && !file.empty()) {
    return InvalidArgumentError("give --scenario or --scenario_file, not both");
  }
  if (!file.empty()) return ReadScenarioFile(file);
  return BuiltinScenario(name.empty() ? default_name : name);
}

}  // namespace oasis::survey
