// `mrtsltp plan INPUT.csv -o OUTPUT.csv --vmax V --amax A [options]` (docs/cli.md): plans the
// input positions with the streaming planner, no simulation, and writes the sampled trajectory.
#include <sys/stat.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>

#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mrtsltp/io/atomic_file.hpp"
#include "mrtsltp/io/command_schedule.hpp"
#include "mrtsltp/io/csv_rows.hpp"
#include "mrtsltp/io/input_file.hpp"
#include "mrtsltp/io/message_text.hpp"
#include "mrtsltp/io/position_table.hpp"
#include "mrtsltp/planner/position_source.hpp"
#include "mrtsltp/planner/realtime.hpp"
#include "mrtsltp/planner/s_filter.hpp"
#include "options.hpp"

namespace mrtsltp::app {

namespace {

struct PlanArguments {
  std::string input, output;
  std::string vmax, amax;
  std::string lookahead = "auto";
  std::string blend = planner::blend_name(planner::PlannerOptions{}.blend);
  double period = 0.001;
  int filter_taps = 0;
  std::string max_jerk;  // chooses filter_taps from a jerk limit
  double corner_tolerance = std::numeric_limits<double>::infinity();
  long long max_samples = 20'000'000;
  bool json = false;
  std::vector<std::string> overrides;  // "T:F"
  std::vector<double> stop_at, resume_at;
};

// The documented ranges of the numeric options (docs/cli.md).
// From 1 us (EtherCAT's shortest cycles are tens of us) to 1 s, beyond which it is no
// interpolation period.
constexpr NumberRange kPeriodRange{1e-6, false, 1};
constexpr IntegerRange kFilterTapsRange{0, planner::kMaxSFilterTaps};
constexpr NumberRange kPositive{0, true, std::numeric_limits<double>::infinity()};
constexpr NumberRange kTimeRange{0, false, std::numeric_limits<double>::infinity()};
constexpr NumberRange kOverrideRange{planner::RealtimePlanner::kMinFeedOverride, false,
                                     planner::RealtimePlanner::kMaxFeedOverride};
// Two samples at least (the last two rows are at rest); at most 1e10, some 100 GB of output.
constexpr IntegerRange kMaxSamplesRange{2, 10'000'000'000};

io::CommandSchedule parse_commands(const PlanArguments& args) {
  std::vector<io::TimedCommand> commands;
  for (const std::string& item : args.overrides) {
    const auto colon = item.find(':');
    if (colon == std::string::npos)
      throw UsageError("--override: expected T:F (time in s, factor), got " + io::quoted(item));
    commands.push_back({io::TimedCommand::Kind::FeedOverride,
                        parse_number("--override", item.substr(0, colon), kTimeRange),
                        parse_number("--override", item.substr(colon + 1), kOverrideRange)});
  }
  for (double t : args.stop_at) commands.push_back({io::TimedCommand::Kind::Stop, t});
  for (double t : args.resume_at) commands.push_back({io::TimedCommand::Kind::Resume, t});
  try {
    return io::CommandSchedule(std::move(commands));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--override/--stop-at/--resume-at: ") + e.what());
  }
}

// Every command with its response; NaN (an event that never happened) is written as null.
nlohmann::ordered_json command_responses(const io::CommandSchedule& schedule) {
  nlohmann::ordered_json commands = nlohmann::ordered_json::array();
  for (const io::CommandResponse& r : schedule.responses()) {
    nlohmann::ordered_json c;
    c["kind"] = io::command_kind_name(r.command.kind);
    c["time_s"] = r.command.time;
    if (r.command.kind == io::TimedCommand::Kind::FeedOverride) c["factor"] = r.command.factor;
    c["effect_s"] = r.effect_s;
    c["first_change_s"] = r.first_change_s;
    c["new_speed_s"] = r.new_speed_s;
    c["response_ms"] = (r.first_change_s - r.command.time) * 1e3;
    c["to_new_speed_ms"] = (r.new_speed_s - r.command.time) * 1e3;
    commands.push_back(std::move(c));
  }
  return commands;
}

double worst_response_ms(const io::CommandSchedule& schedule) {
  double worst_ms = 0;
  for (const io::CommandResponse& r : schedule.responses()) {
    if (!std::isnan(r.first_change_s))
      worst_ms = std::max(worst_ms, (r.first_change_s - r.command.time) * 1e3);
  }
  return worst_ms;
}

// "auto" -> the adaptive window; "K" -> the paper's fixed k.
int parse_lookahead(const std::string& text) {
  if (text == "auto") return planner::kAdaptiveLookahead;
  int k = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), k);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() || k < 1 ||
      k > planner::kMaxLookahead) {
    throw UsageError("--lookahead: expected auto or a whole number of segments from 1 to " +
                     std::to_string(planner::kMaxLookahead) + ", got " + io::quoted(text));
  }
  return k;
}

