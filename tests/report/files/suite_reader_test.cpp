// The suite's readers of runs.json and of a run's summary.json (files/suite.hpp), as properties
// over every field: each value replaced by one of every JSON type is read when the schema
// (docs/scale.md, docs/run-output.md) allows that type there and refused otherwise, with one line
// naming the file and that field's path; each key removed is refused as missing exactly when it is
// required. Never nlohmann's own message.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "mrtsltp/report/files/suite.hpp"
#include "report_test_support.hpp"

namespace mrtsltp::report {
namespace {

using nlohmann::json;
using test::ScratchDir;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A suite with every part runs.json has: a sweep variant that ended with an error, a figure and a
// threshold not measured (null), a baseline comparison; and a plain run.
std::vector<ScenarioResult> full_suite() {
  ScenarioResult variant;
  variant.scenario = "arc-2";
  variant.directory = "arc-2";
  variant.end = "error";
  variant.error = "the drives did not reach Operation enabled";
  variant.variant = {{"planner.filter_taps", "20"}};
  variant.sweep = "arc";
  variant.figures = {{"duration_s", 0.94}, {"realtime_factor", kNaN}};
  variant.thresholds = {{"max_duration_s", 0.94, 1.0, true, "0.94 s <= 1 s"},
                        {"must_end_at_rest", kNaN, kNaN, false, "not measured"}};
  variant.baseline.compared = true;
  variant.baseline.with = "baselines/ci";
  variant.baseline.figures = {{"duration_s", 0.9, 0.94, 0.99, FigureComparison::Verdict::Same}};
  ScenarioResult plain;
  plain.scenario = "line";
  plain.directory = "line";
  plain.passed = true;
  plain.end = "finished";
  return {variant, plain};
}

// The JSON types, one letter each, and a value of each.
const std::map<char, json> kValueOfType = {{'n', 1.5},           {'s', "x"},
                                           {'b', true},          {'0', nullptr},
                                           {'a', json::array()}, {'o', json::object()}};

struct Field {
  json::json_pointer pointer;
  std::string path;    // as the readers name it: "runs[0].figures.duration_s"
  std::string schema;  // the same with indices as [] and the keys of a map as *
};

// Every value below `node`, depth first.
void collect_fields(const json& node, const Field& at, std::vector<Field>& out) {
  out.push_back(at);
  if (node.is_array()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      collect_fields(node[i],
                     {at.pointer / i, at.path + "[" + std::to_string(i) + "]", at.schema + "[]"},
                     out);
    }
  } else if (node.is_object()) {
    // runs.json's figures and variant, and summary.json's variant, are maps of any keys.
    const bool map = at.schema.size() >= 7 &&
                     (at.schema.compare(at.schema.size() - 7, 7, "figures") == 0 ||
                      at.schema.compare(at.schema.size() - 7, 7, "variant") == 0) &&
                     at.schema.find("baseline") == std::string::npos;
    for (const auto& [key, value] : node.items()) {
      const std::string dot = at.path.empty() ? "" : ".";
      collect_fields(
          value, {at.pointer / key, at.path + dot + key, at.schema + dot + (map ? "*" : key)}, out);
    }
  }
}

// The first line of what the reader said, or "" when it read the file.
std::string read_error(const std::function<void()>& read) {
  try {
    read();
    return "";
  } catch (const SuiteError& e) {
    return e.what();
  }
}

void write(const std::string& path, const json& value) { std::ofstream(path) << value.dump(2); }

// For every field of `valid` (the root excluded): each type it may take by `accepted` (schema ->
// the letters of kValueOfType) is read, each other refused naming the field; each key removed is
// refused as missing exactly when its schema is in `required`.
void check_every_field(const std::string& file, const json& valid,
                       const std::function<void()>& read, const std::string& root_name,
                       const std::map<std::string, std::string>& accepted,
                       const std::set<std::string>& required) {
  ASSERT_EQ(read_error([&] {
              write(file, valid);
              read();
            }),
            "");
  std::vector<Field> fields;
  if (valid.is_array()) {
    for (std::size_t i = 0; i < valid.size(); ++i) {
      collect_fields(
          valid[i],
          {json::json_pointer() / i, root_name + "[" + std::to_string(i) + "]", root_name + "[]"},
          fields);
    }
  } else {
    for (const auto& [key, value] : valid.items())
      collect_fields(value, {json::json_pointer() / key, key, key}, fields);
  }
  std::set<std::string> schemas_seen, required_seen;
  for (const Field& f : fields) {
    SCOPED_TRACE(f.path);
    schemas_seen.insert(f.schema);
    ASSERT_TRUE(accepted.count(f.schema)) << "no schema for " << f.schema;
    for (const auto& [type, value] : kValueOfType) {
      json changed = valid;
      changed[f.pointer] = value;
      write(file, changed);
      const std::string error = read_error(read);
      if (accepted.at(f.schema).find(type) != std::string::npos) {
        EXPECT_EQ(error, "") << "type " << type;
        continue;
      }
      // An object in place of one with required keys is refused for the first key it lacks.
      EXPECT_TRUE(error.rfind(file + ": field '" + f.path + "'", 0) == 0 ||
                  error.rfind(file + ": field '" + f.path + ".", 0) == 0)
          << "type " << type << ": " << error;
      EXPECT_TRUE(error.find("expected") != std::string::npos ||
                  error.find("': missing") != std::string::npos)
          << error;
      EXPECT_EQ(error.find('\n'), std::string::npos) << error;
      EXPECT_EQ(error.find("json.exception"), std::string::npos) << error;
    }
    if (!valid[f.pointer.parent_pointer()].is_object()) continue;  // an entry of a list
    json removed = valid;
    removed[f.pointer.parent_pointer()].erase(f.pointer.back());
    write(file, removed);
    const std::string error = read_error(read);
    if (required.count(f.schema)) {
      required_seen.insert(f.schema);
      EXPECT_EQ(error, file + ": field '" + f.path + "': missing");
    } else {
      EXPECT_EQ(error, "");
    }
  }
  // The valid file has every field the schema names, so that each was tried.
  for (const auto& [schema, types] : accepted) EXPECT_TRUE(schemas_seen.count(schema)) << schema;
  EXPECT_EQ(required_seen, required);
}

TEST(SuiteReaders, EveryFieldOfRunsJsonIsTypedAndNamedByItsPath) {
  const ScratchDir dir;
  const std::string file = dir.file("runs.json");
  const json valid = json::parse(runs_json(full_suite()));
  // docs/scale.md, "What a suite writes": optional strings may also be null (as if absent).
  const std::map<std::string, std::string> accepted = {
      {"runs[]", ""},
      {"runs[].scenario", "s"},
      {"runs[].passed", "b"},
      {"runs[].directory", "s"},
      {"runs[].end", "s0"},
      {"runs[].error", "s0"},
      {"runs[].variant", "o"},
      {"runs[].variant.*", "s"},
      {"runs[].sweep", "s0"},
      {"runs[].figures", "o"},
      {"runs[].figures.*", "n0"},  // null: not measured
      {"runs[].thresholds", "a"},
      {"runs[].thresholds[]", ""},
      {"runs[].thresholds[].name", "s"},
      {"runs[].thresholds[].value", "n0"},
      {"runs[].thresholds[].limit", "n0"},
      {"runs[].thresholds[].passed", "b"},
      {"runs[].thresholds[].detail", "s0"},
      {"runs[].baseline", ""},
      {"runs[].baseline.with", "s"},
      {"runs[].baseline.missing", "b"},
      {"runs[].baseline.worse", "nsb0ao"},  // written for people; the reader recomputes it
      {"runs[].baseline.figures", "a"},
      {"runs[].baseline.figures[]", ""},
      {"runs[].baseline.figures[].figure", "s"},
      {"runs[].baseline.figures[].baseline", "n"},
      {"runs[].baseline.figures[].value", "n"},
      {"runs[].baseline.figures[].allowed", "n"},
      {"runs[].baseline.figures[].verdict", ""},  // a string, one of three words: not "x"
  };
  const std::set<std::string> required = {"runs[].scenario",
                                          "runs[].passed",
                                          "runs[].directory",
                                          "runs[].thresholds[].name",
                                          "runs[].thresholds[].value",
                                          "runs[].thresholds[].limit",
                                          "runs[].thresholds[].passed",
                                          "runs[].baseline.with",
                                          "runs[].baseline.missing",
                                          "runs[].baseline.figures",
                                          "runs[].baseline.figures[].figure",
                                          "runs[].baseline.figures[].baseline",
                                          "runs[].baseline.figures[].value",
                                          "runs[].baseline.figures[].allowed",
                                          "runs[].baseline.figures[].verdict"};
  check_every_field(
      file, valid, [&] { read_runs_json(file); }, "runs", accepted, required);

  write(file, json::object());
  EXPECT_EQ(read_error([&] { read_runs_json(file); }),
            file + ": expected an array of runs, got an object");
  write(file, valid);
  std::vector<ScenarioResult> read = read_runs_json(file);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].figures.at("duration_s"), 0.94);
  EXPECT_TRUE(std::isnan(read[0].figures.at("realtime_factor")));  // null: not measured
  EXPECT_TRUE(std::isnan(read[0].thresholds.at(1).value));
}

