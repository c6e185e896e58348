// PluginConfig: a plugin's settings, string keys to string values, read through typed getters.
//
// Text form, one setting a line, as in a gflags flagfile:
//
//   # comment (whole line)            blank lines are skipped
//   max_iterations = 200              spaces around key and value are trimmed
//   --use_saliency=true               a leading "--" is accepted and dropped
//
// Keys are [A-Za-z0-9_.-]+ and appear once. Values are the rest of the line (may be empty).
// Getters remember which keys were read, and CheckAllKeysUsed names the ones no getter read, so a
// misspelt key is an error instead of a silent default. Not thread-safe (getters record reads).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "oasis/base/status.h"

namespace oasis {

class PluginConfig {
 public:
  PluginConfig() = default;

  // Parses the text form (the lexer of oasis/base/key_value_text.h). InvalidArgument names the
  // line, e.g. "line 3: 'max_iterations 200' has no '=' (expected key = value)", "line 5: bad key
  // 'a b'", "line 7: key 'rate' repeated (first on line 2)".
  static StatusOr<PluginConfig> Parse(const std::string& text);
  // Reads and parses a file. NotFound when it cannot be opened; parse errors are prefixed with
  // the path.
  static StatusOr<PluginConfig> FromFile(const std::string& path);

  // Sets (or replaces) a value. InvalidArgument for a key that is empty or has other characters
  // than [A-Za-z0-9_.-], or a value with a line break.
  Status Set(const std::string& key, const std::string& value);

  bool Has(const std::string& key) const { return values_.count(key) > 0; }
  // All settings, sorted by key.
  const std::map<std::string, std::string>& values() const { return values_; }

  // Typed reads. The one-argument forms return NotFound "missing config key 'k'" when the key is
  // absent; the forms with a default return the default. A value that does not parse is
  // InvalidArgument naming key and value, e.g. "config key 'rate': '2.5x' is not a number".
  //   GetString: the value as is (with a default, always OK).
  //   GetDouble: a finite decimal number ("1e-3", "-2.5"; not "inf" or "nan").
  //   GetInt: a decimal integer in the range of int ("12", "-3"; not "1.0" or "0x10").
  //   GetBool: true, false, 1, 0, yes, no (any case).
  StatusOr<std::string> GetString(const std::string& key) const;
  StatusOr<std::string> GetString(const std::string& key, const std::string& default_value) const;
  StatusOr<double> GetDouble(const std::string& key) const;
  StatusOr<double> GetDouble(const std::string& key, double default_value) const;
  StatusOr<int> GetInt(const std::string& key) const;
  StatusOr<int> GetInt(const std::string& key, int default_value) const;
  StatusOr<bool> GetBool(const std::string& key) const;
  StatusOr<bool> GetBool(const std::string& key, bool default_value) const;

  // Keys present that no getter has read (reads are copied with the config), sorted.
  std::vector<std::string> UnusedKeys() const;
  // InvalidArgument "unknown config keys (never read): 'rat', 'x'" when UnusedKeys() is not empty.
  Status CheckAllKeysUsed() const;

  // The text form, "key=value" lines sorted by key. Parse(ToString()) gives the same values when
  // none has leading or trailing spaces (Parse trims them).
  std::string ToString() const;

 private:
  // The value of a present key (recording the read), or nullptr.
  const std::string* Find(const std::string& key) const;

  std::map<std::string, std::string> values_;
  mutable std::set<std::string> used_keys_;
};

}  // namespace oasis
