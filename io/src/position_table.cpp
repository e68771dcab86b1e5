#include "mrtsltp/io/position_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <string_view>

#include "mrtsltp/io/message_text.hpp"
#include "mrtsltp/planner/limits.hpp"
#include "mrtsltp/planner/realtime.hpp"

namespace mrtsltp::io {

namespace {

constexpr int kTime = -1, kFeed = -2;  // column roles besides the axes (0-based)

struct Field {
  std::string_view text;
  int column;  // 1-based character column of the field's first character
};

std::string_view trim_end(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return trim_end(s);
}

std::vector<Field> split(std::string_view line) {
  std::vector<Field> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    const std::string_view raw =
        line.substr(begin, comma == std::string_view::npos ? line.npos : comma - begin);
    const std::size_t lead = std::min(raw.size(), raw.find_first_not_of(" \t"));
    fields.push_back({trim(raw), static_cast<int>(begin + lead) + 1});
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return fields;
}

// The next line of the input, without its '\n', into `text`; false at the end of the input. A
// line longer than kMaxLineBytes is read only up to one byte past the limit, so that a huge line
// (a stray binary, a file without line ends) costs neither its size in memory nor the time to
// read it all.
bool read_line(std::streambuf& input, std::string& text) {
  text.clear();
  for (int c = input.sbumpc(); c != std::char_traits<char>::eof(); c = input.sbumpc()) {
    if (c == '\n') return true;
    text.push_back(static_cast<char>(c));
    if (text.size() > kMaxLineBytes) return true;
  }
  return !text.empty();
}

// A header name as the FIELD of a message: as it is when it is short and printable, else quoted,
// escaped and cut (io/message_text.hpp).
std::string shown_field(std::string_view name) {
  const std::string plain = escaped(name);
  return plain == name && name.size() <= kMaxShownText ? plain : io::quoted(name);
}

class Reader {
 public:
  Reader(const std::string& name, const PositionTableRules& rules) : name_(name), rules_(rules) {}

  [[noreturn]] void fail(int line, int column, const std::string& field,
                         const std::string& what) const {
    std::ostringstream m;
    m << name_;
    if (line > 0) m << ":" << line;
    if (line > 0 && column > 0) m << ":" << column;
    m << ": ";
    if (!field.empty()) m << field << ": ";
    m << what;
    throw PositionTableError(m.str());
  }

  void header(int line, const std::vector<Field>& fields) {
    int highest = 0;
    for (const Field& f : fields) {
      const std::string name = shown_field(f.text);
      int role = 0;
      if (f.text == "t") {
        role = kTime;
      } else if (f.text == "vf") {
        if (!rules_.feeds_allowed)
          fail(line, f.column, name, "feeds are not accepted here, only times (a t column)");
        role = kFeed;
      } else if (name.size() >= 2 && name.size() <= 4 && name[0] == 'q' && name[1] != '0' &&
                 name.find_first_not_of("0123456789", 1) == std::string::npos) {
        role = std::stoi(name.substr(1)) - 1;
        if (rules_.axes > 0 && role >= rules_.axes) {
          fail(line, f.column, name,
               "the robot has " + std::to_string(rules_.axes) + " axes (q1..q" +
                   std::to_string(rules_.axes) + ")");
        }
        if (role >= planner::kMaxAxes)
          fail(line, f.column, name,
               "at most " + std::to_string(planner::kMaxAxes) + " axes are supported");
        highest = std::max(highest, role + 1);
      } else {
        fail(line, f.column, name,
             "unknown column (expected q1..qN, and optionally t" +
                 std::string(rules_.feeds_allowed ? " or vf" : "") +
                 "); is the header line missing?");
      }
      if (std::find(roles_.begin(), roles_.end(), role) != roles_.end())
        fail(line, f.column, name, "column appears twice");
      roles_.push_back(role);
      names_.push_back(name);
    }
    axes_ = rules_.axes > 0 ? rules_.axes : highest;
    if (axes_ == 0) fail(line, 1, "", "the header names no position column q1..qN");
    for (int j = 0; j < axes_; ++j) {
      if (std::find(roles_.begin(), roles_.end(), j) == roles_.end()) {
        fail(line, 1, "q" + std::to_string(j + 1),
             "column is missing (the header has q1..q" + std::to_string(axes_) + ")");
      }
    }
    const bool times = std::find(roles_.begin(), roles_.end(), kTime) != roles_.end();
    const bool feeds = std::find(roles_.begin(), roles_.end(), kFeed) != roles_.end();
    if (times && feeds) fail(line, 1, "", "give either a t or a vf column, not both");
  }

