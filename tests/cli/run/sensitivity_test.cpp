// The harness can say no (issue 12, item 6): for every threshold a scenario that passes it and a
// variant that physically exceeds it, both run by `mrtsltp run` as a user would. The base must
// exit 0 with the threshold passed; the variant must exit 1 with that threshold failed in
// summary.json. Each variant changes one thing with a physical reason to move the figure (no
// velocity feedforward, a longer bus delay, a longer S-filter, limits beyond the arm's torque, a
// slower feed, a run cut short), and each limit lies well between the two (at least 1.3 times
// either figure, mostly 2 or more; the torque's limit is the drives' own), so that the test
// asserts the direction, not today's digits. Where the issue asks for a direction rather than a
// threshold (a heavier payload, a lower velocity feedforward), two runs are compared.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace mrtsltp::app::testing {
namespace {

struct Outcome {
  int status = -1;
  nlohmann::json summary;
  std::string out;
};

Outcome run(const std::string& name, const std::string& yaml) {
  const std::string dir = temporary_directory("sensitivity-" + name);
  const std::string file = dir + "/" + name + ".yaml";
  write_file(file, yaml);  // the model: the source tree's robot (docs/scenarios.md)
  const CliResult r = run_cli("run " + file + " -o " + dir + "/out --no-render");
  Outcome o;
  o.status = r.status;
  o.out = r.out + r.err;
  o.summary = nlohmann::json::parse(read_file(dir + "/out/summary.json"));
  return o;
}

// The threshold's entry in summary.json; fails the test if it is not there.
nlohmann::json threshold(const Outcome& o, const std::string& name) {
  for (const nlohmann::json& t : o.summary.at("thresholds")) {
    if (t.at("name") == name) return t;
  }
  ADD_FAILURE() << name << " is not in summary.json's thresholds:\n" << o.out;
  return nlohmann::json::object({{"passed", nullptr}});
}

// `base` passes `name` (and every other threshold it sets); `variant` fails it, exit 1.
void expect_says_no(const std::string& name, const std::string& base, const std::string& variant) {
  SCOPED_TRACE(name);
  const Outcome pass = run(name + "-base", base);
  EXPECT_EQ(pass.status, 0) << pass.out;
  EXPECT_EQ(threshold(pass, name).at("passed"), true) << threshold(pass, name).dump();
  const Outcome fail = run(name + "-variant", variant);
  EXPECT_EQ(fail.status, 1) << fail.out;
  EXPECT_EQ(fail.summary.at("passed"), false);
  EXPECT_EQ(threshold(fail, name).at("passed"), false) << threshold(fail, name).dump();
}

std::string thresholds(const std::string& key, const std::string& value) {
  return "thresholds:\n  " + key + ": " + value + "\n";
}

const std::string kFastLine = "path: {paper_case: 5.2-line}\nplanner: {filter_taps: 50}\n";
const std::string kFastArc = "path: {paper_case: 5.2-arc}\nplanner: {filter_taps: 50}\n";
const std::string kSlowArc = "path: {paper_case: 5.2-arc-slow}\nplanner: {filter_taps: 50}\n";
// The drive without its velocity feedforward lags by v / Kp: ten times its lag with k_vff 0.9.
const std::string kNoVelocityFeedforward = "drive: {use_velocity_offset: false}\n";

TEST(Sensitivity, DriveFrameErrorsGrowWithoutVelocityFeedforward) {
  for (const auto& [key, limit] :
       {std::pair<std::string, std::string>{"max_joint_error_rad", "0.001"},
        {"max_cartesian_error_mm", "0.3"},
        {"max_load_side_cartesian_error_mm", "0.3"}}) {
    expect_says_no(key, kSlowArc + thresholds(key, limit),
                   kSlowArc + kNoVelocityFeedforward + thresholds(key, limit));
  }
}

TEST(Sensitivity, ControllerFrameErrorsGrowWithTheBusDelay) {
  // 20 cycles of output delay: the drives execute each preset 20 ms later, at up to 4 rad/s.
  const std::string delayed = "bus: {output_delay_cycles: 20}\n";
  for (const auto& [key, limit] :
       {std::pair<std::string, std::string>{"max_controller_frame_joint_error_rad", "0.02"},
        {"max_controller_frame_cartesian_error_mm", "6"}}) {
    expect_says_no(key, kFastLine + thresholds(key, limit),
                   kFastLine + delayed + thresholds(key, limit));
  }
}

TEST(Sensitivity, ContourErrorsGrowWithALongerSFilter) {
  // The S-filter averages the joint positions over 2 x taps cycles: a longer one cuts the arc's
  // curve (in joint space and in task space) by more (s_filter.hpp, its corner-cutting bound).
  const std::string long_filter = "path: {paper_case: 5.2-arc}\nplanner: {filter_taps: 300}\n";
  for (const auto& [key, limit] :
       {std::pair<std::string, std::string>{"max_preset_contour_error_mm", "5"},
        {"max_contour_error_mm", "5"}}) {
    expect_says_no(key, kFastArc + thresholds(key, limit), long_filter + thresholds(key, limit));
  }
}

TEST(Sensitivity, LimitsBeyondTheArmsTorqueFail) {
  // Ten times the paper's A_max, unfiltered: the planned accelerations need more torque than the
  // drives have (0x6072); the arm falls behind until its drive trips on following error. The
  // drive's one saturation keeps the ratio at 1 at most, so reaching the limit is what must fail:
  // a limit of 0.95 (the fast line needs at most 0.28 of the torque, the variant all of it).
  const std::string beyond =
      "path: {paper_case: 5.2-line}\nlimits: {max_velocity_rad_s: 8, max_acceleration_rad_s2: "
      "300}\nmax_sim_time_s: 5\nthresholds: {max_torque_ratio: 0.95}\n";
  expect_says_no("max_torque_ratio", kFastLine + thresholds("max_torque_ratio", "0.95"), beyond);
}

TEST(Sensitivity, ThePresetsRatiosReachTheLimitsAtAHigherFeed) {
  // The slow arc's feed leaves the joints at a fifth of V_max and under half of A_max; five times
  // that feed (the fast arc's) makes the planner run near the limits.
  const std::string faster = "events: [{at_s: 0, override: 5}]\n";
  for (const auto& [key, limit] :
       {std::pair<std::string, std::string>{"max_vel_ratio", "0.5"}, {"max_acc_ratio", "0.7"}}) {
    expect_says_no(key, kSlowArc + thresholds(key, limit),
                   kSlowArc + faster + thresholds(key, limit));
  }
}

TEST(Sensitivity, ResidualVibrationGrowsWithoutTheSFilter) {
  // On the loaded arm (reducers, payload) the S-filter's jerk-limited stop leaves the links still
  // (0.009 mm peak to peak, settled in 8 ms on the slow arc); without it the stop's acceleration
  // step rings the reducers: 0.32 mm, 0.15 s (measured, docs/simulation.md).
  const std::string unfiltered = "path: {paper_case: 5.2-arc-slow}\nplanner: {filter_taps: 0}\n";
  for (const auto& [key, limit] :
       {std::pair<std::string, std::string>{"max_residual_vibration_mm", "0.05"},
        {"max_settling_time_s", "0.04"}}) {
    expect_says_no(key, kSlowArc + thresholds(key, limit), unfiltered + thresholds(key, limit));
  }
}

TEST(Sensitivity, DurationGrowsWithALowerFeed) {
  expect_says_no(
      "max_duration_s", kFastLine + thresholds("max_duration_s", "2"),
      kFastLine + "events: [{at_s: 0, override: 0.2}]\n" + thresholds("max_duration_s", "2"));
}

TEST(Sensitivity, ARunCutShortDoesNotEndAtRest) {
  // must_end_at_rest is checked by default.
  expect_says_no("must_end_at_rest", kFastLine, kFastLine + "max_sim_time_s: 0.5\n");
}

// A figure of summary.json: a number, the overall value of a per-axis one, or the largest of a
// list per axis (max_torque_ratio).
double figure(const Outcome& o, const std::string& key) {
  const nlohmann::json& f = o.summary.at(key);
  if (f.is_object()) return f.at("overall").get<double>();
  if (!f.is_array()) return f.get<double>();
  double largest = 0;
  for (const nlohmann::json& x : f) largest = std::max(largest, x.get<double>());
  return largest;
}

// `variant` moves every figure in `larger` above the base's: the comparison, not a threshold, is
// what is asserted. The base passes; the variant's exit status is `variant_status`.
void expect_larger(const std::string& name, const std::string& base, const std::string& variant,
                   int variant_status, const std::vector<std::string>& larger) {
  SCOPED_TRACE(name);
  const Outcome b = run(name + "-base", base), v = run(name + "-variant", variant);
  ASSERT_EQ(b.status, 0) << b.out;
  ASSERT_EQ(v.status, variant_status) << v.out;
  for (const std::string& key : larger)
    EXPECT_GT(figure(v, key), figure(b, key))
        << key << ": " << figure(v, key) << " against " << figure(b, key) << " by default";
}

TEST(Sensitivity, AHeavierPayloadGivesLargerErrors) {
  // 20 kg at the tool against the loaded preset's 5 kg, through the same reducers and drives.
  const std::string heavy = "plant: {payload_kg: 20}\nmax_sim_time_s: 3\n";
  // With the drives' loops at 4 kHz both are stable: more torque for the same motion, and the
  // links deflect more from the line under the larger gravity and inertia (the contour error).
  const std::string fast_loops = "drive: {loop_rate_hz: 4000}\n";
  expect_larger("payload-4khz", kFastLine + fast_loops, kFastLine + fast_loops + heavy, 0,
                {"max_torque_ratio", "max_contour_error_mm"});
  // At the default 2 kHz the drive of axis 3, its velocity gain set for the total inertia (rotor
  // and a link 12 times heavier), drives its bare rotor far beyond what a 2 kHz loop can hold
  // above the reducer's resonance: it chatters at its torque limit and the arm never comes to rest
  // (docs/simulation.md). The harness says no: the run fails, every error grows.
  expect_larger("payload", kFastLine, kFastLine + heavy, 1,
                {"max_torque_ratio", "max_joint_error_rad", "max_load_side_cartesian_error_mm",
                 "max_contour_error_mm"});
}

TEST(Sensitivity, ALowerVelocityFeedforwardGivesLargerErrors) {
  // k_vff 0.6 against 0.9: the position loop must make up (1 - k_vff) v of the velocity demand,
  // a lag of (1 - k_vff) v / Kp, four times the default's, in every frame.
  expect_larger("feedforward", kFastLine, kFastLine + "drive: {velocity_feedforward_gain: 0.6}\n",
                0,
                {"max_joint_error_rad", "max_cartesian_error_mm",
                 "max_controller_frame_joint_error_rad", "max_controller_frame_cartesian_error_mm",
                 "max_load_side_cartesian_error_mm", "max_contour_error_mm"});
}

// The fault scenario (scenarios/fault-following-error.yaml): its thresholds can fail too.
const std::string kBlocked = kFastLine + "faults: [{at_s: 0.3, block_joint: 2}]\n";
const std::string kFaultThresholds =
    "thresholds: {expected_fault: following_error, max_duration_s: 3.0}\n";

TEST(Sensitivity, TheFaultScenariosThresholdsCanFail) {
  // No fault: the expected one never comes.
  expect_says_no("expected_fault", kBlocked + kFaultThresholds, kFastLine + kFaultThresholds);
  // The same block late on a tenth of the feed: the controlled stop comes after max_duration_s.
  expect_says_no("max_duration_s", kBlocked + kFaultThresholds,
                 kFastLine +
                     "events: [{at_s: 0, override: 0.1}]\nfaults: [{at_s: 4.0, block_joint: 2}]\n" +
                     kFaultThresholds);
  // Cut while the drives still brake on their quick stop ramp.
  expect_says_no("must_end_at_rest", kBlocked + kFaultThresholds,
                 kBlocked + "max_sim_time_s: 0.36\n" + kFaultThresholds);
}

// Every threshold key of docs/scenarios.md has its case above: a key added without one fails here.
TEST(Sensitivity, EveryThresholdOfTheScenarioFormatHasACase) {
  const std::set<std::string> exercised = {"max_joint_error_rad",
                                           "max_cartesian_error_mm",
                                           "max_load_side_cartesian_error_mm",
                                           "max_controller_frame_joint_error_rad",
                                           "max_controller_frame_cartesian_error_mm",
                                           "max_preset_contour_error_mm",
                                           "max_contour_error_mm",
                                           "max_torque_ratio",
                                           "max_vel_ratio",
                                           "max_acc_ratio",
                                           "max_residual_vibration_mm",
                                           "max_settling_time_s",
                                           "max_duration_s",
                                           "must_end_at_rest",
                                           "expected_fault"};
  const std::string doc = read_file(std::string(MRTSLTP_SOURCE_DIR) + "/docs/scenarios.md");
  const std::size_t begin = doc.find("### `thresholds`");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = doc.find("\n### ", begin + 1);
  std::set<std::string> documented;
  for (std::size_t at = doc.find("\n| `", begin); at < end; at = doc.find("\n| `", at + 1)) {
    const std::size_t open = at + 4, close = doc.find('`', open);
    documented.insert(doc.substr(open, close - open));
  }
  EXPECT_EQ(documented, exercised);
}

}  // namespace
}  // namespace mrtsltp::app::testing
