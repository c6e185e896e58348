#include "oasis/support/flag_lists.h"

#include "oasis/base/number_text.h"

#include <cstdlib>
#include <sstream>

namespace oasis {

std::vector<std::string> SplitCommaList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

StatusOr<std::vector<unsigned>> ParseSeedList(const std::string& text, const std::string& flag) {
  std::vector<unsigned> seeds;
  for (const std::string& item : SplitCommaList(text)) {
    char* end = nullptr;
    const unsigned long seed = std::strtoul(item.c_str(), &end, 10);
    if (end == item.c_str() || *end != '\0' || item[0] == '-') {
      return InvalidArgumentError("--" + flag + ": '" + item + "' is not a non-negative integer");
    }
    seeds.push_back(static_cast<unsigned>(seed));
  }
  return seeds;
}

StatusOr<std::vector<double>> ParseNumberListFlag(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {  // an empty item is refused too
    const std::optional<double> value = ParseNumber(item);
    if (!value.has_value()) return InvalidArgumentError("--" + flag + ": '" + item + "' is not a number");
    values.push_back(*value);
  }
  if (values.empty()) return InvalidArgumentError("--" + flag + " is empty");
  return values;
}

}  // namespace oasis