planner::Blend parse_blend(const std::string& text) {
  if (const auto blend = planner::blend_named(text)) return *blend;
  throw UsageError("--blend: expected geometric or paper, got " + io::quoted(text));
}

// "V" or "V1,V2,...,VN" -> one value per axis.
// `speed_like`: a speed limit, refused below what the planner can represent.
Eigen::VectorXd parse_per_axis(const std::string& option, const std::string& text, int axes,
                               bool speed_like = false) {
  std::vector<double> values;
  // Every field between commas, the last one too: "1,2," is a value missing, not "1,2" (getline
  // would drop the empty field after the last comma).
  for (std::size_t begin = 0, comma = 0; comma != std::string::npos; begin = comma + 1) {
    comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? comma : comma - begin);
    double v = 0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || error != std::errc() || end != item.data() + item.size() ||
        !std::isfinite(v) || !(v > 0)) {
      throw UsageError(option + ": " + io::quoted(item) + " is not a finite number > 0");
    }
    if (speed_like && !planner::speed_is_representable(v)) {
      throw UsageError(option + ": '" + item +
                       "' is below the lowest speed the planner can represent, 1.5e-151 (its "
                       "square at the lowest feed override underflows)");
    }
    values.push_back(v);
  }
  if (values.size() == 1) return Eigen::VectorXd::Constant(axes, values[0]);
  if (static_cast<int>(values.size()) != axes) {
    throw UsageError(option + ": give one value or one per axis (" + std::to_string(axes) +
                     "), got " + std::to_string(values.size()));
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), axes);
}

// Refuses an output that is the input file itself (the same device and inode, whatever the
// names: a link, a path through another directory, standard input redirected from it): writing
// the plan would destroy what is being read.
void refuse_output_over_input(const PlanArguments& args) {
  struct stat input, output;
  const bool input_known = args.input == "-" ? ::fstat(STDIN_FILENO, &input) == 0
                                             : ::stat(args.input.c_str(), &input) == 0;
  if (args.output == "-" || !input_known || ::stat(args.output.c_str(), &output) != 0) return;
  if (input.st_dev == output.st_dev && input.st_ino == output.st_ino) {
    throw UsageError("-o: '" + args.output + "' is the input file (" +
                     (args.input == "-" ? std::string("standard input") : "'" + args.input + "'") +
                     "); writing the plan there would destroy it");
  }
}

