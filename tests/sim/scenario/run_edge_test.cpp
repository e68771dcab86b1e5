// `mrtsltp check` and `mrtsltp run` on values the scenario format allows at its edges: each either
// is refused by both (exit 2, one line naming the file, line, column and field, nothing written)
// or runs to a result (exit 0 or 1) with a complete record. A bus that never starts is a result.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace mrtsltp::sim {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string out, err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Three positions, 0.35 s of motion at the default limits.
const std::string kPath =
    "path:\n  joints:\n    positions: [[0, 0, 0, 0, 0, 0], [0.1, 0.1, 0.1, 0.1, 0.1, 0.1],"
    " [0.2, 0, 0.2, 0, 0.2, 0]]\nmax_sim_time_s: 4\n";

const char* const kRecord[] = {"summary.json", "trajectory.csv", "input.csv", "drives.csv",
                               "junit.xml"};

class ScenarioRunEdges : public ScenarioDirectory {
 protected:
  void SetUp() override {
    ScenarioDirectory::SetUp();
    if (!fs::exists(MRTSLTP_CLI_PATH)) GTEST_SKIP() << "no " << MRTSLTP_CLI_PATH;
  }

  Result cli(const std::string& arguments) const {
    const std::string out = root() + "/out.txt", err = root() + "/err.txt";
    const std::string command =
        std::string(MRTSLTP_CLI_PATH) + " " + arguments + " > " + out + " 2> " + err;
    const int raw = std::system(command.c_str());
    return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
  }

  // Runs `file` into a fresh folder; returns the result and the folder.
  Result run(const std::string& file, const std::string& directory) const {
    fs::remove_all(directory);
    return cli("run '" + file + "' -o '" + directory + "' --no-render");
  }

  // The whole record is there, and summary.json says how the run ended.
  static void expect_complete_record(const std::string& directory, const std::string& end) {
    for (const char* name : kRecord)
      EXPECT_TRUE(fs::is_regular_file(directory + "/" + name)) << directory << "/" << name;
    const std::string summary = slurp(directory + "/summary.json");
    EXPECT_NE(summary.find("\"end\": \"" + end + "\""), std::string::npos) << summary;
    EXPECT_EQ(summary.back(), '\n');
  }

  // One line, in the tool's format, naming `where`; nothing written.
  static void expect_refused(const Result& r, const std::string& where,
                             const std::string& directory) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err.rfind("mrtsltp: error: " + where, 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(fs::exists(directory)) << directory;
  }
};

struct EdgeCase {
  const char* name;
  std::string yaml;  // after kPath
  int status;        // of run
  const char* end;   // summary.json's end
  const char* says;  // in stdout (the failed check's detail), or ""
};

TEST_F(ScenarioRunEdges, EachDocumentedEdgeRunsToAResult) {
  const std::vector<EdgeCase> cases = {
      // Half the frames lost: the watchdog (3 missed frames) trips before every drive is enabled.
      {"loss_half", "bus: {loss_probability: 0.5}\n", 1, "error",
       "the drives did not reach Operation enabled within 500 cycles"},
      // No frame ever comes back: the slaves cannot be taken to Op.
      {"loss_all", "bus: {loss_probability: 1}\n", 1, "error",
       "the EtherCAT slaves did not reach Op within 500 cycles: slave 1 is in Safe-Op"},
      // Long transport delays: start-up waits for the round trips, the run for the last preset.
      {"output_delay_175", "bus: {output_delay_cycles: 175}\n", 0, "finished", ""},
      {"output_delay_1000", "bus: {output_delay_cycles: 1000}\n", 0, "finished", ""},
      {"input_delay_1000", "bus: {input_delay_cycles: 1000}\n", 0, "finished", ""},
      {"both_delays_1000", "bus: {output_delay_cycles: 1000, input_delay_cycles: 1000}\n", 0,
       "finished", ""},
      // Lost cycles count from the run's first cycle: four in a row at the start trip the watchdog.
      {"lost_at_start", "bus: {lost_cycles: [0, 1, 2, 3, 4]}\n", 1, "fault",
       "unexpected fault: watchdog"},
      {"lost_at_start_expected",
       "bus: {lost_cycles: [0, 1, 2, 3, 4]}\nthresholds: {expected_fault: watchdog}\n", 0, "fault",
       ""},
      // No missed frame tolerated and late frames: the first late frame is a missed one.
      {"no_missed_frames_with_jitter",
       "drive: {max_missed_frames: 0}\nbus: {jitter_probability: 0.1}\n", 1, "error",
       "error code 0x8130"},
      {"no_missed_frames_every_frame_late",
       "drive: {max_missed_frames: 0}\nbus: {jitter_probability: 1}\n", 0, "finished", ""},
  };
  for (const EdgeCase& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string file = write(std::string(c.name) + ".yaml", kPath + c.yaml);
    EXPECT_EQ(cli("check '" + file + "'").status, 0);
    const std::string directory = root() + "/out-" + c.name;
    const Result r = run(file, directory);
    EXPECT_EQ(r.status, c.status) << r.out << r.err;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << r.out;
    expect_complete_record(directory, c.end);
  }
}

