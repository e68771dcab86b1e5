// libFuzzer target: the scenario loader (sim/scenario) on arbitrary bytes, as `mrtsltp check`
// reads a file short of loading its model with MuJoCo.
//
// The bytes are the file DIR/scenarios/fuzz.yaml, in a folder made once per process beside which
// models/ and examples/ are the repository's (so that the default model, `model:
// ../models/robot6.xml` and `joints: {csv: ../examples/...}` resolve as in scenarios/) and
// in.csv is a short joint CSV. Each execution counts the sweep's variants, loads the first two
// and the last, and computes each one's joint input (rough interpolation and inverse
// kinematics: the reachability check) when it is small enough for the per-input timeout (below).
// What is checked (a broken promise aborts):
// - the only exception is ScenarioError, which `check` and `run` turn into exit 2; anything else
//   (yaml-cpp's own exceptions, std::out_of_range, bad_alloc) would be an internal error, exit 3;
// - its message is one printable line that starts with the file's name and a colon
//   ("FILE:LINE:COLUMN: field.path: what");
// - a loaded scenario has a name, at least one variant, and a joint input of 2 positions or more,
//   6 axes, all finite.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "mrtsltp/io/message_text.hpp"
#include "mrtsltp/sim/scenario/scenario.hpp"
#include "sections.hpp"

namespace {

namespace fs = std::filesystem;

[[noreturn]] void violated(const std::string& what) {
  std::fprintf(stderr, "scenario_fuzzer: invariant violated: %s\n", what.c_str());
  std::abort();
}

fs::path folder;
std::string scenario_file;

void remove_folder() {
  std::error_code error;
  fs::remove_all(folder, error);
}

// The folder with scenarios/, models/ and examples/, once per process.
void make_folder() {
  std::string name = (fs::temp_directory_path() / "mrtsltp-scenario-fuzzer-XXXXXX").string();
  if (!::mkdtemp(name.data())) violated("cannot make a temporary folder");
  folder = name;
  std::atexit(remove_folder);
  const fs::path models = fs::path(MRTSLTP_MODELS_DIR);
  fs::create_directory(folder / "scenarios");
  fs::create_directory_symlink(models, folder / "models");
  fs::create_directory_symlink(models.parent_path() / "examples", folder / "examples");
  std::ofstream(folder / "scenarios" / "in.csv")
      << "t,q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0,0\n0.5,0.1,0,0,0,0,-0.1\n1,0.2,0.1,0,0,0,-0.2\n";
  scenario_file = (folder / "scenarios" / "fuzz.yaml").string();
}

void check_message(const std::string& message) {
  if (message.rfind(scenario_file + ":", 0) != 0)
    violated("the message does not start with the file's name: " + message);
  if (mrtsltp::io::escaped(message) != message)
    violated("the message is not one printable line: " + mrtsltp::io::escaped(message));
}

// The loader lets task-space pieces make up to 1 000 000 rough-interpolation positions (about 5 s
// of inverse kinematics in a release build, some 30 times that under the sanitizers, so far beyond
// the per-input timeout of scripts/fuzz.sh): a path of more is loaded but not inverted. 10 000 is
// 13 times the largest bundled scenario's and costs about 2 s of CPU here.
constexpr double kMaxInvertedPositions = 10'000;

// The positions the pieces make, counted as the loader counts them (read_pieces).
double task_space_positions(const mrtsltp::sim::Scenario& scenario) {
  namespace detail = mrtsltp::sim::scenario_detail;
  double positions = 0;
  for (const mrtsltp::sim::TaskPiece& piece : scenario.path.pieces) {
    const double duration =
        detail::piece_profile(piece, detail::piece_path(piece).length_mm()).duration_s();
    positions += duration / scenario.path.rough_period_s + 1;
  }
  return positions;
}

void load(std::size_t variant) {
  const mrtsltp::sim::Scenario scenario = mrtsltp::sim::load_scenario(scenario_file, variant);
  if (scenario.name.empty()) violated("a scenario without a name");
  if (scenario.path.source == mrtsltp::sim::PathConfig::Source::TaskSpace &&
      task_space_positions(scenario) > kMaxInvertedPositions)
    return;
  const mrtsltp::planner::Waypoints input = mrtsltp::sim::joint_input(scenario);
  if (input.positions.size() < 2) violated("a joint input of fewer than 2 positions");
  for (const Eigen::VectorXd& q : input.positions) {
    if (q.size() != 6 || !q.allFinite()) violated("a joint position that is not 6 finite values");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (folder.empty()) make_folder();
  {
    std::ofstream file(scenario_file, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!file) violated("cannot write " + scenario_file);
  }
  try {
    const std::size_t variants = mrtsltp::sim::scenario_variant_count(scenario_file);
    if (variants < 1) violated("no variant");
    for (std::size_t v = 0; v < variants && v < 2; ++v) load(v);
    if (variants > 2) load(variants - 1);
  } catch (const mrtsltp::sim::ScenarioError& e) {
    check_message(e.what());
  } catch (const std::exception& e) {
    violated(std::string("an exception that is not a ScenarioError: ") + e.what());
  }
  return 0;
}
