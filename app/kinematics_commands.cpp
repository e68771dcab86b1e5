// `mrtsltp fk Q1,...,Q6` and `mrtsltp ik POSE`: forward and inverse kinematics of the paper's robot
// (section 4.3, table 1; robot/kinematics). Numbers are printed in the shortest form that reads
// back exactly, so `mrtsltp fk $(mrtsltp ik POSE | head -1)` round-trips.
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "mrtsltp/io/message_text.hpp"
#include "mrtsltp/robot/kinematics.hpp"

namespace mrtsltp::app {
namespace {

// The numbers of one argument list: tokens joined, split on commas (so "1,2,3" and "1 2 3" and
// "1, 2,3" all work).
std::vector<double> parse_numbers(const std::string& what, const std::vector<std::string>& tokens) {
  std::string joined;
  for (const std::string& t : tokens) joined += (joined.empty() ? "" : ",") + t;
  std::vector<double> values;
  std::stringstream stream(joined);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    if (item.empty() && stream.eof() && !values.empty()) break;  // a trailing comma
    double v = 0.0;
    const char* begin = item.data() + (item.size() > 1 && item[0] == '+' ? 1 : 0);
    const auto [end, error] = std::from_chars(begin, item.data() + item.size(), v);
    if (item.empty() || error != std::errc() || end != item.data() + item.size() ||
        !std::isfinite(v)) {
      throw UsageError(what + ": value " + std::to_string(values.size() + 1) + " " +
                       io::quoted(item) + " is not a finite number");
    }
    values.push_back(v);
  }
  return values;
}

// Magnitudes below 1e-14 (cos(90 deg) in floating point) are shown as 0.
double shown(double v) { return std::abs(v) < 1e-14 ? 0.0 : v; }

// Shortest exact form.
std::string number(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, shown(v));
  return std::string(buffer, result.ptr);
}

std::string joined(const double* v, int n, const char* separator) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? separator : "") + number(v[i]);
  return out;
}

nlohmann::ordered_json numbers_json(const double* v, int n) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < n; ++i) out.push_back(shown(v[i]));
  return out;
}

nlohmann::ordered_json matrix_json(const Eigen::Matrix4d& m) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector4d row = m.row(i).transpose();
    out.push_back(numbers_json(row.data(), 4));
  }
  return out;
}

// The numbers come from CLI11's extra arguments, where an option it does not know also lands: a
// token spelt like one ("--jsn", "-x"; a number starts with a digit, '.' or a sign before one) is
// refused as CLI11 refuses an unknown option of any other subcommand; after "--", the end of the
// options, every token is a value. The numbers are the tokens less that "--".
std::vector<std::string> values_of(std::vector<std::string> tokens) {
  const auto end_of_options = std::find(tokens.begin(), tokens.end(), "--");
  for (auto t = tokens.begin(); t != end_of_options; ++t) {
    const bool numeric =
        t->size() > 1 && (std::isdigit(static_cast<unsigned char>((*t)[1])) || (*t)[1] == '.');
    if (t->size() > 1 && (*t)[0] == '-' && !numeric) throw CLI::ExtrasError({*t});
  }
  if (end_of_options != tokens.end()) tokens.erase(end_of_options);
  return tokens;
}

void run_fk(const std::vector<std::string>& tokens, bool json) {
  const std::vector<double> values = parse_numbers("fk", values_of(tokens));
  if (values.size() != 6) {
    throw UsageError("fk: expected 6 joint values Q1,...,Q6 in radians, got " +
                     std::to_string(values.size()));
  }
  const robot::Vector6d q = Eigen::Map<const robot::Vector6d>(values.data());
  const robot::RobotDescription& arm = robot::paper_robot();
  try {
    robot::check_in_range(arm, q);
  } catch (const robot::KinematicsError& e) {
    throw UsageError(std::string("fk: ") + e.what());
  }
  const Eigen::Matrix4d t = robot::forward_kinematics(arm, q).matrix();
  if (json) {
    const nlohmann::ordered_json out = {{"q_rad", numbers_json(q.data(), 6)},
                                        {"pose_mm", matrix_json(t)}};
    std::cout << out.dump() << "\n";
    return;
  }
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector4d row = t.row(i).transpose();
    std::cout << joined(row.data(), 4, " ") << "\n";
  }
}

