// The position CSV read row by row (io::PositionReader, io::PositionStream), as `plan` streams it:
// the same positions, feeds and lines as the whole table, and the same errors.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <sstream>

#include "mrtsltp/io/position_table.hpp"

namespace mrtsltp::io {
namespace {

// A random CSV with a t or vf column (or neither), repeated points, comments and blank lines.
std::string random_csv(std::mt19937_64& rng, int rows, int kind) {
  std::uniform_real_distribution<double> u(0, 1);
  std::ostringstream csv;
  csv << "q2," << (kind == 1 ? "t," : kind == 2 ? "vf," : "") << "q1\n";
  double t = u(rng), q1 = 0, q2 = 0;
  for (int i = 0; i < rows; ++i) {
    if (u(rng) < 0.1) csv << "# a comment\n\n";
    if (u(rng) > 0.15) q1 += u(rng) - 0.5, q2 += u(rng) - 0.5;  // else a repeated point
    t += 0.01 + u(rng);
    csv << q2 << ",";
    if (kind == 1) csv << t << ",";
    if (kind == 2) csv << 0.1 + u(rng) << ",";
    csv << q1 << "\n";
  }
  return csv.str();
}

TEST(PositionStream, HandsOutWhatTheWholeTableHolds) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    const std::string text = random_csv(rng, 2 + static_cast<int>(seed % 40), seed % 3);
    std::istringstream whole_in(text), stream_in(text);
    PositionTable table;
    try {
      table = read_position_table(whole_in, "in.csv");
    } catch (const PositionTableError&) {
      continue;  // all points repeated: the stream must fail the same way, checked below
    }
    PositionReader reader(stream_in, "in.csv");
    PositionStream stream(reader);
    ASSERT_EQ(reader.axes(), table.axes);
    EXPECT_EQ(stream.start(), table.waypoints.positions[0]);
    EXPECT_EQ(stream.line(), table.lines[0]);
    std::size_t i = 1;
    double feed = 0;
    while (!stream.exhausted()) {
      const Eigen::VectorXd* q = stream.next(feed);
      ASSERT_NE(q, nullptr);
      ASSERT_LT(i, table.waypoints.positions.size());
      EXPECT_EQ(*q, table.waypoints.positions[i]) << "seed " << seed << " row " << i;
      EXPECT_EQ(feed, planner::feed_of_segment_ending_at(table.waypoints, i)) << "seed " << seed;
      EXPECT_EQ(stream.line(), table.lines[i]);
      ++i;
    }
    EXPECT_EQ(i, table.waypoints.positions.size());
    EXPECT_EQ(stream.rows(), static_cast<std::int64_t>(i));
  }
}

TEST(PositionStream, ErrorsAreTheTablesWithTheirLines) {
  for (const char* text : {"", "q1\n", "q1\n0\n", "q1\n0\n0\n", "q1,vf\n0,0\n1,1\n",
                           "q1,t\n0,1\n1,1\n", "q1\n0\n1\nx\n", "q1,q2\n0,0\n1\n"}) {
    std::string whole_error, stream_error;
    try {
      std::istringstream in(text);
      read_position_table(in, "in.csv");
    } catch (const PositionTableError& e) {
      whole_error = e.what();
    }
    try {
      std::istringstream in(text);
      PositionReader reader(in, "in.csv");
      PositionStream stream(reader);
      double feed = 0;
      while (!stream.exhausted()) stream.next(feed);
    } catch (const PositionTableError& e) {
      stream_error = e.what();
    }
    EXPECT_FALSE(whole_error.empty()) << text;
    EXPECT_EQ(stream_error, whole_error) << text;
  }
}

// Found by the position CSV fuzzer (tests/fuzz): times at both ends of the double range, whose
// difference overflows, gave the feed NaN (an infinite length over an infinite duration) or 0 (a
// finite one), which the planner refused as "feed velocity must be > 0, got -nan". Every feed
// of a segment of positive length is now > 0 and not NaN, the stream's equal to the table's.
TEST(PositionStream, FeedsFromExtremeTimesArePositive) {
  for (const char* text : {"t,q1\n-1e308,-1e308\n1e308,1e308\n", "t,q1\n-1e308,0\n1e308,1\n",
                           "t,q1\n0,0\n1.7e308,1e-9\n", "t,q1\n-1.7e308,0\n1.7e308,1e300\n"}) {
    std::istringstream whole_in(text), stream_in(text);
    const PositionTable table = read_position_table(whole_in, "in.csv");
    const double expected = planner::feed_of_segment_ending_at(table.waypoints, 1);
    EXPECT_GT(expected, 0) << text;
    PositionReader reader(stream_in, "in.csv");
    PositionStream stream(reader);
    double feed = 0;
    ASSERT_NE(stream.next(feed), nullptr);
    EXPECT_EQ(feed, expected) << text;
  }
  // The exact values where they are representable: 1 / 2e308 at half scale, 2e308 / 2e308.
  EXPECT_DOUBLE_EQ(planner::feed_from_times(1, -1e308, 1e308), 0.5e-308);
  EXPECT_DOUBLE_EQ(planner::feed_from_times(2e300, -1e300, 1e300), 1);
  EXPECT_EQ(planner::feed_from_times(1e-300, 0, 1e300), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(planner::feed_from_times(0, 0, 1), std::numeric_limits<double>::infinity());
  EXPECT_EQ(planner::feed_from_times(3, 1, 2), 3);  // the ordinary case, unchanged
}

}  // namespace
}  // namespace mrtsltp::io
