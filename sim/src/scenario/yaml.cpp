#include "yaml.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string_view>

#include "mrtsltp/io/suggestion.hpp"
#include "utf8.hpp"

namespace mrtsltp::sim::scenario_detail {
namespace {

// Control and non-ASCII bytes as \xNN, so that garbage in a file cannot break a message's line.
std::string printable(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte >= 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

// A file name for a message: control bytes and bytes that are not UTF-8 as \xNN, the rest (UTF-8
// names included) as it is, so that the name stays recognisable and the message one line.
std::string printable_file(const std::string& name) {
  std::string out;
  std::string_view rest(name);
  while (!rest.empty()) {
    const std::size_t valid = valid_utf8_prefix(rest);
    for (std::size_t i = 0; i <= valid && i < rest.size(); ++i) {
      const auto byte = static_cast<unsigned char>(rest[i]);
      if (i == valid || byte < 0x20 || byte == 0x7f) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
        out += escaped;
      } else {
        out += rest[i];
      }
    }
    rest.remove_prefix(std::min(rest.size(), valid + 1));
  }
  return out;
}

// YAML streams are Unicode text, and of the C0 controls only tab, line feed and carriage return
// may appear (YAML 1.2, 5.1); yaml-cpp passes anything through. Everything the file says reaches
// summary.json and the report, so the first offending byte is refused where it is.
void require_text(const std::string& file, const std::string& text) {
  const std::size_t valid = valid_utf8_prefix(text);
  std::size_t bad = valid;
  for (std::size_t i = 0; i < valid; ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if ((byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') || byte == 0x7f) {
      bad = i;
      break;
    }
  }
  if (bad == text.size()) return;
  char what[96];
  std::snprintf(what, sizeof what,
                bad == valid ? "byte 0x%02x is not UTF-8: a scenario file is UTF-8 text"
                             : "control character 0x%02x is not allowed in YAML text",
                static_cast<unsigned char>(text[bad]));
  const TextPosition at = position_of(text, bad);
  fail(file, at.line, at.column, "", what);
}

// The first of the sweep's keys that is `field` or passes through it (`field` a prefix of its
// parts), if any.
const SweptKey* swept_key(const SweptKeys* swept, const std::string& field) {
  if (!swept) return nullptr;
  for (const SweptKey& s : *swept) {
    if (s.key == field || s.key.compare(0, field.size() + 1, field + ".") == 0) return &s;
  }
  return nullptr;
}

std::string join_field(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

}  // namespace

std::string choice_hint(const std::string& word, const std::vector<std::string>& known) {
  if (std::string suggestion = io::did_you_mean(word, known); !suggestion.empty())
    return suggestion;
  std::string hint = "; expected one of:";
  for (const std::string& k : known) hint += " " + k;
  return hint;
}

std::string where(const std::string& file, int line, int column, const std::string& field) {
  std::string message = printable_file(file);
  if (line > 0) message += ":" + std::to_string(line);
  if (line > 0 && column > 0) message += ":" + std::to_string(column);
  // A field path is built of the file's keys, which may be anything; keep the message readable.
  constexpr std::size_t kMaxField = 120;
  if (!field.empty())
    message +=
        ": " + printable(field.size() > kMaxField ? field.substr(0, kMaxField) + "..." : field);
  return message;
}

void fail(const std::string& file, int line, int column, const std::string& field,
          const std::string& what) {
  throw ScenarioError(where(file, line, column, field) + ": " + printable(what));
}

std::string quoted(const std::string& text) {
  constexpr std::size_t kMax = 40;
  return "'" + printable(text.size() > kMax ? text.substr(0, kMax) + "..." : text) + "'";
}

std::string number_text(double value) {
  std::ostringstream os;
  os << value;
  return os.str();
}

Value::Value(const std::string* file, YAML::Node node, std::string field, int line, int column,
             const SweptKeys* swept)
    : file_(file),
      swept_(swept),
      node_(std::move(node)),
      field_(std::move(field)),
      line_(line),
      column_(column) {}

void Value::fail(const std::string& what) const { fail_about(field_, what); }

void Value::fail_about(const std::string& field, const std::string& what) const {
  if (placed_by_) {
    scenario_detail::fail(*file_, placed_by_->line, placed_by_->column, "sweep." + placed_by_->key,
                          field + ": " + what);
  }
  scenario_detail::fail(*file_, line_, column_, field, what);
}

std::string Value::describe() const {
  if (node_.IsMap()) return "a map";
  if (node_.IsSequence()) return "a list";
  if (node_.IsScalar()) return quoted(node_.Scalar());
  return "nothing";
}

// The scalar's text when it may be a number: plain (unquoted, untagged) scalars only, since YAML
// reads "1.5" and !!str 1.5 as text.
std::string Value::scalar_for_number(const char* expected) const {
  if (!node_.IsScalar()) fail(std::string("expected ") + expected + ", got " + describe());
  if (node_.Tag() == "!")
    fail(std::string("expected ") + expected + ", got the quoted text " + quoted(node_.Scalar()));
  if (node_.Tag() != "?")
    fail(std::string("expected ") + expected + ", got a value tagged " + quoted(node_.Tag()));
  return node_.Scalar();
}

double Value::number() const {
  const std::string text = scalar_for_number("a number");
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (lower == ".inf" || lower == "+.inf" || lower == "-.inf" || lower == ".nan") {
    fail("must be a finite number, got " + quoted(text));
  }
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  double value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range)
    fail(quoted(text) + " is out of the range of a double");
  if (text.empty() || error != std::errc() || end != last)
    fail("expected a number, got " + quoted(text));
  if (!std::isfinite(value)) fail("must be a finite number, got " + quoted(text));
  return value;
}

double Value::positive() const {
  const double value = number();
  if (!(value > 0)) fail("must be > 0, got " + node_.Scalar());
  return value;
}

double Value::non_negative() const {
  const double value = number();
  if (value < 0) fail("must be >= 0, got " + node_.Scalar());
  return value;
}

long long Value::integer(long long min, long long max) const {
  const std::string text = scalar_for_number("a whole number");
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  long long value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range)
    fail("must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
         quoted(text));
  if (text.empty() || error != std::errc() || end != last)
    fail("expected a whole number, got " + quoted(text));
  if (value < min || value > max) {
    fail("must be between " + std::to_string(min) + " and " + std::to_string(max) + ", got " +
         text);
  }
  return value;
}

std::uint64_t Value::unsigned_integer(std::uint64_t max) const {
  const std::string text = scalar_for_number("a whole number");
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  if (first != last && *first == '-') {
    long long negative = 0;
    const auto [end, error] = std::from_chars(first, last, negative);
    if (error == std::errc() && end == last && negative != 0) fail("must be >= 0, got " + text);
    if (error == std::errc() && end == last) return 0;  // "-0"
    fail("expected a whole number, got " + quoted(text));
  }
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range)
    fail("must be at most " + std::to_string(max) + ", got " + quoted(text));
  if (text.empty() || error != std::errc() || end != last)
    fail("expected a whole number, got " + quoted(text));
  if (value > max) fail("must be at most " + std::to_string(max) + ", got " + text);
  return value;
}