// Fixed-axis roll-pitch-yaw: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rpy_rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void run_ik(const std::vector<std::string>& tokens, bool json) {
  const std::vector<double> v = parse_numbers("ik", values_of(tokens));
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (v.size() == 12) {
    Eigen::Matrix3d r;
    r << v[0], v[1], v[2], v[4], v[5], v[6], v[8], v[9], v[10];
    pose.translation() << v[3], v[7], v[11];
    // Matrices copied from a text are rounded (the paper's have 3 decimals): accept up to 1e-2
    // from orthonormal and solve for the nearest rotation, saying so.
    const double error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (error > 1e-2 || r.determinant() <= 0.0) {
      throw UsageError("ik: the 3x3 part of the pose is not a rotation (max |R^T R - I| = " +
                       number(error) + ", det = " + number(r.determinant()) + ")");
    }
    pose.linear() = robot::nearest_rotation(r);
    if (error > 1e-9) {
      std::cerr << "mrtsltp: note: R is orthonormal only to " << number(error)
                << "; solving for the nearest rotation\n";
    }
  } else if (v.size() == 6) {
    pose.translation() << v[0], v[1], v[2];
    pose.linear() = rpy_rotation(v[3], v[4], v[5]);
  } else {
    throw UsageError(
        "ik: expected 12 numbers (3x4 [R|p] row by row, mm) or 6 (x,y,z mm, roll,pitch,yaw "
        "rad), got " +
        std::to_string(v.size()));
  }
  std::vector<robot::Vector6d> solutions;
  try {
    solutions = robot::inverse_kinematics(robot::paper_robot(), pose);
  } catch (const robot::KinematicsError& e) {
    throw UsageError(std::string("ik: ") + e.what());
  }
  if (json) {
    nlohmann::ordered_json out = {{"pose_mm", matrix_json(pose.matrix())},
                                  {"count", solutions.size()}};
    out["solutions_rad"] = nlohmann::ordered_json::array();
    for (const robot::Vector6d& q : solutions)
      out["solutions_rad"].push_back(numbers_json(q.data(), 6));
    std::cout << out.dump() << "\n";
    return;
  }
  for (const robot::Vector6d& q : solutions) std::cout << joined(q.data(), 6, ",") << "\n";
}

// CLI11 keeps "--" (and what follows it) for a subcommand only while one of its positionals still
// wants a value; otherwise it hands them to the parent, which refuses them. So each command has
// a positional that wants values and takes none: its check refuses every token, which goes on
// to the unparsed arguments as before (validate_positionals), and "--" stays with the command.
void keep_end_of_options(CLI::App& cmd, std::vector<std::string>& never_filled) {
  cmd.validate_positionals();
  cmd.add_option("values", never_filled)
      ->check([](const std::string&) { return std::string("taken from the unparsed arguments"); })
      ->group("");
}

}  // namespace

// The numbers are taken from the subcommand's unparsed arguments rather than a positional option:
// CLI11 reads a token such as "-0.898,0.066,..." as an unknown short option, and with
// allow_extra_args it keeps such tokens, in order, with the plain ones.
void add_kinematics_commands(CLI::App& root) {
  struct Arguments {
    bool fk_json = false, ik_json = false;
    std::vector<std::string> never_filled;  // keep_end_of_options
  };
  auto args = std::make_shared<Arguments>();

  CLI::App* fk = root.add_subcommand(
      "fk",
      "Forward kinematics of the paper's robot (table 1, modified DH): prints the 4x4 tool pose,\n"
      "rotation and position in mm, one row per line.\n"
      "Usage: mrtsltp fk Q1,...,Q6 [--json]: six joint values in radians within table 1's ranges\n"
      "(separated by commas, or given as separate arguments).");
  fk->allow_extras(true);
  keep_end_of_options(*fk, args->never_filled);
  fk->add_flag("--json", args->fk_json, "print {\"q_rad\": [...], \"pose_mm\": 4x4} instead");
  fk->callback([args, fk] { run_fk(fk->remaining(), args->fk_json); });

  CLI::App* ik = root.add_subcommand(
      "ik",
      "Inverse kinematics of the paper's robot: prints every solution within table 1's joint "
      "ranges,\n"
      "one per line as Q1,...,Q6 in radians (the input format of fk); exit 2 if there is none.\n"
      "Usage: mrtsltp ik POSE [--json], POSE either\n"
      "  12 numbers R11,R12,R13,X,R21,R22,R23,Y,R31,R32,R33,Z: the 3x4 [R|p] row by row, mm (a\n"
      "     rounded R, up to 1e-2 from orthonormal, is replaced by the nearest rotation), or\n"
      "  6 numbers X,Y,Z,ROLL,PITCH,YAW: mm and radians, fixed-axis roll-pitch-yaw,\n"
      "     R = Rz(yaw) * Ry(pitch) * Rx(roll).\n"
      "At a singularity one member of the continuum is printed (q1 = 0 or q4 = 0 for the free "
      "angle).");
  ik->allow_extras(true);
  keep_end_of_options(*ik, args->never_filled);
  ik->add_flag("--json", args->ik_json,
               "print {\"pose_mm\": 4x4, \"count\": N, \"solutions_rad\": [[...], ...]} instead");
  ik->callback([args, ik] { run_ik(ik->remaining(), args->ik_json); });
}

}  // namespace mrtsltp::app
