// JsonWriter: a small streaming writer for the programs' machine-readable results (--json).
//
//   JsonWriter json;
//   json.BeginObject().Key("num_nodes").Int(2500).Key("rows").BeginArray() ... .EndArray()
//       .EndObject();
//   json.str();  // {"num_nodes": 2500, "rows": [...]}
//
// Doubles are written with 17 significant digits; NaN and infinities (not JSON) as null.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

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

  const std::string& str() const { return out_; }

 private:
  void BeforeValue();

  std::string out_;
  // Per open container: whether it already holds an element.
  std::vector<bool> has_element_;
  bool after_key_ = false;
};

}  // namespace oasis
