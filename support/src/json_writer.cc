#include "oasis/support/json_writer.h"

#include <cmath>

#include "oasis/base/atomic_file.h"

namespace oasis {

nlohmann::ordered_json& JsonWriter::Put(nlohmann::ordered_json value) {
  if (open_.empty()) {
    root_ = std::move(value);
    return root_;
  }
  nlohmann::ordered_json& container = *open_.back();
  if (container.is_object()) return container[key_] = std::move(value);
  container.push_back(std::move(value));
  return container.back();
}

JsonWriter& JsonWriter::BeginObject() {
  open_.push_back(&Put(nlohmann::ordered_json::object()));
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  open_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  open_.push_back(&Put(nlohmann::ordered_json::array()));
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  open_.pop_back();
  return *this;
}

JsonWriter& JsonWriter::Key(const std::string& key) {
  key_ = key;
  return *this;
}

JsonWriter& JsonWriter::String(const std::string& value) {
  Put(value);
  return *this;
}

JsonWriter& JsonWriter::Double(double value) {
  if (!std::isfinite(value)) return Null();
  Put(value);
  return *this;
}

JsonWriter& JsonWriter::Int(std::int64_t value) {
  Put(value);
  return *this;
}

JsonWriter& JsonWriter::Bool(bool value) {
  Put(value);
  return *this;
}

Status JsonWriter::WriteFile(const std::string& path) const {
  return WriteFileAtomically(path, str() + "\n");
}

JsonWriter& JsonWriter::Null() {
  Put(nullptr);
  return *this;
}

}  // namespace oasis
