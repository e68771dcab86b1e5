// libFuzzer target: `mrtsltp plan` as a user runs it, options and all, on small random inputs.
//
// The bytes choose a small polyline (1 to 6 axes, 2 to 16 points, at one of ten scales, with a
// t, a vf or no feed column, repeated points) written as the position CSV on standard input, the
// limits and the period, and then any number of further arguments: plan's options with values
// made from the bytes or raw, and raw tokens. The command line is parsed and run by the very code
// of the executable (add_plan_command and run_command_line: the same CLI11 option definitions,
// checks and exit statuses), in this process, with standard output on a memory file.
// --max-samples 5000 bounds each execution; arguments that would change what the checks below
// rely on (the output, the limits, the period, the window, the bound, help) are left out.
//
// What is checked (a broken promise aborts, which libFuzzer counts as a crash):
// - exit 0 or 2 only: 3 is an internal error (a defect), 1 is not plan's;
// - exit 2: standard error is one line, "mrtsltp: error: " and the message, printable, at most
//   io::kMaxMessageLine bytes after the prefix (standard output may hold the rows written before
//   the error: it is streamed);
// - exit 0: the output is the trajectory, "t,q1..qN" then one row per period from t = 0; the first
//   row is the first point exactly; no sample-to-sample step of axis j exceeds V_max^j T and no
//   change of step A_max^j T^2 (within rounding); without a stop command the last two rows are
//   the last point.
#include <fcntl.h>
#include <fuzzer/FuzzedDataProvider.h>
#include <sys/mman.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_status.hpp"
#include "mrtsltp/io/message_text.hpp"
#include "mrtsltp/planner/realtime.hpp"

