// Typed reading of the JSON run files (a run's summary.json, a suite's runs.json). nlohmann::json
// keeps no source positions, so a missing key or a value of the wrong type is named by its field
// path ("limits.max_velocity[2]", "runs[3].figures.duration_s") with what was expected and what
// was found; a syntax error has its line and column. Errors are RunReportErrors (fail_at).
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "csv_table.hpp"

namespace mrtsltp::report::detail {

// The parsed file; a syntax error names its line and column.
nlohmann::json parse_json_file(const std::string& path);

// "null", "a boolean", "a number", "a string", "an array" or "an object".
std::string json_type_name(const nlohmann::json& v);

// Typed access to the fields of one JSON object, with errors that name the file and the field.
class JsonFields {
 public:
  using json = nlohmann::json;

  JsonFields(const std::string& path, const json& object, std::string prefix)
      : path_(path), object_(object), prefix_(std::move(prefix)) {
    if (!object.is_object()) {
      fail_at(path_, 0, 0, prefix_.empty() ? "" : prefix_,
              "expected an object, got " + json_type_name(object));
    }
  }

  // The entries of `array`, NAME[0], NAME[1], ..., each an object.
  static std::vector<JsonFields> entries(const std::string& path, const json& array,
                                         const std::string& name) {
    if (!array.is_array()) {
      fail_at(path, 0, 0, name, "expected an array, got " + json_type_name(array));
    }
    std::vector<JsonFields> out;
    for (std::size_t i = 0; i < array.size(); ++i) {
      out.emplace_back(path, array[i], name + "[" + std::to_string(i) + "]");
    }
    return out;
  }

  // The object's keys, in its order.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (auto it = object_.begin(); it != object_.end(); ++it) {
      out.push_back(it.key());
    }
    return out;
  }
  const json* get(const std::string& key) const {
    const auto it = object_.find(key);
    return it == object_.end() ? nullptr : &*it;
  }
  std::string field(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    fail_at(path_, 0, 0, field(key), what);
  }
  const json& required(const std::string& key) const {
    const json* v = get(key);
    if (v == nullptr) {
      fail(key, "missing");
    }
    return *v;
  }

  std::string text(const std::string& key) const { return as_text(key, required(key)); }
  std::string optional_text(const std::string& key) const {
    const json* v = get(key);
    return v == nullptr || v->is_null() ? "" : as_text(key, *v);
  }
  double number(const std::string& key) const {
    return as_number(field(key), required(key), "a number");
  }
  // Absent or null: not known (e.g. an event whose response never came).
  std::optional<double> optional_number(const std::string& key) const {
    const json* v = get(key);
    if (v == nullptr || v->is_null()) {
      return std::nullopt;
    }
    return as_number(field(key), *v, "a number or null");
  }
  bool boolean(const std::string& key) const {
    const json& v = required(key);
    if (!v.is_boolean()) {
      fail(key, "expected true or false, got " + json_type_name(v));
    }
    return v.get<bool>();
  }
  // An array of numbers, of `size` entries unless size is 0; empty when absent or null (a figure
  // not measured).
  std::vector<double> numbers(const std::string& key, std::size_t size = 0) const {
    const json* v = get(key);
    if (v == nullptr || v->is_null()) {
      return {};
    }
    if (!v->is_array() || (size > 0 && v->size() != size)) {
      fail(key, "expected an array of " + (size > 0 ? std::to_string(size) + " " : "") +
                    "numbers, got " + json_type_name(*v) +
                    (v->is_array() ? " of " + std::to_string(v->size()) : ""));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < v->size(); ++i) {
      out.push_back(as_number(field(key) + "[" + std::to_string(i) + "]", (*v)[i], "a number"));
    }
    return out;
  }
  // The entries of an array of objects; empty when absent.
  std::vector<JsonFields> objects(const std::string& key) const {
    const json* v = get(key);
    if (v == nullptr) {
      return {};
    }
    return entries(path_, *v, field(key));
  }
  std::optional<JsonFields> object(const std::string& key) const {
    const json* v = get(key);
    if (v == nullptr) {
      return std::nullopt;
    }
    return JsonFields(path_, *v, field(key));
  }

 private:
  double as_number(const std::string& name, const json& v, const std::string& expected) const {
    if (!v.is_number()) {
      fail_at(path_, 0, 0, name, "expected " + expected + ", got " + json_type_name(v));
    }
    return v.get<double>();
  }
  std::string as_text(const std::string& key, const json& v) const {
    if (!v.is_string()) {
      fail(key, "expected a string, got " + json_type_name(v));
    }
    return v.get<std::string>();
  }

  std::string path_;
  const json& object_;
  std::string prefix_;
};

}  // namespace mrtsltp::report::detail
