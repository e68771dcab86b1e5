#include "options.hpp"

#include <CLI/CLI.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "commands.hpp"
#include "mrtsltp/io/message_text.hpp"

namespace mrtsltp::app {

namespace {

// Shortest text that reads back exactly.
std::string number_text(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

[[noreturn]] void refuse(const std::string& option, const std::string& text,
                         const std::string& expected) {
  throw UsageError(option + ": " + io::quoted(text) + " is not " + expected);
}

std::string with_range(const std::string& description, const std::string& range,
                       const std::string& default_text) {
  std::string out = description + " (" + range;
  if (!default_text.empty()) out += "; default " + default_text;
  return out + ")";
}

// The name an option's messages use: the last of its names, the long one ("-j,--jobs": "--jobs"),
// as CLI11's own messages say it.
std::string message_name(const std::string& names) { return names.substr(names.rfind(',') + 1); }

template <typename Integer>
CLI::Option* add_integer(CLI::App& cmd, const std::string& names, Integer& value,
                         IntegerRange range, const std::string& description) {
  return cmd
      .add_option_function<std::string>(
          names,
          [&value, name = message_name(names), range](const std::string& text) {
            value = static_cast<Integer>(parse_integer(name, text, range));
          },
          with_range(description, describe(range), std::to_string(value)))
      ->type_name("INT");
}

}  // namespace

double read_decimal(const std::string& text) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;
  double v = 0;
  const auto [end, error] = std::from_chars(first, last, v, std::chars_format::general);
  if (first == last || end != last) return std::numeric_limits<double>::quiet_NaN();
  if (error == std::errc::result_out_of_range) {
    // Too large is out of every range; too small (underflow) reads as the 0 it nearly is.
    // from_chars does not say which: strtod (the C locale's '.', as this program never sets one)
    // does.
    const double rounded = std::strtod(text.c_str(), nullptr);
    return std::isinf(rounded) ? rounded : std::copysign(0.0, rounded);
  }
  return error == std::errc() ? v : std::numeric_limits<double>::quiet_NaN();
}

std::string describe(const IntegerRange& range) {
  return "a whole number from " + std::to_string(range.min) + " to " + std::to_string(range.max);
}

std::string describe(const NumberRange& range) {
  std::string out =
      "a finite number " + std::string(range.min_excluded ? "> " : ">= ") + number_text(range.min);
  if (std::isfinite(range.max)) out += " and <= " + number_text(range.max);
  return out;
}

long long parse_integer(const std::string& option, const std::string& text, IntegerRange range) {
  const double v = read_decimal(text);
  // Every bound is far below 2^53, so a double holds each whole number in range exactly.
  if (!(v >= static_cast<double>(range.min) && v <= static_cast<double>(range.max)) ||
      v != std::floor(v)) {
    refuse(option, text, describe(range));
  }
  return static_cast<long long>(v);
}

double parse_number(const std::string& option, const std::string& text, NumberRange range) {
  const double v = read_decimal(text);
  const bool above_min = range.min_excluded ? v > range.min : v >= range.min;
  if (!std::isfinite(v) || !above_min || !(v <= range.max)) refuse(option, text, describe(range));
  return v;
}

CLI::Option* add_integer_option(CLI::App& cmd, const std::string& names, int& value,
                                IntegerRange range, const std::string& description) {
  return add_integer(cmd, names, value, range, description);
}

CLI::Option* add_integer_option(CLI::App& cmd, const std::string& names, long long& value,
                                IntegerRange range, const std::string& description) {
  return add_integer(cmd, names, value, range, description);
}

CLI::Option* add_integer_option(CLI::App& cmd, const std::string& names, std::size_t& value,
                                IntegerRange range, const std::string& description) {
  return add_integer(cmd, names, value, range, description);
}

CLI::Option* add_number_option(CLI::App& cmd, const std::string& names, double& value,
                               NumberRange range, const std::string& description) {
  return cmd
      .add_option_function<std::string>(
          names,
          [&value, name = message_name(names), range](const std::string& text) {
            value = parse_number(name, text, range);
          },
          with_range(description, describe(range), std::isfinite(value) ? number_text(value) : ""))
      ->type_name("NUM");
}

CLI::Option* add_number_list_option(CLI::App& cmd, const std::string& names,
                                    std::vector<double>& values, NumberRange range,
                                    const std::string& description) {
  return cmd
      .add_option_function<std::vector<std::string>>(
          names,
          [&values, name = message_name(names), range](const std::vector<std::string>& texts) {
            for (const std::string& text : texts) values.push_back(parse_number(name, text, range));
          },
          with_range(description, describe(range), ""))
      ->type_name("NUM")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
}

void refuse_options_as_values(CLI::App& app) {
  const CLI::Validator not_an_option(
      [](const std::string& value) -> std::string {
        const bool option_spelling = value.size() > 1 && value[0] == '-' &&
                                     !std::isdigit(static_cast<unsigned char>(value[1])) &&
                                     value[1] != '.';
        return option_spelling ? "expected a value, got the option " + io::quoted(value) : "";
      },
      "");
  // Named options that take values: not the positionals (CLI11 does not give them a token that
  // looks like an option) nor the flags.
  for (CLI::Option* option : app.get_options(
           [](CLI::Option* o) { return o->nonpositional() && o->get_items_expected_max() > 0; }))
    option->check(not_an_option);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    refuse_options_as_values(*sub);
}

void refuse_values_of_flags(CLI::App& app) {
  // A flag given alone reads as "true" (CLI11's spelling of it); anything else was written after
  // "=", which CLI11 would refuse as "Could not convert: --json = x".
  const CLI::Validator no_value(
      [](const std::string& value) -> std::string {
        return value == "true" ? "" : "takes no value (a flag), got " + io::quoted(value);
      },
      "");
  for (CLI::Option* option : app.get_options(
           [](CLI::Option* o) { return o->nonpositional() && o->get_items_expected_max() == 0; }))
    option->check(no_value);
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    refuse_values_of_flags(*sub);
}

}  // namespace mrtsltp::app
