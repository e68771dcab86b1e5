#include "mrtsltp/report/files/suite.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "json_fields.hpp"
#include "mrtsltp/io/atomic_file.hpp"
#include "mrtsltp/io/message_text.hpp"
#include "mrtsltp/report/page/run_report.hpp"
#include "xml_text.hpp"

namespace mrtsltp::report {

namespace {

using detail::JsonFields;
using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The parts of summary.json that are the scenario's settings or lists, not figures of the run.
const std::set<std::string> kNotFigures = {"limits", "render", "thresholds", "events", "faults"};

void collect_figures(const json& object, const std::string& prefix,
                     std::map<std::string, double>& figures) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (prefix.empty() && kNotFigures.count(it.key())) continue;
    if (it->is_object()) {
      collect_figures(*it, key, figures);
    } else if (it->is_number()) {
      figures[key] = it->get<double>();
    } else if (prefix.empty() && it->is_array() && !it->empty() &&
               std::all_of(it->begin(), it->end(), [](const json& v) { return v.is_number(); })) {
      // Per-axis lists (max_torque_ratio, ...): the largest entry, what their thresholds check.
      double largest = -std::numeric_limits<double>::infinity();
      for (const json& v : *it) largest = std::max(largest, v.get<double>());
      figures[key] = largest;
    }
  }
}

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// The readers share the run report's typed fields, whose errors are the report's; a suite's callers
// take a SuiteError.
template <typename Read>
auto as_suite_error(Read read) -> decltype(read()) {
  try {
    return read();
  } catch (const RunReportError& e) {
    throw SuiteError(e.what());
  }
}

// A threshold's value or limit: a number, or null when not measured (NaN here); a run's own
// summary.json may also have text there (an expected fault, as the report reads it: NaN here).
double threshold_number(const JsonFields& t, const std::string& key, bool text_allowed) {
  const json& v = t.required(key);
  if (v.is_number()) return v.get<double>();
  if (v.is_null() || (text_allowed && v.is_string())) return kNaN;
  t.fail(key, std::string(text_allowed ? "expected a number, a string or null"
                                       : "expected a number or null") +
                  ", got " + detail::json_type_name(v));
}

ThresholdOutcome read_threshold(const JsonFields& t, bool text_allowed) {
  return {t.text("name"), threshold_number(t, "value", text_allowed),
          threshold_number(t, "limit", text_allowed), t.boolean("passed"),
          t.optional_text("detail")};
}

std::string shortest(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

const char* verdict_name(FigureComparison::Verdict v) {
  switch (v) {
    case FigureComparison::Verdict::Worse: return "worse";
    case FigureComparison::Verdict::Better: return "better";
    case FigureComparison::Verdict::Same: return "same";
  }
  return "";
}

FigureComparison::Verdict read_verdict(const JsonFields& f) {
  const std::string name = f.text("verdict");
  if (name == "worse") return FigureComparison::Verdict::Worse;
  if (name == "better") return FigureComparison::Verdict::Better;
  if (name == "same") return FigureComparison::Verdict::Same;
  f.fail("verdict", "expected worse, better or same, got " + io::quoted(name));
}

}  // namespace

bool BaselineResult::worse() const {
  for (const FigureComparison& f : figures) {
    if (f.verdict == FigureComparison::Verdict::Worse) return true;
  }
  return false;
}

double figure(const ScenarioResult& result, const std::string& key) {
  const auto it = result.figures.find(key);
  return it == result.figures.end() ? kNaN : it->second;
}

ScenarioResult read_scenario_result(const std::string& run_dir, const std::string& directory) {
  const std::string path = run_dir + "/summary.json";
  return as_suite_error([&] {
    const json s = detail::parse_json_file(path);
    const JsonFields f(path, s, "");
    ScenarioResult r;
    r.scenario = f.text("scenario");
    r.directory = directory;
    r.passed = f.boolean("passed");
    r.end = f.optional_text("end");
    r.error = f.optional_text("error");
    if (const std::optional<JsonFields> variant = f.object("variant")) {
      // The values are YAML text; anything else is shown as its JSON.
      for (const std::string& key : variant->keys()) {
        const json& v = variant->required(key);
        r.variant.emplace_back(key, v.is_string() ? v.get<std::string>() : v.dump());
      }
      r.sweep = f.optional_text("sweep");
    }
    collect_figures(s, "", r.figures);
    for (const JsonFields& t : f.objects("thresholds"))
      r.thresholds.push_back(read_threshold(t, true));
    return r;
  });
}

void write_error_summary(const std::string& run_dir, const std::string& scenario,
                         const std::string& message) {
  ordered_json s;
  s["scenario"] = scenario;
  s["passed"] = false;
  s["end"] = "error";
  s["error"] = message;
  s["thresholds"] = json::array();
  io::write_file_atomic(run_dir + "/summary.json", s.dump(2) + "\n");
}

