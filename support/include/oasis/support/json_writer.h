// JsonWriter: the programs' machine-readable results (--json, summary.json), built in the order
// the program writes them and serialized by nlohmann-json.
//
//   JsonWriter json;
//   json.BeginObject().Key("num_nodes").Int(2500).Key("rows").BeginArray() ... .EndArray()
//       .EndObject();
//   json.str();  // {"num_nodes":2500,"rows":[...]} on one line
//
// Doubles are written in the shortest form that reads back exactly; NaN and infinities (not
// JSON) as null. Keys keep the order they were given in.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "oasis/base/status.h"

namespace oasis {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(const std::string& key);
  JsonWriter& String(const std::string& value);
  JsonWriter& Double(double value);
  JsonWriter& Int(std::int64_t value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();

  // The document so far, on one line (no final line break). Text that is not valid UTF-8 (a
  // scenario name in Latin-1, say) is written with U+FFFD in place of the bad bytes.
  std::string str() const {
    return root_.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
  }
  const nlohmann::ordered_json& document() const { return root_; }
  // Writes str() and a line break to `path`, whole or not at all (WriteFileAtomically).
  Status WriteFile(const std::string& path) const;

 private:
  // Puts a value into the open container (under the pending key in an object) or as the root;
  // returns where it went.
  nlohmann::ordered_json& Put(nlohmann::ordered_json value);

  nlohmann::ordered_json root_;
  // The open containers, outermost first: each is the last value put into the one before it,
  // and nothing is put into a container while one inside it is open, so the pointers stay valid.
  std::vector<nlohmann::ordered_json*> open_;
  std::string key_;
};

}  // namespace oasis
