// A scenario's `sweep:` (docs/scenarios.md, "Sweeps"): dotted keys mapped to lists of values; the
// grid of every combination is a list of variants, each the scenario with those values put in
// place of (or beside) the file's own. The values are the list elements' own YAML nodes, so an
// error in one is reported at that element's line and column.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "yaml.hpp"

namespace mrtsltp::sim::scenario_detail {

class Sweep {
 public:
  // Reads and removes `sweep` from the document; none: one variant, the scenario as it is.
  Sweep(const std::string* file, YAML::Node document);

  std::size_t size() const { return size_; }
  // The swept keys and where each is written, for errors about a key the sweep puts in place.
  const SweptKeys& keys() const { return keys_; }
  // Puts variant `index` (0-based; the last key varies fastest) into the document and returns the
  // swept keys with the values' YAML text.
  std::vector<std::pair<std::string, std::string>> apply(std::size_t index) const;
  // The suffix of the variant's name: "-KEY_VALUE" per swept key (KEY its last part, characters a
  // name may not hold as '_').
  std::string name_suffix(std::size_t index) const;

 private:
  struct Axis {
    std::string key;                // dotted, as written
    std::vector<std::string> path;  // its parts
    std::vector<YAML::Node> values;
  };
  YAML::Node document_;
  std::vector<Axis> axes_;
  SweptKeys keys_;
  std::size_t size_ = 1;
  std::vector<std::size_t> digits(std::size_t index) const;
};

}  // namespace mrtsltp::sim::scenario_detail