std::string runs_json(const std::vector<ScenarioResult>& results) {
  ordered_json list = ordered_json::array();
  for (const ScenarioResult& r : results) {
    ordered_json e;
    e["scenario"] = r.scenario;
    e["passed"] = r.passed;
    e["directory"] = r.directory;
    e["end"] = r.end;
    if (!r.error.empty()) e["error"] = r.error;
    if (!r.variant.empty()) {
      ordered_json v = ordered_json::object();
      for (const auto& [key, value] : r.variant) v[key] = value;
      e["variant"] = v;
      e["sweep"] = r.sweep;
    }
    ordered_json figures = ordered_json::object();
    for (const auto& [key, value] : r.figures) figures[key] = finite_or_null(value);
    e["figures"] = figures;
    ordered_json thresholds = ordered_json::array();
    for (const ThresholdOutcome& t : r.thresholds) {
      thresholds.push_back({{"name", t.name},
                            {"value", finite_or_null(t.value)},
                            {"limit", finite_or_null(t.limit)},
                            {"passed", t.passed},
                            {"detail", t.detail}});
    }
    e["thresholds"] = thresholds;
    if (r.baseline.compared || r.baseline.missing) {
      ordered_json b;
      b["with"] = r.baseline.with;
      b["missing"] = r.baseline.missing;
      b["worse"] = r.baseline.worse();
      ordered_json figures_compared = ordered_json::array();
      for (const FigureComparison& f : r.baseline.figures) {
        figures_compared.push_back({{"figure", f.figure},
                                    {"baseline", f.baseline},
                                    {"value", f.value},
                                    {"allowed", f.allowed},
                                    {"verdict", verdict_name(f.verdict)}});
      }
      b["figures"] = figures_compared;
      e["baseline"] = b;
    }
    list.push_back(e);
  }
  return list.dump(2) + "\n";
}

std::vector<ScenarioResult> read_runs_json(const std::string& path) {
  return as_suite_error([&] {
    const json list = detail::parse_json_file(path);
    if (!list.is_array())
      detail::fail_at(path, 0, 0, "",
                      "expected an array of runs, got " + detail::json_type_name(list));
    std::vector<ScenarioResult> results;
    for (const JsonFields& e : JsonFields::entries(path, list, "runs")) {
      ScenarioResult r;
      r.scenario = e.text("scenario");
      r.passed = e.boolean("passed");
      r.directory = e.text("directory");
      r.end = e.optional_text("end");
      r.error = e.optional_text("error");
      if (const std::optional<JsonFields> variant = e.object("variant")) {
        for (const std::string& key : variant->keys())
          r.variant.emplace_back(key, variant->text(key));
        r.sweep = e.optional_text("sweep");
      }
      // Null: not measured in that run.
      if (const std::optional<JsonFields> figures = e.object("figures")) {
        for (const std::string& key : figures->keys())
          r.figures[key] = figures->optional_number(key).value_or(kNaN);
      }
      for (const JsonFields& t : e.objects("thresholds"))
        r.thresholds.push_back(read_threshold(t, false));
      if (const std::optional<JsonFields> b = e.object("baseline")) {
        r.baseline.with = b->text("with");
        r.baseline.missing = b->boolean("missing");
        r.baseline.compared = !r.baseline.missing;
        b->required("figures");
        for (const JsonFields& f : b->objects("figures")) {
          r.baseline.figures.push_back({f.text("figure"), f.number("baseline"), f.number("value"),
                                        f.number("allowed"), read_verdict(f)});
        }
      }
      results.push_back(std::move(r));
    }
    return results;
  });
}

std::string suite_junit_xml(const std::string& suite_name,
                            const std::vector<ScenarioResult>& results) {
  int failures = 0, errors = 0;
  for (const ScenarioResult& r : results) {
    if (r.end == "error") {
      ++errors;
    } else if (!r.ok()) {
      ++failures;
    }
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<testsuites><testsuite name=\"" << xml_escape(suite_name) << "\" tests=\"" << results.size()
    << "\" failures=\"" << failures << "\" errors=\"" << errors << "\">\n";
  for (const ScenarioResult& r : results) {
    const double wall = figure(r, "wall_s");
    x << "  <testcase classname=\"" << xml_escape(suite_name) << "\" name=\""
      << xml_escape(r.scenario) << "\"";
    if (std::isfinite(wall)) x << " time=\"" << wall << "\"";
    x << ">";
    std::string failed;
    for (const ThresholdOutcome& t : r.thresholds) {
      if (t.passed) continue;
      failed += (failed.empty() ? "" : "; ") + t.name + ": ";
      failed += std::isfinite(t.value) ? "value " + shortest(t.value) + ", limit " +
                                             shortest(t.limit) + " (" + t.detail + ")"
                                       : t.detail;
    }
    for (const FigureComparison& f : r.baseline.figures) {
      if (f.verdict != FigureComparison::Verdict::Worse) continue;
      failed += (failed.empty() ? "" : "; ") + f.figure + ": " + shortest(f.value) +
                " is worse than the baseline's " + shortest(f.baseline) + " (at most " +
                shortest(f.allowed) + " allowed)";
    }
    if (r.end == "error") {
      x << "<error message=\"" << xml_escape(r.error) << "\"/>";
    } else if (!failed.empty() || !r.ok()) {
      x << "<failure message=\"" << xml_escape(failed.empty() ? "failed" : failed) << "\"/>";
    }
    x << "</testcase>\n";
  }
  x << "</testsuite></testsuites>\n";
  return x.str();
}

}  // namespace mrtsltp::report
