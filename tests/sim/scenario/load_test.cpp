// load_scenario's error messages: a table of malformed scenario files, each with the exact message
// it must give ("FILE:LINE:COLUMN: field.path: what is wrong", docs/scenarios.md).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mrtsltp/sim/scenario/scenario.hpp"
#include "test_support.hpp"

namespace mrtsltp::sim {
namespace {

struct Malformed {
  const char* name;
  std::string yaml;
  // The message after the scenario's path; {root} stands for the scratch root.
  std::string expected;
  std::string csv = "";  // written to scenarios/in.csv when not empty
};

const std::string kPath = "path: {paper_case: 5.2-line}\n";

std::string replace_root(std::string text, const std::string& root) {
  for (std::size_t at; (at = text.find("{root}")) != std::string::npos;) text.replace(at, 6, root);
  return text;
}

std::vector<Malformed> malformed_files() {
  return {
      // The YAML itself.
      {"syntax", "path: {paper_case: 5.2-line\nname: x\n",
       ":2:5: YAML syntax error: end of map flow not found"},
      {"tab", "planner:\n\tlookahead: 3\n" + kPath,
       ":2:11: YAML syntax error: illegal map value (a tab indents line 2; YAML indents with "
       "spaces only)"},
      {"empty", "", ": the file is empty: expected a scenario (a map of keys)"},
      {"only_comments", "# nothing here\n\n",
       ": the file is empty: expected a scenario (a map of keys)"},
      {"scalar_top", "hello\n", ":1:1: expected a map of keys, got 'hello'"},
      {"list_top", "- name: x\n- path: y\n", ":1:1: expected a map of keys, got a list"},
      {"two_documents", kPath + "---\n" + kPath,
       ":2:1: the file holds more than one YAML document; a scenario is one"},
      {"stray_comma", "# yaml-cpp 0.7 would loop\n  ,\n",
       ":2:3: YAML syntax error: unexpected ','"},
      {"binary", "path: \"\x01\xff\\q\"\n",
       ":1:8: control character 0x01 is not allowed in YAML text"},
      // Text that is not UTF-8, found before yaml-cpp reads it; columns count characters.
      {"latin1", "description: caf\xe9\n" + kPath,
       ":1:17: byte 0xe9 is not UTF-8: a scenario file is UTF-8 text"},
      {"after_multibyte", kPath + "description: \xe6\x97\xa5\xe6\x9c\xac\xff\n",
       ":2:16: byte 0xff is not UTF-8: a scenario file is UTF-8 text"},
      {"overlong", kPath + "name: a\xc0\x80\n",
       ":2:8: byte 0xc0 is not UTF-8: a scenario file is UTF-8 text"},
      {"surrogate", kPath + "name: \xed\xa0\x80\n",
       ":2:7: byte 0xed is not UTF-8: a scenario file is UTF-8 text"},
      {"above_10ffff", kPath + "# \xf4\x90\x80\x80\n",
       ":2:3: byte 0xf4 is not UTF-8: a scenario file is UTF-8 text"},
      {"stray_continuation", "\x80" + kPath,
       ":1:1: byte 0x80 is not UTF-8: a scenario file is UTF-8 text"},
      {"truncated_at_end", kPath + "# \xe6\x97",
       ":2:3: byte 0xe6 is not UTF-8: a scenario file is UTF-8 text"},
      {"nul", kPath + std::string("# a\0b\n", 6),
       ":2:4: control character 0x00 is not allowed in YAML text"},
      {"escape_sequence", kPath + "description: \x1b[2J\n",
       ":2:14: control character 0x1b is not allowed in YAML text"},
      {"too_large", kPath + "# " + std::string(1 << 20, 'x') + "\n",
       ": the file is larger than 1 MiB (long joint paths belong in a CSV file, path.joints.csv)"},
      {"deep_nesting", "path: " + std::string(3000, '['),
       ":1:1: YAML nesting deeper than 499 levels"},
      // Keys.
      {"unknown_top_hint", "pth: {paper_case: 5.2-line}\n",
       ":1:1: pth: unknown key; did you mean 'path'?"},
      {"unknown_unit_hint", kPath + "max_sim_time: 5\n",
       ":2:1: max_sim_time: unknown key; did you mean 'max_sim_time_s'?"},
      {"unknown_no_hint", kPath + "colour: red\n",
       ":2:1: colour: unknown key; expected one of: name description model max_sim_time_s limits "
       "planner path "
       "events plant drive bus faults thresholds render"},
      {"unknown_nested", kPath + "planner: {lookahed: 3}\n",
       ":2:11: planner.lookahed: unknown key; did you mean 'lookahead'?"},
      {"duplicate", kPath + "planner:\n  lookahead: 3\n  lookahead: 4\n",
       ":4:3: planner.lookahead: duplicate key (first at line 3)"},
      {"non_text_key", kPath + "planner: {[1, 2]: 3}\n",
       ":2:11: planner: a key must be plain text, got a list"},
      {"missing_path", "name: x\n", ":1:1: path: required key is missing"},
      // A map the sweep put in place has no position: a key it lacks is reported at the sweep's.
      {"sweep_missing_key", "sweep: {path.joints.times_s: [[0, 1]]}\n",
       ":1:9: sweep.path.joints.times_s: path.joints.positions: required key is missing"},
      // A default out of the range a swept key sets, in a section the sweep created: at its key.
      {"sweep_drive_default", kPath + "sweep: {drive.loop_rate_hz: [1000]}\n",
       ":2:9: sweep.drive.loop_rate_hz: drive.velocity_bandwidth_hz: must be > 0 and at most 50 "
       "(loop_rate_hz / 20), got the default 100"},
      // A key the sweep puts in place has no position of its own: at the sweep's key.
      {"sweep_unknown_key", kPath + "sweep: {thresholds.max_joint_error: [1, 2]}\n",
       ":2:9: sweep.thresholds.max_joint_error: unknown key; did you mean 'max_joint_error_rad'?"},
      {"sweep_unknown_key_beside",
       kPath + "thresholds: {}\nsweep:\n  thresholds.max_joint_error: [1]\n",
       ":4:3: sweep.thresholds.max_joint_error: unknown key; did you mean 'max_joint_error_rad'?"},
      {"sweep_unknown_section", kPath + "sweep: {thresholdz.max_duration_s: [1]}\n",
       ":2:9: sweep.thresholdz.max_duration_s: unknown key 'thresholdz'; did you mean "
       "'thresholds'?"},
      {"sweep_below_a_value", kPath + "sweep: {planner.lookahead.x: [1, 2]}\n",
       ":2:9: sweep.planner.lookahead.x: planner.lookahead: expected auto or a whole number of "
       "segments from 1 to 1048576, got a map"},
      {"sweep_below_a_value_deeper",
       kPath + "sweep:\n  bus.seed: [1]\n  planner.lookahead.x.y: [1]\n",
       ":4:3: sweep.planner.lookahead.x.y: planner.lookahead: expected auto or a whole number of "
       "segments from 1 to 1048576, got a map"},
      // ... and the sweep's values keep their own positions.
      {"sweep_value", kPath + "sweep: {planner.lookahead: [Auto, 4]}\n",
       ":2:29: planner.lookahead: expected auto or a whole number of segments from 1 to 1048576, "
       "got 'Auto'"},
      // Types.
      // lookahead names both of its forms, as `mrtsltp plan --lookahead` does.
      {"string_for_lookahead", kPath + "planner: {lookahead: many}\n",
       ":2:22: planner.lookahead: expected auto or a whole number of segments from 1 to 1048576, "
       "got 'many'"},
      {"capital_auto", kPath + "planner: {lookahead: Auto}\n",
       ":2:22: planner.lookahead: expected auto or a whole number of segments from 1 to 1048576, "
       "got 'Auto'"},
      {"fraction_for_lookahead", kPath + "planner: {lookahead: 2.5}\n",
       ":2:22: planner.lookahead: expected auto or a whole number of segments from 1 to 1048576, "
       "got '2.5'"},
      {"map_for_lookahead", kPath + "planner: {lookahead: {k: 3}}\n",
       ":2:22: planner.lookahead: expected auto or a whole number of segments from 1 to 1048576, "
       "got a map"},
      {"lookahead_out_of_range", kPath + "planner: {lookahead: 0}\n",
       ":2:22: planner.lookahead: must be between 1 and 1048576, got 0"},
      {"quoted_lookahead", kPath + "planner: {lookahead: \"3\"}\n",
       ":2:22: planner.lookahead: expected a whole number, got the quoted text '3'"},
      {"quoted_number", kPath + "planner: {interpolation_period_s: \"0.001\"}\n",
       ":2:35: planner.interpolation_period_s: expected a number, got the quoted text '0.001'"},
      {"fraction_for_integer", kPath + "planner: {buffer_samples: 2.5}\n",
       ":2:27: planner.buffer_samples: expected a whole number, got '2.5'"},
      {"nothing_for_text", kPath + "description:\n",
       ":2:1: description: expected text, got nothing"},
      {"list_for_map", kPath + "planner: [1, 2]\n",
       ":2:10: planner: expected a map of keys, got a list"},
      {"map_for_list", kPath + "events: {at_s: 1}\n", ":2:9: events: expected a list, got a map"},
      {"flag", kPath + "render: {enabled: yes}\n",
       ":2:19: render.enabled: expected true or false, got 'yes'"},
      // Numbers.
      {"nan", kPath + "limits: {max_velocity_rad_s: .nan}\n",
       ":2:30: limits.max_velocity_rad_s: must be a finite number, got '.nan'"},
      {"inf", kPath + "limits:\n  max_acceleration_rad_s2: [30, 30, .inf, 30, 30, 30]\n",
       ":3:37: limits.max_acceleration_rad_s2[2]: must be a finite number, got '.inf'"},
      {"huge", kPath + "max_sim_time_s: 1e400\n",
       ":2:17: max_sim_time_s: '1e400' is out of the range of a double"},
      {"negative_limit", kPath + "limits:\n  max_velocity_rad_s: [4, 4, -4, 4, 4, 4]\n",
       ":3:30: limits.max_velocity_rad_s[2]: max velocity of axis 3 must be a finite number > 0, "
       "got -4.000000"},
      {"wrong_length", kPath + "limits: {max_velocity_rad_s: [4, 4, 4]}\n",
       ":2:30: limits.max_velocity_rad_s: expected a list of 6 values, got 3"},
      {"too_long_run", kPath + "max_sim_time_s: 1000\n",
       ":2:17: max_sim_time_s: must be at most 600 s, got 1000"},
      {"huge_integer", kPath + "bus: {seed: 123456789012345678901234567890}\n",
       ":2:13: bus.seed: must be at most 18446744073709551615, got "
       "'123456789012345678901234567890'"},
      // Planner.
      {"lookahead_zero", kPath + "planner: {lookahead: 0}\n",
       ":2:22: planner.lookahead: must be between 1 and 1048576, got 0"},
      {"blend_unknown", kPath + "planner: {blend: round}\n",
       ":2:18: planner.blend: unknown value 'round'; expected one of: geometric paper"},
      {"planning_period", kPath + "planner: {planning_period_s: 0.0205}\n",
       ":2:30: planner.planning_period_s: must be a whole multiple of interpolation_period_s "
       "(0.001 s), got 0.0205 s"},
      {"planning_periods", kPath + "planner: {planning_period_s: 2000}\n",
       ":2:30: planner.planning_period_s: is 2e+06 interpolation periods, more than buffer 3 can "
       "hold (1000000)"},
      {"interpolation_not_bus_cycle", kPath + "planner: {interpolation_period_s: 0.002}\n",
       ":2:35: planner.interpolation_period_s: must equal the drives' cycle of 0.001 s (one sample "
       "per EtherCAT cycle), got 0.002"},
      {"buffer_small", kPath + "planner: {buffer_samples: 10}\n",
       ":2:27: planner.buffer_samples: must be between 20 and 1000000, got 10"},
      {"filter_negative", kPath + "planner: {filter_taps: -1}\n",
       ":2:24: planner.filter_taps: must be between 0 and 10000, got -1"},
      // Events and faults.
      {"resume_without_stop",
       kPath + "events:\n  - {at_s: 2.0, stop: true}\n  - {at_s: 1.0, resume: true}\n",
       ":4:25: events[1].resume: resume at 1 s without an earlier stop"},
      {"event_after_run", kPath + "max_sim_time_s: 5\nevents:\n  - {at_s: 7, stop: true}\n",
       ":4:12: events[0].at_s: at 7 s is after max_sim_time_s (5 s)"},
      // The last planning task of a 5 s run is at 4.98 s (cycle 4980 of 0 to 4999, 20 ms apart),
      // the last cycle of a 1 s run at 0.999 s; an entry is due half a cycle early at most.
      {"event_at_the_end", kPath + "max_sim_time_s: 5\nevents:\n  - {at_s: 5, stop: true}\n",
       ":4:12: events[0].at_s: at 5 s is after the run's last planning task (at 4.98 s, "
       "max_sim_time_s 5 s): it would never be delivered"},
      {"event_after_last_task",
       kPath + "max_sim_time_s: 5\nevents:\n  - {at_s: 4.981, override: 0.5}\n",
       ":4:12: events[0].at_s: at 4.981 s is after the run's last planning task (at 4.98 s, "
       "max_sim_time_s 5 s): it would never be delivered"},
      {"fault_at_the_end", kPath + "max_sim_time_s: 1\nfaults:\n  - {at_s: 1, block_joint: 2}\n",
       ":4:12: faults[0].at_s: at 1 s is after the run's last cycle (at 0.999 s, max_sim_time_s 1 "
       "s): it would never be injected"},
      {"run_without_cycles", kPath + "max_sim_time_s: 0.0004\nevents:\n  - {at_s: 0, stop: true}\n",
       ":4:12: events[0].at_s: the run has no cycle (max_sim_time_s 0.0004 s is less than half of "
       "one): it would never be delivered"},
      {"override_zero", kPath + "events:\n  - {at_s: 0.4, override: 0}\n",
       ":3:27: events[0].override: feed override at 0.400000 s must be between 0.001000 and "
       "100.000000, got 0.000000"},
      {"two_actions", kPath + "events:\n  - {at_s: 0.4, override: 0.5, stop: true}\n",
       ":3:38: events[0].stop: an entry has one action; override is given too"},
      {"no_action", kPath + "events:\n  - {at_s: 0.4}\n",
       ":3:5: events[0]: needs one of override, stop, resume"},
      {"stop_false", kPath + "events:\n  - {at_s: 0.4, stop: false}\n",
       ":3:23: events[0].stop: must be true (remove the entry for no event)"},
      {"negative_time", kPath + "events:\n  - {at_s: -1, stop: true}\n",
       ":3:12: events[0].at_s: command time must be a finite number of seconds >= 0, got "
       "-1.000000"},
      {"joint_number", kPath + "faults:\n  - {at_s: 0.5, block_joint: 7}\n",
       ":3:30: faults[0].block_joint: must be between 1 and 6, got 7"},
      {"lost_frames_after_run",
       kPath + "max_sim_time_s: 1\nfaults:\n  - {at_s: 0.9, lose_frames_s: 0.2}\n",
       ":4:32: faults[0].lose_frames_s: the frames are lost until 1.1 s, after max_sim_time_s (1 "
       "s)"},
      // Drive, bus, thresholds, render.
      {"probability", kPath + "bus: {loss_probability: 1.5}\n",
       ":2:25: bus.loss_probability: must be between 0 and 1, got 1.5"},
      {"delay", kPath + "bus: {output_delay_cycles: 2000}\n",
       ":2:28: bus.output_delay_cycles: must be at most 1000, got 2000"},
      {"unsigned_negative", kPath + "drive: {max_missed_frames: -3}\n",
       ":2:28: drive.max_missed_frames: must be >= 0, got -3"},
      {"lost_cycle_after_run", kPath + "max_sim_time_s: 2\nbus: {lost_cycles: [10, 5000]}\n",
       ":3:25: bus.lost_cycles[1]: cycle 5000 is at 5 s, after max_sim_time_s (2 s)"},
      // A 4 s run's cycles are 0 to 3999; cycle 4000, at exactly max_sim_time_s, is not one.
      {"lost_cycle_at_the_end", kPath + "max_sim_time_s: 4\nbus: {lost_cycles: [3999, 4000]}\n",
       ":3:27: bus.lost_cycles[1]: cycle 4000 is after the run's last cycle (cycle 3999 at 3.999 "
       "s, "
       "max_sim_time_s 4 s): it would never be lost"},
      {"lost_cycle_without_cycles", kPath + "max_sim_time_s: 0.0004\nbus: {lost_cycles: [0]}\n",
       ":3:21: bus.lost_cycles[0]: cycle 0 is after the run's last cycle (it has none, "
       "max_sim_time_s 0.0004 s): it would never be lost"},
      {"expected_fault", kPath + "thresholds: {expected_fault: watchdgo}\n",
       ":2:30: thresholds.expected_fault: unknown value 'watchdgo'; did you mean 'watchdog'?"},
      {"threshold_negative", kPath + "thresholds: {max_joint_error_rad: -0.001}\n",
       ":2:35: thresholds.max_joint_error_rad: must be > 0, got -0.001"},
      {"threshold_zero", kPath + "thresholds: {max_settling_time_s: 0}\n",
       ":2:35: thresholds.max_settling_time_s: must be > 0, got 0"},
      {"threshold_typo", kPath + "thresholds: {max_contour_eror_mm: 1}\n",
       ":2:14: thresholds.max_contour_eror_mm: unknown key; did you mean 'max_contour_error_mm'?"},
      {"rest_flag", kPath + "thresholds: {must_end_at_rest: 1}\n",
       ":2:32: thresholds.must_end_at_rest: expected true or false, got '1'"},
      {"frame_after_run", kPath + "max_sim_time_s: 3\nrender: {frame_times_s: [0, 4]}\n",
       ":3:29: render.frame_times_s[1]: frame at 4 s is after max_sim_time_s (3 s)"},
      // A 3 s run's last row is at 2.999 s; a frame shows the row nearest its time.
      {"frame_at_the_end", kPath + "max_sim_time_s: 3\nrender: {frame_times_s: [0, 3]}\n",
       ":3:29: render.frame_times_s[1]: frame at 3 s is after the run's last row (at 2.999 s, "
       "max_sim_time_s 3 s): a frame can be at 2.9995 s at the latest"},
      {"frame_after_last_row", kPath + "max_sim_time_s: 3\nrender: {frame_times_s: [2.9996]}\n",
       ":3:26: render.frame_times_s[0]: frame at 2.9996 s is after the run's last row (at 2.999 s, "
       "max_sim_time_s 3 s): a frame can be at 2.9995 s at the latest"},
      {"frame_without_cycles", kPath + "max_sim_time_s: 0.0004\nrender: {frame_times_s: [0]}\n",
       ":3:26: render.frame_times_s[0]: the run has no cycle (max_sim_time_s 0.0004 s is less than "
       "half of one): it records no row to show"},
      {"name", kPath + "name: my/scenario\n",
       ":2:7: name: must be 1 to 100 letters, digits, '.', '_' or '-', not starting with '.', got "
       "'my/scenario'"},
      // The plant and the drive's loops.
      {"plant_preset", kPath + "plant: {preset: paper-bnch}\n",
       ":2:17: plant.preset: unknown value 'paper-bnch'; did you mean 'paper-bench'?"},
      {"plant_bench_payload", kPath + "plant: {preset: paper-bench, payload_kg: 3}\n",
       ":2:42: plant.payload_kg: the paper-bench preset has no load (motors without load); use "
       "preset: loaded"},
      {"plant_payload", kPath + "plant: {payload_kg: 101}\n",
       ":2:21: plant.payload_kg: must be at most 100 kg, got 101"},
      {"plant_list", kPath + "plant: {coulomb_friction_nm: [1, 2, 3]}\n",
       ":2:30: plant.coulomb_friction_nm: expected a list of 6 values, got 3"},
      {"plant_negative", kPath + "plant: {viscous_friction_nms_rad: [1, 1, 1, 1, -1, 1]}\n",
       ":2:48: plant.viscous_friction_nms_rad[4]: must be >= 0, got -1"},
      {"plant_gear", kPath + "plant: {gear_ratio: 0.5}\n",
       ":2:21: plant.gear_ratio: must be at least 1, got 0.5"},
      {"plant_stiffness", kPath + "plant: {joint_stiffness_nm_rad: 0}\n",
       ":2:33: plant.joint_stiffness_nm_rad: must be > 0, got 0"},
      {"drive_bandwidth", kPath + "drive: {loop_rate_hz: 1000, velocity_bandwidth_hz: 60}\n",
       ":2:52: drive.velocity_bandwidth_hz: must be > 0 and at most 50 (loop_rate_hz / 20), got "
       "60"},
      {"drive_bandwidth_above", kPath + "drive: {velocity_bandwidth_hz: 101}\n",
       ":2:32: drive.velocity_bandwidth_hz: must be > 0 and at most 100 (loop_rate_hz / 20), got "
       "101"},
      // A default out of the range another key sets is reported at the section, with its value.
      {"drive_bandwidth_default", kPath + "drive: {loop_rate_hz: 1000}\n",
       ":2:8: drive.velocity_bandwidth_hz: must be > 0 and at most 50 (loop_rate_hz / 20), got the "
       "default 100"},
      {"drive_position_gain", kPath + "drive: {position_gain_1_s: 700}\n",
       ":2:28: drive.position_gain_1_s: must be at most 628.3185307179587 (2 pi "
       "velocity_bandwidth_hz), got 700"},
      {"drive_integral_time", kPath + "drive: {velocity_integral_time_s: 0}\n",
       ":2:35: drive.velocity_integral_time_s: must be > 0, got 0"},
      {"drive_window", kPath + "drive: {following_error_window_rad: 130}\n",
       ":2:37: drive.following_error_window_rad: must be at most 2147483647, got 2169518697 counts "
       "(130 "
       "rad)"},
      {"jitter", kPath + "bus: {jitter_probability: -0.5}\n",
       ":2:27: bus.jitter_probability: must be between 0 and 1, got -0.5"},
      {"drive_rate", kPath + "drive: {loop_rate_hz: 2500}\n",
       ":2:23: drive.loop_rate_hz: must be a whole multiple of the bus cycle's rate (1000 Hz), got "
       "2500"},
      {"drive_rate_above", kPath + "drive: {loop_rate_hz: 200000}\n",
       ":2:23: drive.loop_rate_hz: must be > 0 and at most 100000, got 200000"},
      {"drive_feedforward", kPath + "drive: {velocity_feedforward_gain: 1.2}\n",
       ":2:36: drive.velocity_feedforward_gain: must be between 0 and 1, got 1.2"},
      {"drive_torque_ff", kPath + "drive: {torque_feedforward: 1}\n",
       ":2:29: drive.torque_feedforward: expected true or false, got '1'"},
      // Files.
      {"missing_model", kPath + "model: nowhere.xml\n",
       ":2:8: model: file not found: {root}/scenarios/nowhere.xml"},
      {"missing_csv", "path:\n  joints: {csv: ../data/q.csv}\n",
       ":2:17: path.joints.csv: file not found: {root}/data/q.csv"},
      {"csv_content", "path:\n  joints: {csv: in.csv}\n", "in.csv:3:5: q2: 'abc' is not a number",
       "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n0.1,abc,0,0,0,0\n"},
      {"csv_joint_range", "path:\n  joints: {csv: in.csv}\n",
       "in.csv:3:9: q5: q5 = 4 rad is outside the joint's range [-2.0944, 2.0944] rad (table 1)",
       "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n0,0,0,0,4,0\n"},
      {"csv_ragged", "path:\n  joints: {csv: in.csv}\n",
       "in.csv:3:10: q6: missing: the row has 5 fields, the header has 6",
       "q1,q2,q3,q4,q5,q6\n0,0,0,0,0,0\n0,0,0,0,0\n"},
      // Paths.
      {"two_sources", "path:\n  paper_case: 5.2-line\n  joints: {csv: in.csv}\n",
       ":3:11: path.joints: a path has one source; paper_case is given too"},
      {"no_source", "path: {}\n", ":1:7: path: needs one of joints, paper_case or pieces"},
      {"rough_period_unused", "path: {paper_case: 5.2-line, rough_period_s: 0.002}\n",
       ":1:46: path.rough_period_s: only used with pieces"},
      {"paper_case", "path: {paper_case: 4.3-ar}\n",
       ":1:20: path.paper_case: unknown value '4.3-ar'; did you mean '4.3-arc'?"},
      {"row_length", "path:\n  joints:\n    positions: [[0, 0, 0, 0, 0, 0], [0.1, 0, 0, 0, 0]]\n",
       ":3:37: path.joints.positions[1]: expected a list of 6 values, got 5"},
      {"joint_range", "path:\n  joints:\n    positions: [[0, 0, 0, 0, 0, 0], [0, 0, 0, 0, 4, 0]]\n",
       ":3:50: path.joints.positions[1][4]: q5 = 4 rad is outside the joint's range [-2.0944, "
       "2.0944] rad (table 1)"},
      {"one_position", "path:\n  joints: {positions: [[0, 0, 0, 0, 0, 0]]}\n",
       ":2:23: path.joints.positions: needs at least 2 distinct positions, got 1 position"},
      {"times_order",
       "path:\n  joints:\n    positions: [[0, 0, 0, 0, 0, 0], [0.1, 0, 0, 0, 0, 0]]\n    times_s: "
       "[0.1, 0.1]\n",
       ":4:20: path.joints.times_s[1]: times must increase strictly, got 0.1 after 0.1"},
      {"times_length",
       "path:\n  joints:\n    positions: [[0, 0, 0, 0, 0, 0], [0.1, 0, 0, 0, 0, 0]]\n    times_s: "
       "[0]\n",
       ":4:14: path.joints.times_s: expected a list of 2 values, got 1"},
      // Task-space pieces.
      {"no_pieces", "path: {pieces: []}\n", ":1:16: path.pieces: needs at least one piece"},
      {"piece_kind", "path:\n  pieces:\n    - {kind: lien}\n",
       ":3:14: path.pieces[0].kind: unknown value 'lien'; did you mean 'line'?"},
      {"first_orientation",
       "path:\n  pieces:\n    - {kind: line, start_mm: [0, 300, -400], end_mm: [0, 350, -400], "
       "speed_mm_s: 100}\n",
       ":3:7: path.pieces[0]: the first piece needs its orientation (orientation, or "
       "start_orientation)"},
      {"not_rotation",
       "path:\n  pieces:\n    - kind: line\n      start_mm: [0, 300, -400]\n      end_mm: [0, 350, "
       "-400]\n"
       "      orientation: [[1, 0, 0], [0, 1, 0], [0, 0, 2]]\n      speed_mm_s: 100\n",
       ":6:20: path.pieces[0].orientation: is not a rotation matrix (max |R^T R - I| = 3, det = "
       "2)"},
      {"piece_join",
       "path:\n  pieces:\n    - {kind: line, start_mm: [0, 300, -400], end_mm: [0, 350, -400], "
       "orientation: {rpy_rad: [3.14, 0, 0]}, "
       "speed_mm_s: 100}\n    - {kind: line, start_mm: [0, 351, -400], end_mm: [0, 400, -400], "
       "speed_mm_s: 100}\n",
       ":4:30: path.pieces[1].start_mm: the piece starts 1 mm from where path.pieces[0] ends; "
       "leave start_mm out to join them"},
      {"collinear_arc",
       "path:\n  pieces:\n    - {kind: arc, start_mm: [0, 300, -400], middle_mm: [0, 325, -400], "
       "end_mm: [0, 350, -400], "
       "orientation: {rpy_rad: [3.14, 0, 0]}, speed_mm_s: 100}\n",
       ":3:7: path.pieces[0]: arc path: the points [0, 300, -400] mm, [0, 325, -400] mm, [0, 350, "
       "-400] mm are collinear, so no circle passes them"},
      {"accel_unused",
       "path:\n  pieces:\n    - {kind: line, start_mm: [0, 300, -400], end_mm: [0, 350, -400], "
       "orientation: {rpy_rad: [3.14, 0, 0]}, "
       "speed_mm_s: 100, accel_mm_s2: 1000}\n",
       ":3:138: path.pieces[0].accel_mm_s2: only used with profile trapezoidal or s_type"},
      {"too_many_positions",
       "path:\n  pieces:\n    - {kind: line, start_mm: [0, 300, -400], end_mm: [0, 350, -400], "
       "orientation: {rpy_rad: [3.14, 0, 0]}, "
       "speed_mm_s: 0.01}\n",
       ":3:7: path.pieces[0]: the pieces up to this one make more than 1000000 positions at "
       "rough_period_s 0.002 s; "
       "raise the speed or the period"},
      {"speed_missing",
       "path:\n  pieces:\n    - {kind: line, start_mm: [0, 300, -400], end_mm: [0, 350, -400], "
       "orientation: {rpy_rad: [3.14, 0, 0]}}\n",
       ":3:7: path.pieces[0].speed_mm_s: required key is missing"},
      {"speed_typo",
       "path:\n  pieces:\n    - {kind: line, start_mm: [0, 300, -400], end_mm: [0, 350, -400], "
       "orientation: {rpy_rad: [3.14, 0, 0]}, "
       "speed: 100}\n",
       ":3:108: path.pieces[0].speed: unknown key; did you mean 'speed_mm_s'?"},
  };
}

using ScenarioLoadErrors = ScenarioDirectory;

TEST_F(ScenarioLoadErrors, EveryMalformedFileGivesItsExactMessage) {
  const std::vector<Malformed> rows = malformed_files();
  ASSERT_GE(rows.size(), 30u);
  for (const Malformed& row : rows) {
    SCOPED_TRACE(row.name);
    const std::string file = write(std::string(row.name) + ".yaml", row.yaml);
    if (!row.csv.empty()) write("in.csv", row.csv);
    // A CSV's own errors name the CSV; everything else names the scenario.
    const std::string prefix = row.csv.empty() ? file : root() + "/scenarios/";
    try {
      load_scenario(file);
      ADD_FAILURE() << "loaded without an error";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.what(), prefix + replace_root(row.expected, root()));
    }
  }
}

TEST_F(ScenarioLoadErrors, FileItselfMissingOrAFolder) {
  const std::string missing = root() + "/scenarios/none.yaml";
  EXPECT_THROW(
      {
        try {
          load_scenario(missing);
        } catch (const ScenarioError& e) {
          EXPECT_EQ(std::string(e.what()), missing + ": file not found");
          throw;
        }
      },
      ScenarioError);
  try {
    load_scenario(root() + "/scenarios");
    ADD_FAILURE() << "loaded a folder";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()), root() + "/scenarios: not a regular file");
  }
}

