// Scenario files: a user's own survey scenario as text (docs/scenario_file.md has the full key
// list with units, defaults and valid ranges, and a complete example).
//
// The format, one `key = value` per line:
//
//   # A small seafloor survey: the basin-band built-in, longer, with two patches of its own.
//   base = basin-band           # optional; if present, the first key
//   name = my-basin
//   length_u = 14               # any scalar field of Scenario by its member name
//   kind = seafloor             # seafloor | hull
//   odometry_sigma = 0.02, 0.02, 0.005, 0.001, 0.001, 0.004   # 6 numbers
//   registration_sigma = 0.01, 0.01, 0.005                    # 3 numbers
//   patch = 0, -1, 14, 0.9, 0.85  # u_min, v_min, u_max, v_max, saliency; may repeat
//   patch = 6, 2, 9, 3.2, 0.7
//
// - Blank lines and lines whose first non-blank character is '#' are ignored; anything after a
//   '#' is a comment (so no value, not even `name`, can contain '#'). Whitespace around keys and
//   values is ignored; CRLF line ends are accepted.
// - `base = NAME` starts from BuiltinScenario(NAME) (its name included); without it the file
//   starts from a default-constructed Scenario. `name = TEXT` sets the name.
// - int fields take integers, double fields finite numbers (C/JSON syntax, parsed whole and
//   locale-independently: "1.5x", "nan" and "inf" are refused).
// - The first `patch` line replaces the base's patches, later ones append (in file order, so
//   later patches override earlier ones where they overlap). `patches = none` removes the base's
//   patches; it cannot be combined with `patch` lines.
// - Every key but `patch` may appear once.
//
// Errors are InvalidArgument naming the source, the line, the key and the text, e.g.
// "my.scenario: line 7: key 'length_u': '1.5x' is not a number", for an unknown key, a line
// without '=', an empty key or value, a bad number, a wrong number of list items, a repeated key
// (both lines named), a misplaced `base` or an unknown built-in name; the finished scenario must
// then pass Scenario::Validate() ("my.scenario: scenario 'x': field ..."). A stream that fails
// while being read is Unavailable.
// Nothing is returned unless the whole file is valid.
#pragma once

#include <istream>
#include <string>

#include "oasis/base/status.h"
#include "oasis/survey/scenario.h"

namespace oasis::survey {

// Reads a scenario file's text from `in`; `source_name` (the path, or e.g. "<stdin>") starts
// every error message.
StatusOr<Scenario> ParseScenario(std::istream& in, const std::string& source_name);

// ParseScenario of the file at `path` (the source name). NotFound naming the path if it cannot be
// opened.
StatusOr<Scenario> ReadScenarioFile(const std::string& path);

// The scenario as a scenario file (every field written, no `base`) that ParseScenario reads back
// to an identical Scenario: numbers are written in the shortest form that parses back to the
// same double. Exact for every name that is non-empty, has no '#' or line break and no
// surrounding whitespace (other names cannot be written in the format).
std::string FormatScenario(const Scenario& scenario);

}  // namespace oasis::survey
