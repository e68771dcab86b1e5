// One message format everywhere (docs/cli.md, "Exit status and errors"): every error is one line
// `mrtsltp: error: WHERE: FIELD: what` on stderr with exit status 2, whether the CSV, an option's
// value or CLI11's own parsing finds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli_run.hpp"

namespace mrtsltp::app::testing {
namespace {

struct ErrorCase {
  const char* name;
  const char* csv;  // the content of in.csv
  const char*
      arguments;        // after `mrtsltp`; IN, OUT and DIR stand for in.csv, out.csv, their folder
  const char* message;  // the whole line after "mrtsltp: error: ", likewise
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at))
    text.replace(at, from.size(), to), at += to.size();
  return text;
}

class OneLineErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(OneLineErrors, ExitTwoWithOnePrefixedLineThatSaysWhereAndWhat) {
  const ErrorCase& c = GetParam();
  const std::string dir = temporary_directory(std::string("messages-") + c.name);
  const std::string in = dir + "/in.csv", out = dir + "/out.csv";
  write_file(in, c.csv);
  const auto expand = [&](const std::string& text) {
    return replaced(replaced(replaced(text, "IN", in), "OUT", out), "DIR", dir);
  };
  const auto r = run_cli(expand(c.arguments));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "mrtsltp: error: " + expand(c.message) + "\n");
  EXPECT_FALSE(file_exists(out));
}

const char kLine[] = "q1,q2\n0,0\n1,1\n";

