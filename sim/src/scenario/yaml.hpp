// Reading a YAML scenario strictly, with positions: every value knows its file, its field path
// (`planner.lookahead`, `path.pieces[2].speed_mm_s`) and its line and column, so that each error is
// one line "FILE:LINE:COLUMN: field.path: what is wrong" (scenario.hpp, ScenarioError).
//
// yaml-cpp's own conversions (as<double>) accept too much (".nan", quoted numbers, "yes" for true)
// and throw exceptions without the field; this layer parses scalars itself and never lets a
// yaml-cpp exception out.
#pragma once

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mrtsltp/sim/scenario/scenario.hpp"

namespace mrtsltp::sim::scenario_detail {

// "FILE:LINE:COLUMN: FIELD", the start of a message about a value (line, column and field as for
// fail()); the file name with control and non-UTF-8 bytes as \xNN.
std::string where(const std::string& file, int line, int column, const std::string& field);

// Throws ScenarioError "FILE:LINE:COLUMN: FIELD: WHAT"; line and column are 1-based, 0 omits them,
// an empty field omits it.
[[noreturn]] void fail(const std::string& file, int line, int column, const std::string& field,
                       const std::string& what);

// Text from the file, for a message: quoted, at most 40 characters, control and non-ASCII bytes as
// \xNN so that a message stays one printable line whatever the file contains.
std::string quoted(const std::string& text);

// A number computed by the loader, for a message: up to 6 significant digits ("0.4", "1e+06").
std::string number_text(double value);

// "; did you mean 'KNOWN'?" when `word` is close to one of `known` (a typo, or a key without its
// unit suffix: io::did_you_mean), else "; expected one of: A B C".
std::string choice_hint(const std::string& word, const std::vector<std::string>& known);

class Map;

// A dotted key of the document's `sweep:` (sweep.hpp) and where it is written. A key the sweep puts
// into the document has no position of its own, so an unknown one is reported here.
struct SweptKey {
  std::string key;
  int line, column;
};
using SweptKeys = std::vector<SweptKey>;

// One value of the document, with where it is.
class Value {
 public:
  Value(const std::string* file, YAML::Node node, std::string field, int line, int column,
        const SweptKeys* swept = nullptr);

  const std::string& field() const { return field_; }
  const std::string& file() const { return *file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  [[noreturn]] void fail(const std::string& what) const;

  // What the value is, for a type error: "a map", "a list", "nothing" or the quoted scalar.
  std::string describe() const;

  bool is_map() const { return node_.IsMap(); }
  bool is_list() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }

  // Scalars. Each rejects other node kinds, quoted or tagged text where a number or a flag is
  // expected, and values that do not fit.
  double number() const;                                  // finite
  double positive() const;                                // finite and > 0
  double non_negative() const;                            // finite and >= 0
  long long integer(long long min, long long max) const;  // a whole number in [min, max]
  std::uint64_t unsigned_integer(std::uint64_t max) const;
  bool flag() const;         // true or false
  std::string text() const;  // any scalar, as written
  // A scalar that must be one of `known`; an unknown one gets a "did you mean" hint.
  std::string choice(const std::vector<std::string>& known) const;

  // Lists: the elements, with fields FIELD[i]. The sized form requires exactly n of them.
  std::vector<Value> list() const;
  std::vector<Value> list(std::size_t n) const;
  std::vector<double> numbers(std::size_t n) const;

  // A map whose keys must all be among `known` (an unknown one gets a "did you mean" hint) and
  // appear once.
  Map map(std::initializer_list<const char*> known) const;

 private:
  std::string scalar_for_number(const char* expected) const;
  friend class Map;
  // fail() about `field` rather than this value's own (Map::fail_absent).
  [[noreturn]] void fail_about(const std::string& field, const std::string& what) const;

  const std::string* file_;
  const SweptKeys* swept_;
  const SweptKey* placed_by_ = nullptr;  // the sweep key that put this map here, if it did
  YAML::Node node_;
  std::string field_;
  int line_, column_;
};

// The entries of a checked map, looked up by key.
class Map {
 public:
  explicit Map(Value self) : self_(std::move(self)) {}

  const Value& self() const { return self_; }
  bool has(const std::string& key) const;
  std::optional<Value> get(const std::string& key) const;
  // Fails at the map's position "FIELD.KEY: required key is missing" when absent.
  Value require(const std::string& key) const;
  // Fails about `key`, which the map does not hold (missing, or its default out of a range another
  // key sets), at the map's position: for a map the sweep put in place, the sweep key's.
  [[noreturn]] void fail_absent(const std::string& key, const std::string& what) const;
  // The entries among `keys` that are present, in the file's order (for "give one of" checks,
  // which report the later of two).
  std::vector<std::pair<std::string, Value>> present(const std::vector<std::string>& keys) const;
  // The field path a key of this map has (for errors about an absent key).
  std::string field_of(const std::string& key) const;

 private:
  friend class Value;
  struct Entry {
    std::string key;
    Value value;
  };
  Value self_;
  std::vector<Entry> entries_;
};

// Runs a library's own range check (a validate() or a constructor that throws
// std::invalid_argument) and reports its message at `value`.
template <class Check>
void check_with_library(const Value& value, Check&& check, const std::string& context = "") {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    value.fail(e.what() + context);
  }
}

// Parses `text` (the contents of `file`) into its one YAML document. Syntax errors become
// ScenarioError with yaml-cpp's line and column; an empty file or several documents are errors.
YAML::Node parse_document(const std::string& file, const std::string& text);

// The document's root as a Value (field path empty); `swept`, the sweep's keys (none: no sweep).
Value root_value(const std::string* file, const YAML::Node& root, const SweptKeys* swept = nullptr);

}  // namespace mrtsltp::sim::scenario_detail