TEST_F(ScenarioRunEdges, AnOutputDelayRunsUntilTheRobotHasDoneThePath) {
  // With a 1 s output delay the controller has sent the whole path before the robot moves; the
  // run ends once the drives execute the last preset and the robot is at rest there.
  const std::string file = write("late.yaml", kPath + "bus: {output_delay_cycles: 1000}\n");
  const std::string directory = root() + "/out";
  ASSERT_EQ(run(file, directory).status, 0);
  const std::string trajectory = slurp(directory + "/trajectory.csv");
  std::istringstream rows(trajectory);
  std::string line, last;
  std::size_t count = 0;
  while (std::getline(rows, line)) {
    if (!line.empty()) last = line, ++count;
  }
  EXPECT_GT(count, 1300u) << "1 s of delay plus 0.35 s of motion";
  // t, cmd_q1..6, act_q1..6: the actual ends at the path's end, (0.2, 0, 0.2, 0, 0.2, 0).
  std::vector<double> values;
  std::istringstream fields(last);
  for (std::string f; std::getline(fields, f, ',');) values.push_back(std::stod(f));
  ASSERT_GE(values.size(), 13u);
  const double end[6] = {0.2, 0, 0.2, 0, 0.2, 0};
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(values[7 + j], end[j], 1e-3) << "act_q" << j + 1;
}

TEST_F(ScenarioRunEdges, ABusThatNeverStartsIsAFailedRunThatSaysWhy) {
  const std::string file = write("dead.yaml", kPath + "bus: {loss_probability: 1}\n");
  const std::string directory = root() + "/out";
  fs::remove_all(directory);
  const Result r = cli("run '" + file + "' -o '" + directory + "'");
  EXPECT_EQ(r.status, 1) << r.err;
  expect_complete_record(directory, "error");
  EXPECT_NE(slurp(directory + "/summary.json")
                .find("\"error\": \"the EtherCAT slaves did not reach Op within 500 cycles: "
                      "slave 1 is in Safe-Op, AL status code 0x0000\""),
            std::string::npos);
  EXPECT_NE(
      slurp(directory + "/junit.xml").find("<failure message=\"the run stopped with an error"),
      std::string::npos);
}

