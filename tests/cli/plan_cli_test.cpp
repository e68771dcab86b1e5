// `mrtsltp plan` as docs/cli.md specifies it: input formats, output format, --json, exit codes, and
// a clear file:line:column error for every kind of bad CSV, with no output file left behind.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "cli_run.hpp"

namespace mrtsltp::app::testing {
namespace {

struct Rows {
  std::vector<std::vector<double>> values;
  std::vector<std::string> header;
};

Rows parse_output(const std::string& csv) {
  Rows rows;
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) rows.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) v.push_back(std::stod(cell));
    rows.values.push_back(v);
  }
  return rows;
}

class PlanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temporary_directory(::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  std::string input(const std::string& content) {
    const std::string path = dir_ + "/in.csv";
    write_file(path, content);
    return path;
  }
  std::string output() const { return dir_ + "/out.csv"; }
  CliResult plan(const std::string& content, const std::string& options = "--vmax 2 --amax 20") {
    return run_cli("plan " + input(content) + " -o " + output() + " " + options);
  }
  std::string dir_;
};

TEST_F(PlanCli, WritesTheSampledTrajectoryFromFirstToLastAtRest) {
  const auto r = plan("q1,q2\n0,0\n1,0\n1,1\n", "--vmax 2,1 --amax 20,10 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const Rows rows = parse_output(read_file(output()));
  EXPECT_EQ(rows.header, (std::vector<std::string>{"t", "q1", "q2"}));
  ASSERT_GT(rows.values.size(), 100u);
  EXPECT_EQ(rows.values.front(), (std::vector<double>{0, 0, 0}));
  const auto& last = rows.values.back();
  EXPECT_EQ(std::vector<double>(last.begin() + 1, last.end()), (std::vector<double>{1, 1}));
  EXPECT_EQ(std::vector<double>(last.begin() + 1, last.end()),
            std::vector<double>(rows.values[rows.values.size() - 2].begin() + 1,
                                rows.values[rows.values.size() - 2].end()));
  for (std::size_t i = 0; i < rows.values.size(); ++i)
    EXPECT_NEAR(rows.values[i][0], i * 0.001, 1e-12);
  for (const char* key : {"\"duration_s\":", "\"segments\":2",
                          "\"samples\":", "\"plan_us_median\":", "\"plan_us_max\":"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
}

TEST_F(PlanCli, TimesGiveFeedsAndTheFeedSlowsTheMotion) {
  // t: feed = L / dt. One metre-like unit in 2 s is far below the axis limits: ~2 s plus ramps.
  const auto slow = plan("t,q1\n0,0\n2,1\n", "--vmax 5 --amax 50 --json");
  ASSERT_EQ(slow.status, 0) << slow.err;
  const auto fast = plan("q1\n0\n1\n", "--vmax 5 --amax 50 --json");
  ASSERT_EQ(fast.status, 0) << fast.err;
  auto duration = [](const std::string& json) {
    return std::stod(json.substr(json.find("\"duration_s\":") + 13));
  };
  EXPECT_NEAR(duration(slow.out), 2.0 + 0.5 / 50, 2e-3);
  EXPECT_NEAR(duration(fast.out), 1.0 / 5 + 5.0 / 50, 2e-3);
  const auto vf = plan("q1,vf\n0,0.5\n1,0\n", "--vmax 5 --amax 50 --json");
  ASSERT_EQ(vf.status, 0) << vf.err;
  EXPECT_NEAR(duration(vf.out), 2.0 + 0.5 / 50, 2e-3);
}

TEST_F(PlanCli, FilterTapsDelayAndSmoothButKeepTheEnd) {
  const auto r = plan("q1\n0\n1\n", "--vmax 2 --amax 20 --filter-taps 20");
  ASSERT_EQ(r.status, 0) << r.err;
  const Rows rows = parse_output(read_file(output()));
  EXPECT_EQ(rows.values.back()[1], 1.0);
  // The first planned step 0.5 A T^2 = 1e-5 enters the triangle kernel with weight 1 / m^2.
  EXPECT_NEAR(rows.values[1][1], 1e-5 / 400, 1e-15);
}

struct BadCsv {
  const char* name;
  const char* content;
  const char* options;
  const char* message;  // expected substring of the one-line error
};

class PlanCliBadInput : public PlanCli, public ::testing::WithParamInterface<BadCsv> {};

TEST_P(PlanCliBadInput, ExitsTwoWithFileLineAndFieldAndWritesNothing) {
  const BadCsv& bad = GetParam();
  const auto r = plan(bad.content, bad.options);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(bad.message), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
  EXPECT_FALSE(file_exists(output()));
}

const BadCsv kBadInputs[] = {
    {"NoHeader", "0,0\n1,1\n", "--vmax 1 --amax 1", "in.csv:1:1: 0: unknown column"},
    {"Empty", "", "--vmax 1 --amax 1", "the file is empty"},
    {"HeaderOnly", "q1,q2\n", "--vmax 1 --amax 1", "needs at least 2 distinct positions"},
    {"Ragged", "q1,q2\n0,0\n1\n", "--vmax 1 --amax 1",
     "in.csv:3:2: q2: missing: the row has 1 fields, the header has 2"},
    {"NotANumber", "q1,q2\n0,0\n1,abc\n", "--vmax 1 --amax 1",
     "in.csv:3:3: q2: 'abc' is not a number"},
    {"NaN", "q1,q2\n0,0\nnan,1\n", "--vmax 1 --amax 1", "in.csv:3:1: q1: value is not finite"},
    {"Infinite", "q1\n0\ninf\n", "--vmax 1 --amax 1", "in.csv:3:1: q1: value is not finite"},
    {"OneDistinctPoint", "q1,q2\n1,1\n1,1\n", "--vmax 1 --amax 1",
     "needs at least 2 distinct positions"},
    {"MissingAxis", "q1,q3\n0,0\n1,1\n", "--vmax 1 --amax 1", "q2: column is missing"},
    {"DuplicateColumn", "q1,q1\n0,0\n1,1\n", "--vmax 1 --amax 1", "q1: column appears twice"},
    {"TimesNotIncreasing", "t,q1\n0,0\n0,1\n", "--vmax 1 --amax 1",
     "in.csv:3:1: t: times must increase"},
    {"BothTimeAndFeed", "t,vf,q1\n0,1,0\n1,1,1\n", "--vmax 1 --amax 1",
     "either a t or a vf column"},
    {"ZeroFeed", "q1,vf\n0,0\n1,1\n", "--vmax 1 --amax 1",
     "in.csv:2:3: vf: feed velocity must be > 0"},
    {"ZeroLimit", "q1\n0\n1\n", "--vmax 0 --amax 1", "--vmax: '0' is not a finite number > 0"},
    {"WrongLimitCount", "q1,q2\n0,0\n1,1\n", "--vmax 1,2,3 --amax 1",
     "--vmax: give one value or one per axis (2)"},
    {"NaNLimit", "q1\n0\n1\n", "--vmax nan --amax 1", "--vmax: 'nan' is not a finite number > 0"},
    {"ZeroWindow", "q1\n0\n1\n", "--vmax 1 --amax 1 --lookahead 0",
     "--lookahead: expected auto or a whole number of segments from 1 to 1048576, got '0'"},
    {"UnknownBlend", "q1\n0\n1\n", "--vmax 1 --amax 1 --blend smooth",
     "--blend: expected geometric or paper, got 'smooth'"},
    {"ZeroPeriod", "q1\n0\n1\n", "--vmax 1 --amax 1 --period 0",
     "--period: '0' is not a finite number >= 1e-06 and <= 1"},
    {"TooManySamples", "q1\n0\n1000\n", "--vmax 1e-3 --amax 1 --max-samples 1000",
     "--max-samples: the trajectory needs more than 1000 samples"},
};

INSTANTIATE_TEST_SUITE_P(Table, PlanCliBadInput, ::testing::ValuesIn(kBadInputs),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(PlanCli, MissingFileAndMissingOptionsAreUsageErrors) {
  auto r = run_cli("plan " + dir_ + "/nope.csv -o " + output() + " --vmax 1 --amax 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope.csv: cannot open the file"), std::string::npos) << r.err;
  r = run_cli("plan " + input("q1\n0\n1\n") + " -o " + output());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--vmax"), std::string::npos) << r.err;
  r = run_cli("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("plan"), std::string::npos);
}

TEST_F(PlanCli, AByteOrderMarkAndWindowsLineEndsAreAccepted) {
  const auto r = plan("\xEF\xBB\xBFq1,q2\r\n0,0\r\n1,1\r\n", "--vmax 1 --amax 10");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(PlanCli, RepeatedPointsAreMergedNotRejected) {
  const auto r = plan("q1,q2\n0,0\n0,0\n1,0\n1,0\n1,0\n1,1\n1,1\n", "--vmax 1 --amax 10 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"segments\":2"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace mrtsltp::app::testing

namespace mrtsltp::app::testing {
namespace {

class PlanCommandsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = temporary_directory(::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_file(dir_ + "/in.csv", "q1,q2\n0,0\n2,0\n2,2\n");
  }
  CliResult plan(const std::string& options) {
    return run_cli("plan " + dir_ + "/in.csv -o " + dir_ + "/out.csv --vmax 1 --amax 10 --json " +
                   options);
  }
  std::string dir_;
};

TEST_F(PlanCommandsCli, OverrideStopAndResumeReportTheirResponse) {
  const auto r = plan("--override 0.5:0.1 --override 1.5:1 --stop-at 2.5 --resume-at 3");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"kind\":\"override\",\"time_s\":0.5,\"factor\":0.1,\"effect_s\":0.5,"
                          "\"first_change_s\":0.501",
                          "\"kind\":\"stop\"", "\"kind\":\"resume\"", "\"response_ms_max\":"}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  }
  const std::string csv = read_file(dir_ + "/out.csv");
  EXPECT_EQ(csv.substr(csv.size() - 5), ",2,2\n") << "ends at the last position after the resume";
}

TEST_F(PlanCommandsCli, AStopWithoutResumeEndsAtRestWhereItStopped) {
  const auto r = plan("--stop-at 1");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = read_file(dir_ + "/out.csv");
  const auto last = csv.rfind('\n', csv.size() - 2);
  const auto before = csv.rfind('\n', last - 1);
  const std::string a = csv.substr(before + 1, last - before - 1), b = csv.substr(last + 1);
  EXPECT_EQ(a.substr(a.find(',')), b.substr(b.find(','), b.size() - b.find(',') - 1))
      << "two rows at rest";
  EXPECT_EQ(csv.find(",2,2\n"), std::string::npos) << "stopped before the end";
}

TEST_F(PlanCommandsCli, AStopBeforeTheFirstSampleHoldsTheFirstPosition) {
  for (const char* at : {"0", "0.0005"}) {
    const auto r = plan(std::string("--stop-at ") + at);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string csv = read_file(dir_ + "/out.csv");
    EXPECT_EQ(csv, "t,q1,q2\n0,0,0\n0.001,0,0\n") << "stop at " << at;
  }
}

TEST_F(PlanCommandsCli, BadCommandsAreUsageErrors) {
  for (const char* bad : {"--override 1", "--override x:1", "--override 1:0", "--override 1:nan",
                          "--resume-at 1", "--stop-at -1"}) {
    const auto r = plan(bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--"), std::string::npos) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace mrtsltp::app::testing

namespace mrtsltp::app::testing {
namespace {

TEST(PlanJerkCli, MaxJerkChoosesTheFilterTaps) {
  const std::string dir = temporary_directory("jerk");
  write_file(dir + "/in.csv", "q1,q2\n0,0\n1,0.5\n");
  // m = ceil(2 * 20 / (4000 * 0.001)) = 10.
  auto r = run_cli("plan " + dir + "/in.csv -o " + dir +
                   "/out.csv --vmax 2 --amax 20 --max-jerk 4000 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"filter_taps\":10"), std::string::npos) << r.out;
  r = run_cli("plan " + dir + "/in.csv -o " + dir +
              "/out.csv --vmax 2 --amax 20 --max-jerk 4000 --filter-taps 3");
  EXPECT_EQ(r.status, 2);
  r = run_cli("plan " + dir + "/in.csv -o " + dir + "/out.csv --vmax 2 --amax 20 --max-jerk 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--max-jerk"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mrtsltp::app::testing