void run_plan(const PlanArguments& args) {
  if (args.json && args.output == "-")
    throw UsageError("--json: the summary goes to standard output, which -o - already takes");
  refuse_output_over_input(args);
  // A plan killed by SIGINT or SIGTERM leaves no OUTPUT.tmp.PID.N behind.
  io::remove_temporaries_on_signal();
  const std::string input_name = args.input == "-" ? "stdin" : args.input;
  std::ifstream file_in;
  if (args.input != "-") file_in = io::open_input_file(args.input);
  std::istream& in = args.input == "-" ? std::cin : file_in;
  // Streamed: positions are read as the planner takes them, samples written as they are made, so
  // memory is the planner's window whatever the input's length (docs/cli.md).
  std::unique_ptr<io::PositionReader> reader;
  std::unique_ptr<io::PositionStream> source;
  try {
    reader = std::make_unique<io::PositionReader>(in, input_name);
    source = std::make_unique<io::PositionStream>(*reader);
  } catch (const io::PositionTableError& e) {
    throw UsageError(e.what());
  }
  const int axes = reader->axes();
  planner::AxisLimits limits{parse_per_axis("--vmax", args.vmax, axes, true),
                             parse_per_axis("--amax", args.amax, axes)};
  planner::PlannerOptions options;
  options.lookahead = parse_lookahead(args.lookahead);
  options.blend = parse_blend(args.blend);
  options.period = args.period;
  options.corner_tolerance = args.corner_tolerance;
  options.measure_replan_time = true;
  int filter_taps = args.filter_taps;
  if (!args.max_jerk.empty()) {
    if (filter_taps > 0)
      throw UsageError("--max-jerk: give either --max-jerk or --filter-taps, not both");
    try {
      filter_taps = planner::s_filter_taps_for_jerk(
          limits.max_acceleration, parse_per_axis("--max-jerk", args.max_jerk, axes), args.period);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--max-jerk: ") + e.what());
    }
  }

  io::CommandSchedule schedule = parse_commands(args);
  std::unique_ptr<planner::RealtimePlanner> planner;
  try {
    planner = std::make_unique<planner::RealtimePlanner>(limits, options, source->start());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::unique_ptr<planner::SFilter> filter;
  if (filter_taps > 0) filter = std::make_unique<planner::SFilter>(filter_taps, source->start());

  io::AtomicFile file(args.output);
  std::ostream& out = file.stream();
  out << "t";
  for (int j = 1; j <= axes; ++j) out << ",q" << j;
  out << "\n";

  const auto wall_start = std::chrono::steady_clock::now();
  Eigen::VectorXd planned(axes), sample(axes), previous(axes);
  long long samples = 0, rest_run = 0;
  double rest_since = 0;
  while (true) {
    try {
      planner::fill_window(*planner, *source);
    } catch (const io::PositionTableError& e) {
      throw UsageError(e.what());  // the reader's, with its line and column
    } catch (const std::invalid_argument& e) {
      throw UsageError(input_name + ":" + std::to_string(source->line()) + ": " + e.what());
    }
    const double t = planner->next_sample_time();
    schedule.deliver(*planner);
    const planner::PlannerStatus status = planner->next_sample(planned);
    schedule.observe(*planner, status, t);
    if (filter) {
      filter->push(planned, sample);
    } else {
      sample = planned;
    }
    io::write_row(out, t, sample);
    if (samples > 0 && sample == previous) {
      if (rest_run++ == 0) rest_since = t - options.period;
    } else {
      rest_run = 0;
    }
    previous = sample;
    ++samples;
    const bool filter_done = !filter || filter->settled();
    const bool at_end = status == planner::PlannerStatus::Finished ||
                        (status == planner::PlannerStatus::Stopped && !schedule.resume_pending());
    if (at_end && filter_done && rest_run >= 1) break;
    if (samples >= args.max_samples) {
      throw UsageError("--max-samples: the trajectory needs more than " +
                       std::to_string(args.max_samples) +
                       " samples; are the limits or the period far too small?");
    }
  }
  file.commit();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  if (args.json) {
    const planner::DurationStats& stats = planner->replan_stats();
    nlohmann::ordered_json summary;
    summary["duration_s"] = rest_since;
    summary["segments"] = planner->segments_appended();
    summary["points"] = source->rows();
    summary["samples"] = samples;
    summary["axes"] = axes;
    if (options.lookahead == planner::kAdaptiveLookahead) {
      summary["lookahead"] = "auto";
    } else {
      summary["lookahead"] = options.lookahead;
    }
    summary["blend"] = planner::blend_name(options.blend);
    summary["window_peak"] = planner->window_peak();
    summary["period_s"] = options.period;
    summary["filter_taps"] = filter_taps;
    summary["replans"] = stats.count();
    summary["plan_us_median"] = stats.quantile_seconds(0.5) * 1e6;
    summary["plan_us_max"] = stats.max_seconds() * 1e6;
    summary["plan_us_mean"] = stats.count() ? stats.total_seconds() / stats.count() * 1e6 : 0.0;
    summary["wall_s"] = wall;
    summary["commands"] = command_responses(schedule);
    summary["response_ms_max"] = worst_response_ms(schedule);
    std::cout << summary.dump() << "\n";
  }
}

}  // namespace

