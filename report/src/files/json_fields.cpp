#include "json_fields.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace mrtsltp::report::detail {

using nlohmann::json;

std::string json_type_name(const json& v) {
  if (v.is_null()) {
    return "null";
  }
  if (v.is_boolean()) {
    return "a boolean";
  }
  if (v.is_number()) {
    return "a number";
  }
  if (v.is_string()) {
    return "a string";
  }
  return v.is_array() ? "an array" : "an object";
}

json parse_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    fail_at(path, 0, 0, "", "cannot open the file (is this a run directory?)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  try {
    return json::parse(s);
  } catch (const json::parse_error& e) {
    // e.byte counts from 1 and points at the last character read, where the error was found.
    const std::size_t at = std::min<std::size_t>(e.byte == 0 ? 0 : e.byte - 1, s.size());
    const auto error_at = s.begin() + static_cast<std::ptrdiff_t>(at);
    const int line = 1 + static_cast<int>(std::count(s.begin(), error_at, '\n'));
    const std::size_t newline = at == 0 ? std::string::npos : s.rfind('\n', at - 1);
    const int column = static_cast<int>(at - (newline == std::string::npos ? 0 : newline + 1)) + 1;
    // nlohmann's message: "[json.exception.parse_error.101] parse error at line L, column C: why"
    std::string why = e.what();
    const std::size_t colon = why.find(": ", why.find("column"));
    why = colon == std::string::npos ? why : why.substr(colon + 2);
    fail_at(path, line, column, "", "not valid JSON: " + why);
  }
}

}  // namespace mrtsltp::report::detail
