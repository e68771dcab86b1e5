#include "sweep.hpp"

namespace mrtsltp::sim::scenario_detail {

namespace {

// Bounds the work one file can ask for: every variant is loaded and checked before anything runs.
constexpr std::size_t kMaxVariants = 100000;

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
    parts.push_back(key.substr(start, dot - start));
  parts.push_back(key.substr(start));
  return parts;
}

std::string yaml_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  out << node;
  return out.c_str();
}

std::string name_safe(const std::string& text) {
  std::string out;
  for (char c : text) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '_' || c == '-';
    out += safe ? c : '_';
  }
  return out;
}

}  // namespace

Sweep::Sweep(const std::string* file, YAML::Node document) : document_(document) {
  const YAML::Node& read_only = document;
  if (!document.IsMap() || !read_only["sweep"]) return;
  const YAML::Node node = read_only["sweep"];
  const YAML::Mark sweep_mark = node.Mark();
  const Value sweep(file, node, "sweep", sweep_mark.line + 1, sweep_mark.column + 1);
  if (!sweep.is_map())
    sweep.fail("expected a map of dotted keys to lists, got " + sweep.describe());
  for (auto it = node.begin(); it != node.end(); ++it) {
    // Named copies: the iterator's pair is a temporary (and GCC warns of ranging over its member).
    const YAML::Node key_node = it->first, values = it->second;
    const YAML::Mark mark = key_node.Mark();
    const std::string key = key_node.Scalar();
    const Value list(file, values, "sweep." + key, mark.line + 1, mark.column + 1);
    Axis axis{key, split(key), {}};
    for (const std::string& part : axis.path) {
      if (part.empty()) list.fail("a key of dotted names, e.g. planner.filter_taps");
    }
    if (axis.path.front() == "sweep" || axis.path.front() == "name")
      list.fail("'" + axis.path.front() + "' cannot be swept");
    for (const Axis& other : axes_) {
      if (other.key == key) list.fail("swept twice");
    }
    if (!values.IsSequence() || values.size() == 0)
      list.fail("expected a non-empty list of values, got " + list.describe());
    for (std::size_t i = 0; i < values.size(); ++i) axis.values.push_back(values[i]);
    if (size_ > kMaxVariants / axis.values.size())
      list.fail("the sweep has more than " + std::to_string(kMaxVariants) + " variants");
    size_ *= axis.values.size();
    keys_.push_back({key, mark.line + 1, mark.column + 1});
    axes_.push_back(std::move(axis));
  }
  // Every key on the way must be a map (or absent): a value there is replaced, never a list.
  for (const Axis& axis : axes_) {
    YAML::Node at = document;
    for (std::size_t i = 0; i + 1 < axis.path.size(); ++i) {
      const YAML::Node& parent = at;
      const YAML::Node child = parent[axis.path[i]];  // const: looking does not add the key
      if (!child) break;
      if (!child.IsMap() && !child.IsNull()) {
        const YAML::Mark mark = child.Mark();
        fail(*file, mark.line + 1, mark.column + 1, "sweep." + axis.key,
             "'" + axis.path[i] + "' is not a map here, so it has no key '" + axis.path[i + 1] +
                 "'");
      }
      at.reset(child);
    }
  }
  document.remove("sweep");
}

std::vector<std::size_t> Sweep::digits(std::size_t index) const {
  std::vector<std::size_t> d(axes_.size());
  for (std::size_t i = axes_.size(); i-- > 0;) {
    d[i] = index % axes_[i].values.size();
    index /= axes_[i].values.size();
  }
  return d;
}

std::vector<std::pair<std::string, std::string>> Sweep::apply(std::size_t index) const {
  std::vector<std::pair<std::string, std::string>> values;
  const std::vector<std::size_t> d = digits(index);
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    const Axis& axis = axes_[a];
    YAML::Node at = document_;
    for (std::size_t i = 0; i + 1 < axis.path.size(); ++i) {
      const YAML::Node& parent = at;
      if (!parent[axis.path[i]] || parent[axis.path[i]].IsNull())
        at[axis.path[i]] = YAML::Node(YAML::NodeType::Map);
      at.reset(at[axis.path[i]]);
    }
    at[axis.path.back()] = axis.values[d[a]];  // the element's own node: its mark for errors
    values.emplace_back(axis.key, yaml_text(axis.values[d[a]]));
  }
  return values;
}

std::string Sweep::name_suffix(std::size_t index) const {
  std::string suffix;
  const std::vector<std::size_t> d = digits(index);
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    const YAML::Node& v = axes_[a].values[d[a]];
    suffix += "-" + name_safe(axes_[a].path.back()) + "_" +
              (v.IsScalar() ? name_safe(v.Scalar()) : std::to_string(d[a] + 1));
  }
  return suffix;
}

}  // namespace mrtsltp::sim::scenario_detail
