#include "mrtsltp/report/files/suite.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "mrtsltp/io/atomic_file.hpp"
#include "xml_text.hpp"

namespace mrtsltp::report {

namespace {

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

double number_or_nan(const json& v) { return v.is_number() ? v.get<double>() : kNaN; }
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SuiteError(path + ": cannot be read");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw SuiteError(path + ": not valid JSON: " + e.what());
  }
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

FigureComparison::Verdict verdict_from(const std::string& path, const std::string& name) {
  if (name == "worse") return FigureComparison::Verdict::Worse;
  if (name == "better") return FigureComparison::Verdict::Better;
  if (name == "same") return FigureComparison::Verdict::Same;
  throw SuiteError(path + ": baseline verdict '" + name + "' is not worse, better or same");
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
  const json s = parse_file(path);
  if (!s.is_object() || !s.contains("scenario") || !s["scenario"].is_string() ||
      !s.contains("passed") || !s["passed"].is_boolean())
    throw SuiteError(path + ": not a run's summary (no scenario name or verdict)");
  ScenarioResult r;
  r.scenario = s["scenario"].get<std::string>();
  r.directory = directory;
  r.passed = s["passed"].get<bool>();
  r.end = s.value("end", std::string());
  r.error = s.value("error", std::string());
  if (s.contains("variant") && s["variant"].is_object()) {
    for (auto it = s["variant"].begin(); it != s["variant"].end(); ++it)
      r.variant.emplace_back(it.key(), it->is_string() ? it->get<std::string>() : it->dump());
    r.sweep = s.value("sweep", std::string());
  }
  collect_figures(s, "", r.figures);
  if (s.contains("thresholds") && s["thresholds"].is_array()) {
    for (const json& t : s["thresholds"]) {
      if (!t.is_object()) continue;
      r.thresholds.push_back({t.value("name", std::string()),
                              number_or_nan(t.value("value", json())),
                              number_or_nan(t.value("limit", json())), t.value("passed", false),
                              t.value("detail", std::string())});
    }
  }
  return r;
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
  const json list = parse_file(path);
  if (!list.is_array()) throw SuiteError(path + ": expected a list of runs");
  std::vector<ScenarioResult> results;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    const std::string where = path + ": run " + std::to_string(i + 1);
    try {
      ScenarioResult r;
      r.scenario = e.at("scenario").get<std::string>();
      r.passed = e.at("passed").get<bool>();
      r.directory = e.at("directory").get<std::string>();
      r.end = e.value("end", std::string());
      r.error = e.value("error", std::string());
      if (e.contains("variant")) {
        for (auto it = e["variant"].begin(); it != e["variant"].end(); ++it)
          r.variant.emplace_back(it.key(), it->get<std::string>());
        r.sweep = e.value("sweep", std::string());
      }
      if (e.contains("figures")) {
        for (auto it = e["figures"].begin(); it != e["figures"].end(); ++it)
          r.figures[it.key()] = number_or_nan(*it);
      }
      if (e.contains("thresholds")) {
        for (const json& t : e["thresholds"]) {
          r.thresholds.push_back({t.at("name").get<std::string>(), number_or_nan(t.at("value")),
                                  number_or_nan(t.at("limit")), t.at("passed").get<bool>(),
                                  t.value("detail", std::string())});
        }
      }
      if (e.contains("baseline")) {
        const json& b = e["baseline"];
        r.baseline.with = b.at("with").get<std::string>();
        r.baseline.missing = b.at("missing").get<bool>();
        r.baseline.compared = !r.baseline.missing;
        for (const json& f : b.at("figures")) {
          r.baseline.figures.push_back({f.at("figure").get<std::string>(),
                                        f.at("baseline").get<double>(), f.at("value").get<double>(),
                                        f.at("allowed").get<double>(),
                                        verdict_from(path, f.at("verdict").get<std::string>())});
        }
      }
      results.push_back(std::move(r));
    } catch (const json::exception& x) {
      throw SuiteError(where + ": " + x.what());
    }
  }
  return results;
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
