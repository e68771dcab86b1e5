// "Did you mean": the one rule by which a message suggests the name a mistyped one most likely
// meant, for a scenario's keys and values (sim/src/scenario/yaml.cpp) and for the command line's
// names (`run --tolerance`'s figures, app/baseline.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mrtsltp::io {

// The known name `word` most likely meant: one that only adds a unit suffix or a part to it
// (`speed` for `speed_mm_s`, `max_joint_error_rad` for `max_joint_error_rad.overall`), else the
// nearest within a third of its length in edits (insertions, deletions, substitutions and swaps of
// neighbours, the commonest typo); none when nothing is that near.
std::optional<std::string> nearest_name(const std::string& word,
                                        const std::vector<std::string>& known);

// "; did you mean 'NAME'?" for nearest_name(word, known), or "" when there is none.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& known);

}  // namespace mrtsltp::io