TEST(SuiteReaders, TheFieldsOfASummaryThatASuiteReadsAreTypedAndNamedByTheirPath) {
  const ScratchDir dir;
  const std::string file = dir.file("summary.json");
  // What read_scenario_result takes besides the figures, which are whatever numbers it holds.
  const json valid = json::parse(R"({
      "scenario": "arc-2", "variant": {"planner.filter_taps": "20"}, "sweep": "arc",
      "passed": false, "end": "error", "error": "the bus did not come up",
      "thresholds": [{"name": "max_duration_s", "limit": 1.0, "value": 0.94, "passed": true,
                      "detail": "0.94 s <= 1 s"},
                     {"name": "expected_fault", "limit": "watchdog", "value": null,
                      "passed": false, "detail": "no fault"}]})");
  const std::map<std::string, std::string> accepted = {
      {"scenario", "s"},
      {"variant", "o"},
      {"variant.*", "nsb0ao"},  // YAML text; anything else is shown as its JSON
      {"sweep", "s0"},
      {"passed", "b"},
      {"end", "s0"},
      {"error", "s0"},
      {"thresholds", "a"},
      {"thresholds[]", ""},
      {"thresholds[].name", "s"},
      {"thresholds[].value", "ns0"},  // text: an expected fault; null: not measured
      {"thresholds[].limit", "ns0"},
      {"thresholds[].passed", "b"},
      {"thresholds[].detail", "s0"},
  };
  const std::set<std::string> required = {"scenario",           "passed",
                                          "thresholds[].name",  "thresholds[].value",
                                          "thresholds[].limit", "thresholds[].passed"};
  check_every_field(
      file, valid, [&] { read_scenario_result(dir.path().string(), "arc-2"); }, "", accepted,
      required);
  write(file, json::array());
  EXPECT_EQ(read_error([&] { read_scenario_result(dir.path().string(), "arc-2"); }),
            file + ": expected an object, got an array");
}

}  // namespace
}  // namespace mrtsltp::report