  // `end_column`: the column just after the line's last character, where a missing field would be.
  void row(int line, const std::vector<Field>& fields, int end_column, PositionRow& out) {
    if (fields.size() < roles_.size()) {
      fail(line, end_column, names_[fields.size()],
           "missing: the row has " + std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(roles_.size()));
    }
    if (fields.size() > roles_.size()) {
      fail(line, fields[roles_.size()].column, "",
           "the row has " + std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(roles_.size()));
    }
    if (rows_ == rules_.max_rows)
      fail(line, 1, "", "more than " + std::to_string(rules_.max_rows) + " rows");
    // The previous row's feed is used now that a segment starts on it (the last one's is not).
    if (pending_feed_ && !(pending_feed_->value > 0)) {
      fail(pending_feed_->line, pending_feed_->column, "vf",
           "feed velocity must be > 0, got " + io::quoted(pending_feed_->text));
    }
    pending_feed_.reset();
    Eigen::VectorXd& q = out.position;
    q.resize(axes_);
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const double value = number(line, fields[c], names_[c]);
      if (roles_[c] >= 0) {
        q[roles_[c]] = value;
        if (rules_.check_position) {
          const std::string problem = rules_.check_position(roles_[c], value);
          if (!problem.empty()) fail(line, fields[c].column, names_[c], problem);
        }
      } else if (roles_[c] == kTime) {
        if (rows_ > 0 && !(value > last_time_))
          fail(line, fields[c].column, "t", "times must increase strictly");
        last_time_ = out.time = value;
      } else {
        out.feed = value;
        pending_feed_ = PendingFeed{value, line, fields[c].column, std::string(fields[c].text)};
      }
    }
    out.line = line;
    if (rows_ == 0) {
      first_position_ = q;
    } else if (!distinct_) {
      distinct_ = !planner::is_repeated_point(q, first_position_);
    }
    ++rows_;
  }

  // The checks only the end of the text can make.
  void finish(int last_line) const {
    if (roles_.empty())
      fail(last_line, 0, "", "the file is empty: expected a header line q1,...,qN");
    if (!distinct_) {
      fail(0, 0, "",
           "needs at least 2 distinct positions, found " +
               std::string(rows_ == 0 ? "no data rows" : "only one"));
    }
  }

  bool has_header() const { return !roles_.empty(); }
  int axes() const { return axes_; }
  bool has_role(int role) const {
    return std::find(roles_.begin(), roles_.end(), role) != roles_.end();
  }

 private:
  double number(int line, const Field& f, const std::string& field) const {
    double value = 0;
    const char* first = f.text.data();
    const char* last = first + f.text.size();
    if (!f.text.empty() && *first == '+') ++first;
    const auto [end, error] = std::from_chars(first, last, value);
    if (error == std::errc::result_out_of_range && end == last)
      fail(line, f.column, field, io::quoted(f.text) + " is out of the range of a double");
    if (f.text.empty() || error != std::errc() || end != last)
      fail(line, f.column, field, io::quoted(f.text) + " is not a number");
    if (!std::isfinite(value)) fail(line, f.column, field, "value is not finite");
    return value;
  }

  // A feed, checked once the next row shows that a segment starts on its row.
  struct PendingFeed {
    double value;
    int line, column;
    std::string text;
  };

  const std::string& name_;
  const PositionTableRules& rules_;
  std::vector<int> roles_;
  std::vector<std::string> names_;  // as shown in messages
  std::optional<PendingFeed> pending_feed_;
  int axes_ = 0;
  std::size_t rows_ = 0;
  double last_time_ = 0;
  Eigen::VectorXd first_position_;
  bool distinct_ = false;  // a row differs from the first
};

}  // namespace

