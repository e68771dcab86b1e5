// Malformed input never crashes, hangs or throws anything but ScenarioError: thousands of seeded
// random mutations of a good scenario file (and of a joint CSV it reads) must each load, with
// joint_input too, or be rejected with a ScenarioError.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "mrtsltp/sim/scenario/scenario.hpp"
#include "test_support.hpp"

namespace mrtsltp::sim {
namespace {

const char* const kGood = R"(name: fuzz-base
description: every section, for mutation
max_sim_time_s: 8
limits:
  max_velocity_rad_s: [4, 4, 4, 4, 4, 4]
  max_acceleration_rad_s2: 30
planner:
  lookahead: 100
  interpolation_period_s: 0.001
  planning_period_s: 0.02
  buffer_samples: 50
  filter_taps: 4
path:
  rough_period_s: 0.002
  ik_seed_rad: [0, 0, 0, 0, 0, 0]
  pieces:
    - kind: line
      start_mm: [93.59, 214.0, -63.34]
      end_mm: [98.09, 55.47, -537.7]
      orientation: [[-0.8979, 0.0653, 0.4354], [-0.2155, 0.7972, -0.5640], [-0.3839, -0.6002, -0.7017]]
      speed_mm_s: 1250
    - kind: arc
      middle_mm: [161.6, 3.531, -407.3]
      end_mm: [245.8, 17.6, -270.1]
      speed_mm_s: 800
      profile: s_type
      accel_mm_s2: 10000
      jerk_mm_s3: 500000
events:
  - {at_s: 0.4, override: 0.1}
  - {at_s: 2.0, stop: true}
  - {at_s: 2.5, resume: true}
drive: {use_velocity_offset: true, max_missed_frames: 3, following_error_window_rad: 0.06}
bus: {output_delay_cycles: 1, jitter_probability: 0.01, lost_cycles: [100, 200], seed: 7}
faults:
  - {at_s: 0.5, block_joint: 3}
  - {at_s: 0.6, lose_frames_s: 0.01}
thresholds: {max_joint_error_rad: 0.001, max_vel_ratio: 1.0, expected_fault: following_error}
render: {enabled: true, frame_times_s: [0, 0.5], width: 640, height: 360}
)";

const char* const kGoodCsv =
    "t,q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0,0\n0.5,0.1,0,0,0,0,-0.1\n1,0.2,0.1,0,0,0,-0.2\n";

// Bytes that matter to YAML and CSV, most of the time; any byte otherwise.
char random_byte(std::mt19937_64& rng) {
  static const std::string kSyntax = ":-[]{},\n #&*!|>'\"\t.0123456789e+%@`?~\\";
  if (std::uniform_int_distribution<int>(0, 3)(rng) > 0) {
    return kSyntax[std::uniform_int_distribution<std::size_t>(0, kSyntax.size() - 1)(rng)];
  }
  return static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng));
}

// One to four edits: replace, insert or delete a byte, repeat or drop a line, or cut the file.
std::string mutate(std::string text, std::mt19937_64& rng) {
  const int edits = std::uniform_int_distribution<int>(1, 4)(rng);
  for (int e = 0; e < edits && !text.empty(); ++e) {
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, text.size() - 1)(rng);
    const std::size_t line_begin =
        text.rfind('\n', at) == std::string::npos ? 0 : text.rfind('\n', at) + 1;
    const std::size_t line_end = std::min(text.size(), text.find('\n', at) + 1);
    switch (std::uniform_int_distribution<int>(0, 5)(rng)) {
      case 0: text[at] = random_byte(rng); break;
      case 1: text.insert(at, 1, random_byte(rng)); break;
      case 2: text.erase(at, 1); break;
      case 3: text.insert(line_begin, text.substr(line_begin, line_end - line_begin)); break;
      case 4: text.erase(line_begin, line_end - line_begin); break;
      default: text.resize(at); break;
    }
  }
  return text;
}

// Loads and converts; true when the file was accepted. Any exception but ScenarioError fails, and
// so does a message that is not one line starting with the folder of the files (the scenario's
// or the CSV's name).
bool loads(const std::string& file, const std::string& folder, const std::string& text,
           int& failures) {
  try {
    joint_input(load_scenario(file));
    return true;
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    if (message.find('\n') != std::string::npos || message.rfind(folder, 0) != 0) {
      if (++failures <= 5) ADD_FAILURE() << "message is not one line naming the file: " << message;
    }
  } catch (const std::exception& e) {
    if (++failures <= 5)
      ADD_FAILURE() << "threw " << typeid(e).name() << ": " << e.what() << "\nfor:\n" << text;
  }
  return false;
}

using ScenarioFuzz = ScenarioDirectory;

TEST_F(ScenarioFuzz, MutatedScenarioFilesLoadOrFailCleanly) {
  const std::string file = write("fuzz.yaml", kGood);
  ASSERT_NO_THROW(joint_input(load_scenario(file)));
  std::mt19937_64 rng(20240611);
  int accepted = 0, failures = 0;
  constexpr int kCases = 4000;
  for (int i = 0; i < kCases; ++i) {
    const std::string text = mutate(kGood, rng);
    write("fuzz.yaml", text);
    accepted += loads(file, root() + "/scenarios/", text, failures);
  }
  EXPECT_EQ(failures, 0);
  // Both outcomes occur: the mutations neither all miss nor all break the file.
  EXPECT_GT(accepted, kCases / 20);
  EXPECT_LT(accepted, kCases - kCases / 20);
}

TEST_F(ScenarioFuzz, MutatedJointCsvFilesLoadOrFailCleanly) {
  const std::string file = write("csv.yaml", "path:\n  joints: {csv: in.csv}\n");
  write("in.csv", kGoodCsv);
  ASSERT_NO_THROW(joint_input(load_scenario(file)));
  std::mt19937_64 rng(7);
  int accepted = 0, failures = 0;
  constexpr int kCases = 2000;
  for (int i = 0; i < kCases; ++i) {
    const std::string text = mutate(kGoodCsv, rng);
    write("in.csv", text);
    accepted += loads(file, root() + "/scenarios/", text, failures);
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(accepted, kCases / 20);
  EXPECT_LT(accepted, kCases - kCases / 20);
}

}  // namespace
}  // namespace mrtsltp::sim