bool Value::flag() const {
  const std::string text = scalar_for_number("true or false");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  fail("expected true or false, got " + quoted(text));
}

std::string Value::text() const {
  if (!node_.IsScalar()) fail("expected text, got " + describe());
  return node_.Scalar();
}

std::string Value::choice(const std::vector<std::string>& known) const {
  const std::string value = text();
  if (std::find(known.begin(), known.end(), value) == known.end()) {
    fail("unknown value " + quoted(value) + choice_hint(value, known));
  }
  return value;
}

std::vector<Value> Value::list() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe());
  std::vector<Value> elements;
  elements.reserve(node_.size());
  for (const YAML::Node& element : node_) {
    const YAML::Mark mark = element.Mark();
    elements.emplace_back(file_, element, field_ + "[" + std::to_string(elements.size()) + "]",
                          mark.line + 1, mark.column + 1, swept_);
  }
  return elements;
}

std::vector<Value> Value::list(std::size_t n) const {
  if (!node_.IsSequence())
    fail("expected a list of " + std::to_string(n) + " values, got " + describe());
  if (node_.size() != n) {
    fail("expected a list of " + std::to_string(n) + " values, got " +
         std::to_string(node_.size()));
  }
  return list();
}

std::vector<double> Value::numbers(std::size_t n) const {
  std::vector<double> values;
  for (const Value& element : list(n)) values.push_back(element.number());
  return values;
}

Map Value::map(std::initializer_list<const char*> known) const {
  if (!node_.IsMap()) fail("expected a map of keys, got " + describe());
  Map result(*this);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Mark key_mark = it->first.Mark();
    const int line = key_mark.line + 1, column = key_mark.column + 1;
    if (!it->first.IsScalar())
      scenario_detail::fail(
          *file_, line, column, field_,
          "a key must be plain text, got " + Value(file_, it->first, "", 0, 0).describe());
    const std::string key = it->first.Scalar();
    const std::string field = join_field(field_, key);
    for (const Map::Entry& earlier : result.entries_) {
      if (earlier.key == key) {
        scenario_detail::fail(
            *file_, line, column, field,
            "duplicate key (first at line " + std::to_string(earlier.value.line()) + ")");
      }
    }
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      const std::string hint =
          choice_hint(key, std::vector<std::string>(known.begin(), known.end()));
      // A key without a position is one the sweep put there: report it at the sweep's key that
      // names it (the whole dotted key, or one that passes through this unknown map key).
      if (const SweptKey* s = key_mark.is_null() ? swept_key(swept_, field) : nullptr) {
        scenario_detail::fail(
            *file_, s->line, s->column, "sweep." + s->key,
            (s->key == field ? "unknown key" : "unknown key " + quoted(key)) + hint);
      }
      scenario_detail::fail(*file_, line, column, field, "unknown key" + hint);
    }
    // A key with no value ("key:") is a null node whose mark is the next token's; point at the key.
    const YAML::Mark value_mark = it->second.IsNull() ? key_mark : it->second.Mark();
    Value value(file_, it->second, field, value_mark.line + 1, value_mark.column + 1, swept_);
    // A map the sweep put there (for `planner.lookahead.x`, the map at `lookahead`) has no
    // position: its errors are the sweep key's.
    if (value_mark.is_null()) value.placed_by_ = swept_key(swept_, field);
    result.entries_.push_back({key, value});
  }
  return result;
}