class PositionReader::Impl {
 public:
  Impl(std::istream& in, std::string name, PositionTableRules rules)
      : in_(in), name_(std::move(name)), rules_(std::move(rules)), reader_(name_, rules_) {}

  // The next header or data line's fields into `fields`; false at the end of the text.
  bool next_fields(std::vector<Field>& fields, int& end_column) {
    while (read_line(*in_.rdbuf(), text_)) {
      ++line_;
      if (text_.size() > kMaxLineBytes) {
        reader_.fail(line_, static_cast<int>(kMaxLineBytes) + 1, "",
                     "the line is longer than " + std::to_string(kMaxLineBytes) +
                         " bytes, the longest a position CSV may have");
      }
      if (line_ == 1 && text_.rfind("\xEF\xBB\xBF", 0) == 0)
        text_.erase(0, 3);  // a UTF-8 byte order mark
      const std::string_view trimmed = trim(text_);
      if (trimmed.empty() || trimmed.front() == '#') continue;
      fields = split(text_);
      end_column = static_cast<int>(trim_end(text_).size()) + 1;
      return true;
    }
    return false;
  }

  std::istream& in_;
  std::string name_;
  PositionTableRules rules_;
  Reader reader_;
  std::string text_;
  int line_ = 0;
};

PositionReader::PositionReader(std::istream& in, std::string name, PositionTableRules rules)
    : impl_(std::make_unique<Impl>(in, std::move(name), std::move(rules))) {
  std::vector<Field> fields;
  int end_column = 0;
  if (!impl_->next_fields(fields, end_column)) impl_->reader_.finish(impl_->line_);  // empty
  impl_->reader_.header(impl_->line_, fields);
}

PositionReader::~PositionReader() = default;

int PositionReader::axes() const { return impl_->reader_.axes(); }
bool PositionReader::has_times() const { return impl_->reader_.has_role(kTime); }
bool PositionReader::has_feeds() const { return impl_->reader_.has_role(kFeed); }

bool PositionReader::next(PositionRow& row) {
  std::vector<Field> fields;
  int end_column = 0;
  if (!impl_->next_fields(fields, end_column)) {
    impl_->reader_.finish(impl_->line_);
    return false;
  }
  impl_->reader_.row(impl_->line_, fields, end_column, row);
  return true;
}

PositionStream::PositionStream(PositionReader& reader) : reader_(reader) {
  if (!reader_.next(current_)) return;  // unreachable: the end's check throws without rows
  rows_ = 1;
}

bool PositionStream::exhausted() {
  if (!has_ahead_ && !at_end_) {
    has_ahead_ = reader_.next(ahead_);
    at_end_ = !has_ahead_;
    if (has_ahead_) ++rows_;
  }
  return at_end_;
}

const Eigen::VectorXd* PositionStream::next(double& feed) {
  if (exhausted()) return nullptr;
  std::swap(previous_, current_);
  std::swap(current_, ahead_);
  has_ahead_ = false;
  // As planner::feed_of_segment_ending_at: from the times, from the previous row's vf, or none; a
  // repeated point (merged by the planner) has none.
  feed = std::numeric_limits<double>::infinity();
  if (reader_.has_times()) {
    feed = planner::feed_from_times((current_.position - previous_.position).norm(), previous_.time,
                                    current_.time);
  } else if (reader_.has_feeds()) {
    feed = previous_.feed;
  }
  return &current_.position;
}

PositionTable read_position_table(std::istream& in, const std::string& name,
                                  const PositionTableRules& rules) {
  PositionReader reader(in, name, rules);
  PositionTable table;
  table.axes = reader.axes();
  PositionRow row;
  while (reader.next(row)) {
    table.waypoints.positions.push_back(row.position);
    if (reader.has_times()) table.waypoints.times.push_back(row.time);
    if (reader.has_feeds()) table.waypoints.feeds.push_back(row.feed);
    table.lines.push_back(row.line);
  }
  return table;
}

}  // namespace mrtsltp::io