TEST_F(ScenarioLoadErrors, AFileNameThatIsNotUtf8IsRefusedAndEscaped) {
  // The name would be in summary.json; the message shows it escaped, on one line.
  const std::string file = write("caf\xe9\n.yaml", "name: cafe\n" + kPath);
  try {
    load_scenario(file);
    ADD_FAILURE() << "loaded without an error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(std::string(e.what()),
              root() + "/scenarios/caf\\xe9\\x0a.yaml: the file name is not UTF-8; rename it");
  }
  // A UTF-8 name and UTF-8 text load as they are.
  const Scenario s =
      load_scenario(write("caf\xc3\xa9.yaml", "name: cafe\ndescription: \xe6\x97\xa5\n" + kPath));
  EXPECT_EQ(s.description, "\xe6\x97\xa5");
  EXPECT_EQ(s.file, root() + "/scenarios/caf\xc3\xa9.yaml");
}

TEST_F(ScenarioLoadErrors, WithoutAModelBesideItAScenarioGetsTheBuiltRobot) {
  // No ../models/robot6.xml next to this file: the default is the source tree's model.
  const std::string file = write("deeper/s.yaml", kPath);
  EXPECT_EQ(load_scenario(file).model_file, std::string(MRTSLTP_MODELS_DIR) + "/robot6.xml");
}

}  // namespace
}  // namespace mrtsltp::sim