namespace {

constexpr long long kMaxSamples = 5000;

[[noreturn]] void violated(const std::string& what, const std::vector<std::string>& args) {
  std::string line;
  for (const std::string& a : args) line += " '" + a + "'";
  std::fprintf(stderr, "plan_fuzzer: invariant violated: %s\n  mrtsltp%s\n", what.c_str(),
               line.c_str());
  std::abort();
}

std::string number_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// What the bytes chose: the input, the limits the checks use, and the command line.
struct Case {
  int axes = 1;
  std::vector<Eigen::VectorXd> points;
  std::string csv;
  Eigen::VectorXd vmax, amax;
  double period = 0.001;
  bool stops = false;  // a stop may be among the arguments: the end is where it stopped
  std::vector<std::string> args;
};

void make_input(FuzzedDataProvider& bytes, Case& c) {
  c.axes = bytes.ConsumeIntegralInRange(1, 6);
  const int count = bytes.ConsumeIntegralInRange(2, 16);
  const double scale = std::pow(10.0, -bytes.ConsumeIntegralInRange(0, 9));
  const int feed_column = bytes.ConsumeIntegralInRange(0, 2);  // none, t, vf
  std::ostringstream csv;
  if (feed_column == 1) csv << "t,";
  for (int j = 1; j <= c.axes; ++j) csv << (j > 1 ? "," : "") << "q" << j;
  csv << (feed_column == 2 ? ",vf\n" : "\n");
  double t = 0;
  Eigen::VectorXd q(c.axes);
  for (int i = 0; i < count; ++i) {
    // One point in eight repeats the last one (merged by the planner).
    if (i == 0 || bytes.ConsumeIntegralInRange(0, 7) != 0) {
      for (int j = 0; j < c.axes; ++j) q[j] = bytes.ConsumeIntegral<std::int8_t>() * scale;
    }
    c.points.push_back(q);
    if (feed_column == 1) {
      csv << number_text(t) << ",";
      t += (1 + bytes.ConsumeIntegral<std::uint8_t>()) * 1e-3;
    }
    for (int j = 0; j < c.axes; ++j) csv << (j > 0 ? "," : "") << number_text(q[j]);
    if (feed_column == 2)
      csv << "," << number_text((1 + bytes.ConsumeIntegral<std::uint8_t>()) * 0.02);
    csv << "\n";
  }
  c.csv = csv.str();
}

// A value for an option: a number from the bytes in [lo, hi], or raw text.
std::string value(FuzzedDataProvider& bytes, double lo, double hi) {
  if (bytes.ConsumeIntegralInRange(0, 3) == 0) return bytes.ConsumeRandomLengthString(12);
  return number_text(bytes.ConsumeFloatingPointInRange(lo, hi));
}

// Arguments whose effect the checks depend on, or that end the command before it plans.
bool reserved(const std::string& token) {
  for (const char* prefix : {"-o", "--output", "--vmax", "--amax", "--period", "--lookahead",
                             "--max-samples", "-h", "--help"}) {
    if (token.rfind(prefix, 0) == 0) return true;
  }
  return false;
}

void make_arguments(FuzzedDataProvider& bytes, Case& c) {
  c.vmax.resize(c.axes);
  c.amax.resize(c.axes);
  std::string vmax, amax;
  const bool per_axis = bytes.ConsumeBool();
  for (int j = 0; j < c.axes; ++j) {
    c.vmax[j] = (1 + bytes.ConsumeIntegral<std::uint8_t>()) * 0.05;
    const double a = c.amax[j] = (1 + bytes.ConsumeIntegral<std::uint8_t>()) * 0.5;
    if (!per_axis) {
      c.vmax.setConstant(c.vmax[0]);
      c.amax.setConstant(a);
      vmax = number_text(c.vmax[0]), amax = number_text(a);
      break;
    }
    vmax += (j > 0 ? "," : "") + number_text(c.vmax[j]);
    amax += (j > 0 ? "," : "") + number_text(a);
  }
  constexpr double kPeriods[] = {0.001, 0.002, 0.0005, 0.004, 0.01, 0.00025};
  c.period = kPeriods[bytes.ConsumeIntegralInRange(0, 5)];
  c.args = {"mrtsltp",
            "plan",
            "-",
            "-o",
            "-",
            "--vmax",
            vmax,
            "--amax",
            amax,
            "--period",
            number_text(c.period),
            "--max-samples",
            std::to_string(kMaxSamples)};
  // The window: mostly the paper's fixed k, small; the adaptive default (which reserves 8192
  // segments, milliseconds under the sanitizers) one time in eight; a raw value one in sixteen.
  // The blend: the default (the paper's) but one time in four, the geometric one.
  const int k = bytes.ConsumeIntegralInRange(0, 31);
  if (k < 20) {
    c.args.insert(c.args.end(), {"--lookahead", std::to_string(k + 1)});
  } else if (k < 24) {
    c.args.insert(c.args.end(), {"--lookahead", "auto"});
  } else if (k < 26) {
    c.args.insert(c.args.end(), {"--lookahead", bytes.ConsumeRandomLengthString(12)});
  }
  if (k % 4 == 3) c.args.insert(c.args.end(), {"--blend", "geometric"});
  while (bytes.remaining_bytes() > 0 && c.args.size() < 40) {
    // Command times from 0, on and off the sample grid, inside the first second or so.
    const auto time = [&] { return value(bytes, 0, bytes.ConsumeBool() ? 4 * c.period : 1.5); };
    switch (bytes.ConsumeIntegralInRange(0, 9)) {
      case 0: {
        // A stop and a resume after it.
        const double stop = bytes.ConsumeFloatingPointInRange(0.0, 1.0);
        const double resume = stop + bytes.ConsumeFloatingPointInRange(0.0, 0.5);
        c.args.insert(c.args.end(),
                      {"--stop-at", number_text(stop), "--resume-at", number_text(resume)});
        c.stops = true;
        break;
      }
      case 1:
        c.args.push_back("--filter-taps");
        c.args.push_back(std::to_string(bytes.ConsumeIntegralInRange(0, 40)));
        break;
      case 2: c.args.insert(c.args.end(), {"--max-jerk", value(bytes, 1, 1e5)}); break;
      case 3: c.args.insert(c.args.end(), {"--corner-tolerance", value(bytes, 1e-6, 1)}); break;
      case 4: {
        const std::string at = time();
        c.args.insert(c.args.end(), {"--override", at + ":" + value(bytes, 0.001, 3)});
        break;
      }
      case 5:
        c.args.insert(c.args.end(), {"--stop-at", time()});
        c.stops = true;
        break;
      case 6: c.args.insert(c.args.end(), {"--resume-at", time()}); break;
      case 7: {
        // An option with a raw value.
        constexpr const char* kOptions[] = {"--filter-taps", "--max-jerk", "--corner-tolerance",
                                            "--override",    "--stop-at",  "--resume-at"};
        const char* option = kOptions[bytes.ConsumeIntegralInRange(0, 5)];
        c.stops = c.stops || option == std::string("--stop-at");
        c.args.push_back(option);
        c.args.push_back(bytes.ConsumeRandomLengthString(16));
        break;
      }
      default: {
        // A raw token: a misspelt option, a stray value, "--", "--lookahead=7", ...
        const std::string token = bytes.ConsumeRandomLengthString(16);
        if (reserved(token)) break;
        if (token.find("stop") != std::string::npos) c.stops = true;
        c.args.push_back(token);
      }
    }
  }
}

// Standard output during the run: a memory file in place of descriptor 1.
class CapturedStdout {
 public:
  CapturedStdout() {
    std::fflush(stdout);
    saved_ = ::dup(STDOUT_FILENO);
    file_ = ::memfd_create("plan_fuzzer_stdout", 0);
    if (saved_ < 0 || file_ < 0 || ::dup2(file_, STDOUT_FILENO) < 0) std::abort();
  }
  // Restores descriptor 1 and returns what was written.
  std::string finish() {
    std::cout.flush();
    ::dup2(saved_, STDOUT_FILENO);
    std::string text(static_cast<std::size_t>(::lseek(file_, 0, SEEK_END)), '\0');
    if (::pread(file_, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
      std::abort();
    return text;
  }
  ~CapturedStdout() {
    ::close(file_);
    ::close(saved_);
  }

 private:
  int saved_ = -1, file_ = -1;
};

struct Outcome {
  int status = 0;
  std::string out, err;
};

Outcome run(const Case& c) {
  std::vector<std::string> args = c.args;
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::istringstream in(c.csv);
  std::ostringstream err;
  std::streambuf* const cin_buffer = std::cin.rdbuf(in.rdbuf());
  std::streambuf* const cerr_buffer = std::cerr.rdbuf(err.rdbuf());
  std::cin.clear();
  Outcome outcome;
  CapturedStdout out;
  {
    CLI::App root{"mrtsltp"};
    root.require_subcommand(1);
    mrtsltp::app::add_plan_command(root);
    outcome.status =
        mrtsltp::app::run_command_line(root, static_cast<int>(argv.size()) - 1, argv.data());
  }
  outcome.out = out.finish();
  std::cin.rdbuf(cin_buffer);
  std::cerr.rdbuf(cerr_buffer);
  std::cin.clear();
  outcome.err = err.str();
  return outcome;
}

void check_error(const Case& c, const Outcome& o) {
  const std::string prefix = "mrtsltp: error: ";
  if (o.err.rfind(prefix, 0) != 0) violated("exit 2 without 'mrtsltp: error: ': " + o.err, c.args);
  const std::string message = o.err.substr(prefix.size(), o.err.size() - prefix.size() - 1);
  if (o.err.back() != '\n' || message.find('\n') != std::string::npos)
    violated("the error is not one line: " + mrtsltp::io::escaped(o.err), c.args);
  if (message.empty() || mrtsltp::io::one_line(message) != message)
    violated("the message is empty, unescaped or too long: " + message, c.args);
}

std::vector<double> parse_row(const std::string& line, const Case& c) {
  std::vector<double> values;
  const char* p = line.data();
  const char* const end = p + line.size();
  while (p < end) {
    double v = 0;
    const auto result = std::from_chars(p, end, v);
    if (result.ec != std::errc()) violated("an output field is not a number: " + line, c.args);
    values.push_back(v);
    p = result.ptr;
    if (p < end && *p++ != ',') violated("an output row is malformed: " + line, c.args);
  }
  if (values.size() != static_cast<std::size_t>(c.axes) + 1)
    violated("an output row has the wrong number of fields: " + line, c.args);
  return values;
}

void check_trajectory(const Case& c, const Outcome& o) {
  std::istringstream out(o.out);
  std::string line;
  std::string header = "t";
  for (int j = 1; j <= c.axes; ++j) header += ",q" + std::to_string(j);
  if (!std::getline(out, line) || line != header) violated("the header is not " + header, c.args);
  std::vector<std::vector<double>> rows;
  while (std::getline(out, line)) rows.push_back(parse_row(line, c));
  if (rows.size() < 2) violated("fewer than 2 samples", c.args);
  for (int j = 0; j < c.axes; ++j) {
    if (rows[0][j + 1] != c.points[0][j])
      violated("the first sample is not the first point", c.args);
  }
  if (rows[0][0] != 0) violated("the first sample is not at t = 0", c.args);
  // Rounding allowance of the finite differences, as the planner's tests' checker has it
  // (tests/planner/trajectory_check.cpp): 1e-9 of the limit and a few ulps of the largest
  // coordinate.
  double scale = 1;
  for (const Eigen::VectorXd& p : c.points) scale = std::max(scale, p.cwiseAbs().maxCoeff());
  const double position_rounding = 8 * std::numeric_limits<double>::epsilon() * scale;
  const double T = c.period;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (!(rows[i][0] > rows[i - 1][0])) violated("times do not increase", c.args);
    for (int j = 0; j < c.axes; ++j) {
      const double step = std::abs(rows[i][j + 1] - rows[i - 1][j + 1]);
      if (!(step <= c.vmax[j] * T * (1 + 1e-9) + position_rounding)) {
        violated("axis " + std::to_string(j + 1) + " steps " + number_text(step) + " at sample " +
                     std::to_string(i) + ", more than V_max T = " + number_text(c.vmax[j] * T),
                 c.args);
      }
      if (i < 2) continue;
      const double change = std::abs(rows[i][j + 1] - 2 * rows[i - 1][j + 1] + rows[i - 2][j + 1]);
      if (!(change <= c.amax[j] * T * T * (1 + 1e-9) + 4 * position_rounding)) {
        violated("axis " + std::to_string(j + 1) + " changes its step by " + number_text(change) +
                     " at sample " + std::to_string(i - 1) +
                     ", more than A_max T^2 = " + number_text(c.amax[j] * T * T),
                 c.args);
      }
    }
  }
  if (c.stops) return;
  const Eigen::VectorXd& last = c.points.back();
  for (std::size_t i = rows.size() - 2; i < rows.size(); ++i) {
    for (int j = 0; j < c.axes; ++j) {
      if (std::abs(rows[i][j + 1] - last[j]) > 1e-9 * (1 + std::abs(last[j])))
        violated("the last rows are not the last point", c.args);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider bytes(data, size);
  Case c;
  make_input(bytes, c);
  make_arguments(bytes, c);
  const Outcome o = run(c);
  switch (o.status) {
    case 0: check_trajectory(c, o); break;
    case 2: check_error(c, o); break;
    default: violated("exit " + std::to_string(o.status) + ": " + o.err, c.args);
  }
  return 0;
}