// No control cycle runs when the bus never starts (dead) or the physics diverges with the robot
// braked at its start (stiff): every figure of the run is "not measured" (null in summary.json,
// absent from runs.json, blank on the suite page), never the 0 it starts from, which would pass
// its threshold; so are its duration, real-time factor, drives' torque limits and frame times.
TEST_F(ScenarioRunEdges, ARunThatEndsBeforeItsFirstCycleMeasuredNothing) {
  const std::string suite = root() + "/suite";
  fs::create_directories(suite);
  const std::string thresholds = "thresholds: {max_joint_error_rad: 0.01, max_duration_s: 100}\n";
  std::ofstream(suite + "/dead.yaml") << kPath + "bus: {loss_probability: 1}\n" + thresholds;
  std::ofstream(suite + "/stiff.yaml")
      << kPath + "plant: {joint_stiffness_nm_rad: 1e12, rotor_inertia_kgm2: 1e-9}\n" + thresholds;
  const std::string directory = root() + "/out";
  fs::remove_all(directory);
  const Result r = cli("run '" + suite + "' -o '" + directory + "' --no-render");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.out.find("physics diverged"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("did not reach Op"), std::string::npos) << r.out;
  const std::string runs = slurp(directory + "/runs.json");
  const std::string page = slurp(directory + "/index.html");
  for (const std::string name : {"dead", "stiff"}) {
    SCOPED_TRACE(name);
    expect_complete_record(directory + "/" + name, "error");
    const std::size_t line = r.out.find("FAIL " + name + " ");
    EXPECT_EQ(r.out.find("joint - mrad  tcp - mm  - s  error  x- real time", line),
              r.out.find("joint", line))
        << r.out;
    const std::string summary = slurp(directory + "/" + name + "/summary.json");
    for (const char* figure :
         {"max_joint_error_rad", "max_cartesian_error_mm", "max_controller_frame_joint_error_rad",
          "max_controller_frame_cartesian_error_mm", "max_load_side_cartesian_error_mm",
          "max_preset_contour_error_mm", "max_contour_error_mm", "max_torque_ratio",
          "max_vel_ratio", "max_acc_ratio", "residual_vibration_mm", "settling_time_s",
          "demand_rest_s", "duration_s", "realtime_factor", "max_torque_nm", "frame_times_s"})
      EXPECT_NE(summary.find("\"" + std::string(figure) + "\": null"), std::string::npos)
          << figure << "\n"
          << summary;
    EXPECT_NE(summary.find("\"detail\": \"not measured in this run (max_joint_error_rad <= "
                           "0.01 rad cannot be shown)\""),
              std::string::npos)
        << summary;
    EXPECT_NE(summary.find("\"detail\": \"not measured in this run (max_duration_s <= 100 s "
                           "cannot be shown)\""),
              std::string::npos)
        << summary;
    EXPECT_NE(summary.find("\"detail\": \"not measured: the run ended (error) before its first "
                           "cycle\""),
              std::string::npos)
        << summary;
    // The suite page's joint, tool, duration and real-time factor columns, empty as for any
    // figure a run does not have.
    std::string blank;
    for (int column = 0; column < 4; ++column) blank += "<td class=\"num\" data-v=\"\"></td>";
    EXPECT_NE(page.find("<td data-v=\"" + name + "\">" + name + "</td>" + blank),
              std::string::npos);
  }
  // Its null figures read back; what a report lacks is the cycles to plot.
  const Result report = cli("report '" + directory + "/dead'");
  EXPECT_EQ(report.status, 2);
  EXPECT_EQ(report.err,
            "mrtsltp: error: " + directory +
                "/dead/trajectory.csv: needs at least 2 rows (control cycles), has 0\n");
  for (const char* figure :
       {"max_joint_error_rad.overall", "max_cartesian_error_mm", "max_torque_ratio",
        "max_vel_ratio", "max_contour_error_mm", "duration_s", "realtime_factor"})
    EXPECT_EQ(runs.find(std::string("\"") + figure + "\""), std::string::npos) << figure;
}

TEST_F(ScenarioRunEdges, AModelThatIsNotTheRobotIsRefusedByCheckAndRun) {
  // A valid MJCF without the robot's joints, actuators and site; and one with too small an
  // offscreen buffer for the frames asked for.
  std::ofstream(root() + "/scenarios/pendulum.xml")
      << "<mujoco><worldbody><body><joint name=\"j1\" type=\"hinge\"/><geom size=\"0.1\"/>"
         "</body></worldbody></mujoco>\n";
  const std::string other = write("other.yaml", kPath + "model: pendulum.xml\n");
  const std::string wide = write("wide.yaml", kPath + "render: {width: 2000}\n");
  const std::string directory = root() + "/out";
  for (const std::string& command :
       {"check '" + other + "'", "run '" + other + "' -o '" + directory + "' --no-render"}) {
    SCOPED_TRACE(command);
    expect_refused(cli(command), other + ":5:8: model: MJCF model '", directory);
  }
  // The first part of the robot it lacks: the rotor of axis 1 (docs/robot-model.md).
  EXPECT_NE(cli("check '" + other + "'").err.find("has no joint named 'm1'"), std::string::npos);
  const Result r = cli("check '" + wide + "'");
  expect_refused(r,
                 wide +
                     ":1:1: model: the offscreen buffer 1280x720 is smaller than the frames' "
                     "2000x720",
                 directory);
  // Without rendering the frames' size does not matter.
  const std::string unrendered =
      write("unrendered.yaml", kPath + "render: {width: 2000, enabled: false}\n");
  EXPECT_EQ(cli("check '" + unrendered + "'").status, 0);
}