bool Map::has(const std::string& key) const {
  return std::any_of(entries_.begin(), entries_.end(),
                     [&](const Entry& e) { return e.key == key; });
}

std::optional<Value> Map::get(const std::string& key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) return e.value;
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, Value>> Map::present(
    const std::vector<std::string>& keys) const {
  std::vector<std::pair<std::string, Value>> found;
  for (const Entry& e : entries_) {
    if (std::find(keys.begin(), keys.end(), e.key) != keys.end())
      found.emplace_back(e.key, e.value);
  }
  return found;
}

Value Map::require(const std::string& key) const {
  if (auto value = get(key)) return *value;
  fail_absent(key, "required key is missing");
}

void Map::fail_absent(const std::string& key, const std::string& what) const {
  self_.fail_about(field_of(key), what);
}

std::string Map::field_of(const std::string& key) const { return join_field(self_.field(), key); }

namespace {

// Where each document starts. yaml-cpp 0.7's LoadAll never returns on a stray token at the start
// of a document (a lone ","): the parser reports an empty document there without consuming it,
// again and again, and LoadAll keeps them all until memory runs out (jbeder/yaml-cpp#1040, fixed
// after 0.7 by #1319). Counting at most two documents, and seeing the second start where the first
// did, detects it without building anything.
class DocumentStarts : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// yaml-cpp reports a tab in indentation as a misplaced token, often on the line after it.
std::string tab_hint(const std::string& text, int error_line) {
  std::istringstream lines(text);
  std::string line;
  for (int n = 0; std::getline(lines, line) && n <= error_line; ++n) {
    const std::size_t indent_end = line.find_first_not_of(" \t");
    if (n + 1 >= error_line && line.substr(0, indent_end).find('\t') != std::string::npos) {
      return " (a tab indents line " + std::to_string(n + 1) + "; YAML indents with spaces only)";
    }
  }
  return "";
}

}  // namespace

YAML::Node parse_document(const std::string& file, const std::string& text) {
  require_text(file, text);
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentStarts documents;
    for (int parsed = 0; parsed < 2 && parser.HandleNextDocument(documents); ++parsed) {
    }
    if (documents.starts.empty())
      fail(file, 0, 0, "", "the file is empty: expected a scenario (a map of keys)");
    if (documents.starts.size() > 1) {
      const YAML::Mark second = documents.starts[1];
      if (second.pos == documents.starts[0].pos) {
        const std::string token =
            second.pos >= 0 && static_cast<std::size_t>(second.pos) < text.size()
                ? text.substr(static_cast<std::size_t>(second.pos), 1)
                : "";
        fail(file, second.line + 1, second.column + 1, "",
             "YAML syntax error: unexpected " + quoted(token));
      }
      fail(file, second.line + 1, second.column + 1, "",
           "the file holds more than one YAML document; a scenario is one");
    }
    const YAML::Node document = YAML::Load(text);
    if (document.IsNull())
      fail(file, 0, 0, "", "the file is empty: expected a scenario (a map of keys)");
    return document;
  } catch (const YAML::DeepRecursion& e) {
    fail(file, e.mark.line + 1, e.mark.column + 1, "",
         "YAML nesting deeper than " + std::to_string(e.depth() - 1) + " levels");
  } catch (const YAML::ParserException& e) {
    fail(file, e.mark.line + 1, e.mark.column + 1, "",
         "YAML syntax error: " + e.msg + tab_hint(text, e.mark.line));
  } catch (const YAML::Exception& e) {
    fail(file, e.mark.line + 1, e.mark.column + 1, "", std::string("YAML error: ") + e.what());
  }
}

Value root_value(const std::string* file, const YAML::Node& root, const SweptKeys* swept) {
  const YAML::Mark mark = root.Mark();
  return Value(file, root, "", mark.line + 1, mark.column + 1, swept);
}

}  // namespace mrtsltp::sim::scenario_detail