namespace mrtsltp::sim {
namespace {

using ScenarioPlant = ScenarioDirectory;

TEST_F(ScenarioPlant, PresetsAndOverridesOneNumberOrSix) {
  const Scenario loaded = load_scenario(write("loaded.yaml", kPath));
  EXPECT_EQ(loaded.plant.preset, PlantPreset::Loaded);  // the default
  EXPECT_EQ(loaded.plant.payload_kg, plant_preset(PlantPreset::Loaded).payload_kg);
  const Scenario s = load_scenario(
      write("overrides.yaml", kPath + "plant:\n  payload_kg: 20\n  coulomb_friction_nm: 2\n"
                                      "  gear_ratio: [100, 100, 100, 50, 50, 50]\n"
                                      "drive: {velocity_feedforward_gain: 0.7, torque_feedforward: "
                                      "false, loop_rate_hz: 4000, velocity_bandwidth_hz: 150}\n"));
  EXPECT_EQ(s.plant.payload_kg, 20);
  for (const double c : s.plant.coulomb_friction_nm) EXPECT_EQ(c, 2);
  EXPECT_EQ(s.plant.gear_ratio[0], 100);
  EXPECT_EQ(s.plant.gear_ratio[5], 50);
  // What was not overridden keeps the preset's value.
  EXPECT_EQ(s.plant.joint_stiffness_nm_rad,
            plant_preset(PlantPreset::Loaded).joint_stiffness_nm_rad);
  EXPECT_EQ(s.drive.servo.velocity_feedforward_gain, 0.7);
  EXPECT_FALSE(s.drive.servo.torque_feedforward);
  EXPECT_EQ(s.drive.servo.loop_rate_hz, 4000);
  EXPECT_EQ(s.drive.servo.velocity_bandwidth_hz, 150);
  const Scenario bench =
      load_scenario(write("bench.yaml", kPath + "plant: {preset: paper-bench}\n"));
  EXPECT_EQ(bench.plant.preset, PlantPreset::PaperBench);
  EXPECT_EQ(bench.plant.payload_kg, 0);
  EXPECT_EQ(bench.plant.coulomb_friction_nm,
            plant_preset(PlantPreset::PaperBench).coulomb_friction_nm);
}

}  // namespace
}  // namespace mrtsltp::sim