TEST_F(ScenarioRunEdges, TextThatIsNotUtf8IsRefusedBeforeAnythingRuns) {
  const std::string file = write("latin1.yaml", kPath + "description: caf\xe9\n");
  const std::string directory = root() + "/out";
  expect_refused(run(file, directory), file + ":5:17: byte 0xe9 is not UTF-8", directory);
  const std::string name = write("caf\xe9.yaml", "name: cafe\n" + kPath);
  expect_refused(run(name, directory), root() + "/scenarios/caf\\xe9.yaml: the file name is not",
                 directory);
  // UTF-8 text goes into the record as it is.
  const std::string utf8 = write("utf8.yaml", kPath + "description: caf\xc3\xa9\n");
  ASSERT_EQ(run(utf8, directory).status, 0);
  EXPECT_NE(slurp(directory + "/summary.json").find("caf\xc3\xa9"), std::string::npos);
}

// Random scenarios over the documented ranges of the bus, drive, planner and events, extremes
// included: every one ends with exit 0 or 1 and a complete record, or exit 2 and one line.
TEST_F(ScenarioRunEdges, CatalogueOfGeneratedEdgeScenariosEndsInAResultOrOneLine) {
  std::mt19937_64 rng(11);
  const auto pick = [&](std::initializer_list<std::string> values) {
    std::vector<std::string> v(values);
    return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
  };
  int results = 0, refused = 0;
  for (int i = 0; i < 24; ++i) {
    std::string yaml = kPath;
    yaml += "bus: {output_delay_cycles: " + pick({"0", "1", "3", "175", "1000"}) +
            ", input_delay_cycles: " + pick({"0", "1", "1000"}) +
            ", jitter_probability: " + pick({"0", "0.001", "0.5", "1"}) +
            ", loss_probability: " + pick({"0", "0.001", "0.1", "0.5", "1"}) +
            ", lost_cycles: " + pick({"[]", "[0]", "[0, 1, 2, 3]", "[3998, 3999]"}) +
            ", seed: " + pick({"0", "18446744073709551615"}) + "}\n";
    yaml += "drive: {max_missed_frames: " + pick({"0", "3", "4294967295"}) +
            ", following_error_window_rad: " + pick({"0", "0.0628", "100"}) +
            ", following_error_timeout_ms: " + pick({"0", "10", "4294967295"}) +
            ", use_velocity_offset: " + pick({"true", "false"}) + "}\n";
    yaml += "planner: {lookahead: " + pick({"1", "100", "100000"}) +
            ", filter_taps: " + pick({"0", "1", "50", "10000"}) + "}\n";
    yaml += "events: " +
            pick({"[]", "[{at_s: 0, stop: true}]", "[{at_s: 0, override: 0.001}]",
                  "[{at_s: 0.1, stop: true}, {at_s: 0.1, resume: true}]",
                  "[{at_s: 3.98, override: 100}]"}) +
            "\n";
    yaml += "faults: " +
            pick({"[]", "[{at_s: 0, block_joint: 1}]", "[{at_s: 0, lose_frames_s: 0.001}]",
                  "[{at_s: 0, stall_planner_s: 4}]"}) +
            "\n";
    SCOPED_TRACE(yaml);
    const std::string file = write("case" + std::to_string(i) + ".yaml", yaml);
    const std::string directory = root() + "/out" + std::to_string(i);
    const Result r = run(file, directory);
    ASSERT_TRUE(r.status == 0 || r.status == 1 || r.status == 2) << r.status << r.err;
    if (r.status == 2) {
      ++refused;
      expect_refused(r, file, directory);
      continue;
    }
    ++results;
    for (const char* name : kRecord)
      EXPECT_TRUE(fs::is_regular_file(directory + "/" + name)) << name;
    fs::remove_all(directory);
  }
  EXPECT_GT(results, 0);
  std::cout << results << " results, " << refused << " refused\n";
}

}  // namespace
}  // namespace mrtsltp::sim