const ErrorCase kCases[] = {
    // The CSV: every error names its line and column, and the column's name where there is one.
    {"TooFewFields", "q1,q2\n0,0\n1\n", "plan IN -o OUT --vmax 1 --amax 1",
     "IN:3:2: q2: missing: the row has 1 fields, the header has 2"},
    {"TooManyFields", "q1,q2\n0,0\n1, 2 ,3\n", "plan IN -o OUT --vmax 1 --amax 1",
     "IN:3:7: the row has 3 fields, the header has 2"},
    {"FeedNotPositive", "q1,vf\n0,1\n1,-2\n2,1\n", "plan IN -o OUT --vmax 1 --amax 1",
     "IN:3:3: vf: feed velocity must be > 0, got '-2'"},
    {"NumberOverflow", "q1\n0\n1e400\n", "plan IN -o OUT --vmax 1 --amax 1",
     "IN:3:1: q1: '1e400' is out of the range of a double"},
    {"Directory", "", "plan DIR -o OUT --vmax 1 --amax 1", "DIR: is a directory, not a file"},
    // Options: the option is the field.
    {"Lookahead", kLine, "plan IN -o OUT --vmax 1 --amax 1 --lookahead 0",
     "--lookahead: expected auto or a whole number of segments from 1 to 1048576, got '0'"},
    {"Period", kLine, "plan IN -o OUT --vmax 1 --amax 1 --period -0.001",
     "--period: '-0.001' is not a finite number >= 1e-06 and <= 1"},
    {"CornerTolerance", kLine, "plan IN -o OUT --vmax 1 --amax 1 --corner-tolerance 0",
     "--corner-tolerance: '0' is not a finite number > 0"},
    // CLI11's own errors, in the same format, with where to read more.
    {"UnknownOption", kLine, "plan IN -o OUT --vmax 1 --amax 1 --vmx",
     "The following argument was not expected: --vmx; see mrtsltp plan --help"},
    {"MissingArgument", kLine, "plan IN -o OUT --vmax 1 --amax",
     "--amax: 1 required TEXT missing; see mrtsltp plan --help"},
    {"MissingOption", kLine, "plan IN -o OUT --vmax 1",
     "--amax is required; see mrtsltp plan --help"},
    {"BadNumber", kLine, "plan IN -o OUT --vmax 1 --amax 1 --filter-taps 1.5",
     "--filter-taps: '1.5' is not a whole number from 0 to 10000"},
    {"UnknownCommand", kLine, "plna IN", "plna: unknown command; see mrtsltp --help"},
    // An unknown option is refused naming it by every subcommand, fk and ik too, whose numbers
    // are extra arguments (where CLI11 leaves an option it does not know).
    {"FkUnknownOption", kLine, "fk 0 0 0 0 0 0 --jsn",
     "The following argument was not expected: --jsn; see mrtsltp fk --help"},
    {"FkUnknownOptionFirst", kLine, "fk --bogus 0,0,0,0,0,0",
     "The following argument was not expected: --bogus; see mrtsltp fk --help"},
    {"IkUnknownOption", kLine, "ik 595,0,465,0,0,0 -x",
     "The following argument was not expected: -x; see mrtsltp ik --help"},
    {"PathUnknownOption", kLine, "path 5.2-line -o OUT --bogus",
     "The following argument was not expected: --bogus; see mrtsltp path --help"},
#ifdef MRTSLTP_WITH_SIM
    {"CheckUnknownOption", kLine, "check --bogus IN",
     "The following argument was not expected: --bogus; see mrtsltp check --help"},
#endif
    // ... and so is one where a file name belongs: CLI11 would take it as the name.
    {"OutputIsAnOption", kLine, "plan IN -o --json --vmax 1 --amax 1",
     "--output: expected a value, got the option '--json'; see mrtsltp plan --help"},
    {"PathOutputIsAnOption", kLine, "path 5.2-line -o --bogus",
     "--output: expected a value, got the option '--bogus'; see mrtsltp path --help"},
    // One rule for every option that takes a value, a number's too: a value spelt like an option
    // (a long one, a short one, the end of options "--") is a missing value, not a bad number.
    {"StopAtIsAnOption", kLine, "plan IN -o OUT --vmax 1 --amax 1 --stop-at --bogus",
     "--stop-at: expected a value, got the option '--bogus'; see mrtsltp plan --help"},
    {"VmaxIsAShortOption", kLine, "plan IN -o OUT --amax 1 --vmax -o",
     "--vmax: expected a value, got the option '-o'; see mrtsltp plan --help"},
    {"PeriodIsAnOption", kLine, "plan IN -o OUT --vmax 1 --amax 1 --period --filter-taps 2",
     "--period: expected a value, got the option '--filter-taps'; see mrtsltp plan --help"},
    {"OverrideIsAnOptionAfterEquals", kLine, "plan IN -o OUT --vmax 1 --amax 1 --override=--json",
     "--override: expected a value, got the option '--json'; see mrtsltp plan --help"},
    {"LookaheadIsTheEndOfOptions", kLine, "plan IN -o OUT --vmax 1 --amax 1 --lookahead --",
     "--lookahead: expected a value, got the option '--'; see mrtsltp plan --help"},
    // A flag takes no value: CLI11 would say "Could not convert: --json = x".
    {"FkFlagWithAValue", kLine, "fk 0,0,0,0,0,0 --json=x",
     "--json: takes no value (a flag), got 'x'; see mrtsltp fk --help"},
    {"PlanFlagWithAValue", kLine, "plan IN -o OUT --vmax 1 --amax 1 --json=false",
     "--json: takes no value (a flag), got 'false'; see mrtsltp plan --help"},
#ifdef MRTSLTP_WITH_SIM
    {"RunFlagWithAValue", kLine, "run IN -o DIR/run --no-render=1",
     "--no-render: takes no value (a flag), got '1'; see mrtsltp run --help"},
    // The suite's internal option to its workers, as every number of the command line.
    {"RunVariantNotANumber", kLine, "run IN -o DIR/run --worker --variant abc",
     "--variant: 'abc' is not a whole number from 0 to 99999"},
#endif
    // A negative number is a value, refused (or taken) by the option's own range.
    {"StopAtNegative", kLine, "plan IN -o OUT --vmax 1 --amax 1 --stop-at -1",
     "--stop-at: '-1' is not a finite number >= 0"},
    {"ResumeAtNegativeFraction", kLine, "plan IN -o OUT --vmax 1 --amax 1 --resume-at -.5",
     "--resume-at: '-.5' is not a finite number >= 0"},
    {"VmaxNegative", kLine, "plan IN -o OUT --vmax -1 --amax 1",
     "--vmax: '-1' is not a finite number > 0"},
    // A list's last value may not be left out: "1,2," is not "1,2".
    {"VmaxTrailingComma", kLine, "plan IN -o OUT --vmax 1,2, --amax 1",
     "--vmax: '' is not a finite number > 0"},
    {"MaxJerkTrailingComma", kLine, "plan IN -o OUT --vmax 1 --amax 1 --max-jerk 5,",
     "--max-jerk: '' is not a finite number > 0"},
};

