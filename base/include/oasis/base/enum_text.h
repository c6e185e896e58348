// Text names of enum values, written once as a table: every enum that a config key, flag or file
// names has one table, from which its ToString and its Parse both come, so the two round-trip.
//
//   constexpr EnumName<LinkOrder> kLinkOrderNames[] = {{LinkOrder::kGainTimesSaliency, "gain"},
//                                                      {LinkOrder::kSaliency, "saliency"}};
//   NameOf(kLinkOrderNames, LinkOrder::kSaliency)          → "saliency"
//   ParseEnum(kLinkOrderNames, "gain", "link order")       → LinkOrder::kGainTimesSaliency
//   ParseEnum(kLinkOrderNames, "fast", "link order")       → InvalidArgument
//       "link order must be gain or saliency, got 'fast'"
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "oasis/base/status.h"

namespace oasis {

template <typename Enum>
struct EnumName {
  Enum value;
  const char* name;
};

// The value's name, or "unknown" for a value the table does not hold.
template <typename Enum, std::size_t N>
const char* NameOf(const EnumName<Enum> (&names)[N], Enum value) {
  for (const EnumName<Enum>& entry : names) {
    if (entry.value == value) return entry.name;
  }
  return "unknown";
}

// "a, b or c": the names, for messages and help texts.
template <typename Enum, std::size_t N>
std::string NameList(const EnumName<Enum> (&names)[N]) {
  std::string list;
  for (std::size_t k = 0; k < N; ++k) {
    if (k > 0) list += k + 1 == N ? " or " : ", ";
    list += names[k].name;
  }
  return list;
}

// The value named `text` (exactly, case included); InvalidArgument naming `what`, the names and
// the text otherwise.
template <typename Enum, std::size_t N>
StatusOr<Enum> ParseEnum(const EnumName<Enum> (&names)[N], std::string_view text,
                         std::string_view what) {
  for (const EnumName<Enum>& entry : names) {
    if (text == entry.name) return entry.value;
  }
  return InvalidArgumentError(std::string(what) + " must be " + NameList(names) + ", got '" +
                              std::string(text) + "'");
}

}  // namespace oasis
