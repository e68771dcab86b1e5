// Numeric command-line options with their documented range (docs/cli.md). The text as given is
// parsed and checked here, not by CLI11, so that a value outside the range, NaN, inf, a fraction
// where a whole number is needed, or a number too large for its type is refused with one line
// naming the option (UsageError, exit 2), and a double is read exactly (correctly rounded, once).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace mrtsltp::app {

// Whole numbers from min to max. A number written with an exponent or a ".0" ("1e6") is accepted
// when it is whole.
struct IntegerRange {
  long long min, max;
};

// Finite numbers from min (excluded when min_excluded) to max (infinity: no upper bound).
struct NumberRange {
  double min;
  bool min_excluded;
  double max;
};

// The double `text` spells in decimal (an optional leading '+'), or NaN when it is not exactly
// one such number (no spaces, no hexadecimal); +-inf for a magnitude beyond the largest double.
double read_decimal(const std::string& text);

// "from 1 to 1048576", "> 0 and <= 1", ">= 0": as the help and the messages say it.
std::string describe(const IntegerRange& range);
std::string describe(const NumberRange& range);

// The value of `text` within `range`, or UsageError "OPTION: 'TEXT' is not a whole number from
// MIN to MAX" (resp. "is not a finite number > 0 and <= 1").
long long parse_integer(const std::string& option, const std::string& text, IntegerRange range);
double parse_number(const std::string& option, const std::string& text, NumberRange range);

// An option whose value is checked as above when it is given; the description gets the range
// and, unless `value` starts infinite, the default appended. `names` as CLI11 takes them
// ("-j,--jobs"); the messages name the last.
CLI::Option* add_integer_option(CLI::App& cmd, const std::string& names, int& value,
                                IntegerRange range, const std::string& description);
CLI::Option* add_integer_option(CLI::App& cmd, const std::string& names, long long& value,
                                IntegerRange range, const std::string& description);
CLI::Option* add_integer_option(CLI::App& cmd, const std::string& names, std::size_t& value,
                                IntegerRange range, const std::string& description);
CLI::Option* add_number_option(CLI::App& cmd, const std::string& names, double& value,
                               NumberRange range, const std::string& description);
// Repeatable, one value per occurrence, in the order given.
CLI::Option* add_number_list_option(CLI::App& cmd, const std::string& names,
                                    std::vector<double>& values, NumberRange range,
                                    const std::string& description);

// Every value-taking option of `app` and its subcommands, at any depth, refuses a value spelt like
// an option: CLI11 takes the token after "-o" or "--stop-at" as its value whatever it is, so
// "-o --bogus" (a forgotten value, or an option after it) would write a file named --bogus and
// "--stop-at --json" report a bad number. Spelt like an option is '-' then anything but a digit
// or '.': "--bogus", "-x", "--"; "-" (standard input or output) and negative numbers ("-1",
// "-0.5", "-.5") are values, left to the option's own check. Refused as "--output: expected a
// value, got the option '--bogus'"; ./--bogus still names such a file. Call once, after every
// option is added and before parsing.
void refuse_options_as_values(CLI::App& app);

// Every flag of `app` and its subcommands, at any depth, refuses a value given to it: "--json=x"
// is "--json: takes no value (a flag), got 'x'" (UsageError wording, exit 2), not CLI11's "Could
// not convert". Call once, after every option is added and before parsing.
void refuse_values_of_flags(CLI::App& app);

}  // namespace mrtsltp::app