INSTANTIATE_TEST_SUITE_P(Table, OneLineErrors, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

// fk's and ik's numbers may be negative: "-0.5" and "-.5" are values, not options.
TEST(KinematicsArguments, NegativeNumbersAreValues) {
  auto r = run_cli("fk -0.5 -.5 0 0,0 -0");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4) << r.out;
  // fk's pose at q = 0, the 3x4 [R|p] row by row.
  r = run_cli("ik 0 0 1 595 0 -1 0 0 1 0 0 465");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(r.out.empty());
}

// "--" ends the options, as everywhere: what follows is values, the same as without it, and a
// value however it is spelt ("--json" there is not a number, not the flag).
TEST(KinematicsArguments, AfterTheEndOfOptionsEverythingIsAValue) {
  const auto plain = run_cli("fk -0.5 -.5 0 0,0 -0");
  ASSERT_EQ(plain.status, 0) << plain.err;
  for (const char* command : {"fk -- -0.5 -.5 0 0,0 -0", "fk -0.5 -.5 -- 0 0,0 -0"}) {
    const auto r = run_cli(command);
    EXPECT_EQ(r.status, 0) << command << ": " << r.err;
    EXPECT_EQ(r.out, plain.out) << command;
  }
  auto r = run_cli("fk --json -- -0.5,-.5,0,0,0,-0");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{\"q_rad\":[-0.5,-0.5,0.0,0.0,0.0,", 0), 0u) << r.out;
  const auto ik = run_cli("ik 0 0 1 595 0 -1 0 0 1 0 0 465");
  r = run_cli("ik -- 0 0 1 595 0 -1 0 0 1 0 0 465");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, ik.out);
  r = run_cli("fk -- --json 0 0 0 0 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "mrtsltp: error: fk: value 1 '--json' is not a finite number\n");
}

// What the user wrote reaches the terminal escaped and cut: no control character, one short line.
TEST(MessagesShowUserText, EscapedAndCutNeverRaw) {
  const std::string dir = temporary_directory("messages-raw");
  const std::string in = dir + "/in.csv", out = dir + "/out.csv";
  const std::string plan = "plan " + in + " -o " + out + " --vmax 1 --amax 1";
  write_file(in, "q1,q\x1b]0;title\x07\r\n0,0\n");
  auto r = run_cli(plan);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "mrtsltp: error: " + in +
                       ":1:4: 'q\\x1b]0;title\\x07': unknown column (expected q1..qN, and "
                       "optionally t or vf); is the header line missing?\n");
  write_file(in, "q1," + std::string(60'000, 'q') + "\n0,0\n");
  r = run_cli(plan);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("...' (60000 bytes): unknown column"), std::string::npos) << r.err;
  EXPECT_LE(r.err.size(), 301u);
  write_file(in, "q1\n0\n1\n");
  r = run_cli(plan + " --override $(printf '1:\\033[2J')");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "mrtsltp: error: --override: '\\x1b[2J' is not a finite number >= 0.001 and "
            "<= 100\n");
}

// A 200 MB line (a sparse file of zero bytes: no disk space, no line end) is refused at its line
// after reading just past the maximum line length, not after reading it all.
TEST(MessagesShowUserText, AHugeLineIsRefusedEarly) {
  const std::string dir = temporary_directory("messages-huge");
  const std::string in = dir + "/in.csv";
  write_file(in, "");
  std::filesystem::resize_file(in, 200'000'000);
  const auto r = run_cli("plan " + in + " -o " + dir + "/out.csv --vmax 1 --amax 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "mrtsltp: error: " + in +
                       ":1:65537: the line is longer than 65536 bytes, the longest a position CSV "
                       "may have\n");
}

}  // namespace
}  // namespace mrtsltp::app::testing
