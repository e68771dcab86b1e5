// load_scenario: reads the file, parses it into one YAML document, and hands each top-level key to
// its section reader (sections.hpp). Messages name the scenario as the caller gave it;
// the Scenario holds absolute paths.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sections.hpp"
#include "sweep.hpp"
#include "utf8.hpp"

namespace mrtsltp::sim {

namespace fs = std::filesystem;

namespace scenario_detail {

std::string resolve_file(const Value& value, const fs::path& directory) {
  const std::string text = value.text();
  if (text.empty()) value.fail("expected a file name, got nothing");
  const fs::path given(text);
  const fs::path resolved = (given.is_absolute() ? given : directory / given).lexically_normal();
  std::error_code error;
  const fs::file_status status = fs::status(resolved, error);
  if (!fs::exists(status)) value.fail("file not found: " + resolved.string());
  if (!fs::is_regular_file(status)) value.fail("not a regular file: " + resolved.string());
  return resolved.string();
}

namespace {

bool is_utf8(const std::string& text) { return valid_utf8_prefix(text) == text.size(); }

// A scenario is a page of settings; joint paths that need more belong in a CSV file. yaml-cpp
// holds about 100 bytes per byte of a list of numbers, so this also bounds the memory a file takes.
constexpr std::uintmax_t kMaxScenarioBytes = 1u << 20;

std::string read_text(const std::string& path) {
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (!fs::exists(status)) fail(path, 0, 0, "", "file not found");
  if (!fs::is_regular_file(status)) fail(path, 0, 0, "", "not a regular file");
  if (fs::file_size(path, error) > kMaxScenarioBytes)
    fail(path, 0, 0, "",
         "the file is larger than 1 MiB (long joint paths belong in a CSV file, path.joints.csv)");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) fail(path, 0, 0, "", "cannot read the file");
  return text.str();
}

// The name names the run's output folder (`mrtsltp run DIR` writes OUTDIR/NAME/), so it is kept
// to characters that are safe in a file name on every system.
bool valid_name(const std::string& name) {
  return !name.empty() && name.size() <= 100 && name.front() != '.' &&
         name.find_first_not_of(
             "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-") ==
             std::string::npos;
}

std::string read_name(const std::optional<Value>& value, const std::string& file) {
  constexpr const char* kRule =
      "must be 1 to 100 letters, digits, '.', '_' or '-', not starting with '.'";
  if (!value) {
    const std::string stem = fs::path(file).stem().string();
    if (!valid_name(stem))
      fail(file, 0, 0, "name",
           std::string("not given, and the file's name ") + quoted(stem) + " " + kRule);
    return stem;
  }
  const std::string name = value->text();
  if (!valid_name(name)) value->fail(std::string(kRule) + ", got " + quoted(name));
  return name;
}

std::string read_model(const std::optional<Value>& value, const std::string& file,
                       const fs::path& directory) {
  if (value) return resolve_file(*value, directory);
  // Scenarios live in scenarios/, the models next to it in models/; a scenario elsewhere gets the
  // robot of the source tree this program was built from.
  const fs::path beside = (directory / "../models/robot6.xml").lexically_normal();
  const fs::path built = fs::path(MRTSLTP_MODELS_DIR) / "robot6.xml";
  std::error_code error;
  if (fs::is_regular_file(beside, error)) return beside.string();
  if (fs::is_regular_file(built, error)) return built.string();
  fail(file, 0, 0, "model",
       "not given, and neither default exists: " + beside.string() + " (../models/robot6.xml " +
           "relative to the scenario) nor " + built.string());
}

}  // namespace
}  // namespace scenario_detail

Scenario load_scenario(const std::string& path) { return load_scenario(path, 0); }

std::size_t scenario_variant_count(const std::string& path) {
  using namespace scenario_detail;
  return Sweep(&path, parse_document(path, read_text(path))).size();
}

Scenario load_scenario(const std::string& path, std::size_t variant) {
  using namespace scenario_detail;
  std::error_code error;
  const fs::path file = fs::absolute(path, error).lexically_normal();
  // The file's name is in the record (summary.json, UTF-8) and in every message. (The names the
  // file gives, model and CSV, are UTF-8 once its text is, and resolved against this path.)
  if (!is_utf8(file.string()))
    fail(path, 0, 0, "",
         "the file name is not UTF-8" +
             std::string(file.string() == path ? "" : " (its absolute path)") + "; rename it");
  const std::string text = read_text(path);
  const YAML::Node document = parse_document(path, text);
  const Sweep sweep(&path, document);
  if (variant >= sweep.size())
    throw std::invalid_argument(path + ": variant " + std::to_string(variant) + " of " +
                                std::to_string(sweep.size()));
  const std::vector<std::pair<std::string, std::string>> swept = sweep.apply(variant);
  const Map top =
      root_value(&path, document, &sweep.keys())
          .map({"name", "description", "model", "max_sim_time_s", "limits", "planner", "path",
                "events", "plant", "drive", "bus", "faults", "thresholds", "render"});
  Scenario scenario;
  const fs::path directory = file.parent_path();
  scenario.file = file.string();
  scenario.name = read_name(top.get("name"), path);
  if (!swept.empty()) {
    // The name plus the values; a long one (a name is at most 100 characters) plus the number.
    scenario.sweep_name = scenario.name;
    const std::string named = scenario.name + sweep.name_suffix(variant);
    scenario.name = named.size() <= 100
                        ? named
                        : scenario.name.substr(0, 80) + "-" + std::to_string(variant + 1);
    scenario.sweep = swept;
  }
  if (auto v = top.get("description")) scenario.description = v->text();
  scenario.model_file = read_model(top.get("model"), path, directory);
  // The default model's errors (a frame larger than its offscreen buffer) are reported where an
  // absent key is: at its map's position, here the document's start.
  const Value model_at = top.has("model") ? *top.get("model") : top.self();
  scenario.model_origin = where(path, model_at.line(), model_at.column(), "model");
  // Read first: every time in the file must lie within the run.
  if (auto v = top.get("max_sim_time_s")) {
    scenario.max_sim_time_s = v->positive();
    if (scenario.max_sim_time_s > kMaxSimTime)
      v->fail("must be at most " + number_text(kMaxSimTime) + " s, got " + v->text());
  }
  scenario.limits = read_limits(top.get("limits"));
  scenario.planner = read_planner(top.get("planner"));
  scenario.path = read_path(top.require("path"), directory);
  scenario.events = read_events(top.get("events"), scenario);
  scenario.plant = read_plant(top.get("plant"));
  scenario.drive = read_drive(top.get("drive"));
  scenario.bus = read_bus(top.get("bus"), scenario);
  scenario.faults = read_faults(top.get("faults"), scenario, scenario.drive.cycle_time_s);
  scenario.thresholds = read_thresholds(top.get("thresholds"));
  scenario.render = read_render(top.get("render"), scenario);
  return scenario;
}

}  // namespace mrtsltp::sim