void add_plan_command(CLI::App& root) {
  auto args = std::make_shared<PlanArguments>();
  CLI::App* cmd = root.add_subcommand(
      "plan",
      "Plan joint positions with the streaming look-ahead planner (no simulation) and write the\n"
      "trajectory sampled every period: header t,q1..qN, first row the first position, last rows\n"
      "the last position at rest.");
  cmd->add_option("input", args->input,
                  "CSV (- : standard input) with header q1..qN (N = 1..32), optional t (times, s: "
                  "feed of segment i is\n"
                  "L_i/(t_{i+1}-t_i)) or vf (feed of the segment starting on that row); neither:\n"
                  "unlimited feed")
      ->required();
  cmd->add_option("-o,--output", args->output,
                  "output CSV (- : standard output), a file written completely or not at all; "
                  "not\n"
                  "the input")
      ->required();
  cmd->add_option("--vmax", args->vmax, "max velocity per axis, rad/s: one value or V1,...,VN")
      ->required();
  cmd->add_option("--amax", args->amax,
                  "max acceleration per axis, rad/s^2: one value or A1,...,AN")
      ->required();
  cmd->add_option("--lookahead", args->lookahead,
                  "look-ahead window k, segments (1..1048576), or auto: as far as the plan\n"
                  "depends on it (the braking distance), at most 8192 segments")
      ->capture_default_str();
  cmd->add_option("--blend", args->blend,
                  "the transition at each corner: geometric, as wide as the segments (and\n"
                  "--corner-tolerance) allow, its speed changing within it; or paper, the\n"
                  "paper's parabola at constant speed, whose size is tied to that speed")
      ->capture_default_str();
  add_number_option(*cmd, "--period", args->period, kPeriodRange, "interpolation period T, s");
  add_integer_option(*cmd, "--filter-taps", args->filter_taps, kFilterTapsRange,
                     "S-filter taps per stage m (0 = off); jerk <= 2 A_max / (m T)");
  cmd->add_option(
      "--max-jerk", args->max_jerk,
      "jerk limit per axis, rad/s^3 (one value or J1,...,JN): chooses the S-filter taps\n"
      "m = ceil(2 A_max / (J T)) so that the filtered jerk stays within it");
  add_number_option(
      *cmd, "--corner-tolerance", args->corner_tolerance, kPositive,
      "max distance of the path from each corner point (joint-space norm, rad); default:\n"
      "only L_s <= half the shorter segment");
  add_integer_option(*cmd, "--max-samples", args->max_samples, kMaxSamplesRange,
                     "refuse trajectories longer than this many samples");
  cmd->add_option("--override", args->overrides,
                  "T:F (repeatable): at time T s (>= 0) set the feed override factor to F "
                  "(0.001..100)");
  add_number_list_option(*cmd, "--stop-at", args->stop_at, kTimeRange,
                         "stop command at time T s: brake on the path to rest");
  add_number_list_option(*cmd, "--resume-at", args->resume_at, kTimeRange,
                         "resume after the stop at time T s, to the same end");
  cmd->add_flag(
      "--json", args->json,
      "print a JSON summary: duration_s, segments, samples, the settings, window_peak,\n"
      "plan_us_median, plan_us_max, and per command its effect time, first changed sample\n"
      "and time to the new speed (docs/cli.md lists every key)");
  cmd->callback([args] { run_plan(*args); });
}

}  // namespace mrtsltp::app
