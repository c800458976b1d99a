// SPDX-License-Identifier: GPL-3.0-or-later
// Dotted-key overrides on a YAML document (scenario_overrides.hpp), with yaml-cpp.
#include "scenario_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <optional>

#include "hovcov/error.hpp"

namespace hovcov::python {

namespace {

std::vector<std::string> segments_of(const std::string& key) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    out.push_back(key.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (out.back().empty()) throw InvalidInput("override '" + key + "': empty key segment");
    if (dot == std::string::npos) return out;
    start = dot + 1;
  }
}

std::optional<std::size_t> index_of(const std::string& segment) {
  std::size_t i = 0;
  const auto r = std::from_chars(segment.data(), segment.data() + segment.size(), i);
  if (r.ec != std::errc() || r.ptr != segment.data() + segment.size()) return std::nullopt;
  return i;
}

// The child of `node` at `segment`, created as a mapping entry when missing.
YAML::Node child(YAML::Node node, const std::string& segment, const std::string& key) {
  if (node.IsSequence()) {
    const auto i = index_of(segment);
    if (!i || *i >= node.size()) {
      throw InvalidInput("override '" + key + "': '" + segment + "' is not an index of a sequence of " +
                         std::to_string(node.size()));
    }
    return node[*i];
  }
  if (!node.IsMap() && !node.IsNull()) {
    throw InvalidInput("override '" + key + "': cannot set '" + segment + "' inside a scalar");
  }
  if (!node[segment].IsDefined()) node[segment] = YAML::Node(YAML::NodeType::Map);  // a new mapping
  return node[segment];
}

YAML::Node load(const std::string& text, const std::string& what) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InvalidInput(what + ": " + e.what());
  }
}

}  // namespace

std::string apply_overrides(const std::string& yaml, const Overrides& overrides) {
  YAML::Node root = load(yaml, "scenario");
  if (!root.IsMap()) throw InvalidInput("overrides: the scenario document is not a mapping");
  for (const auto& [key, value] : overrides) {
    const std::vector<std::string> path = segments_of(key);
    YAML::Node node = root;
    // reset(), not operator=: assigning a Node writes through to the node it refers to.
    for (std::size_t s = 0; s + 1 < path.size(); ++s) node.reset(child(node, path[s], key));
    const YAML::Node v = load(value, "override '" + key + "'");
    if (node.IsSequence()) {
      child(node, path.back(), key) = v;
    } else if (!node.IsMap() && !node.IsNull()) {
      throw InvalidInput("override '" + key + "': cannot set '" + path.back() + "' inside a scalar");
    } else {
      node[path.back()] = v;
    }
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

}  // namespace hovcov::python
