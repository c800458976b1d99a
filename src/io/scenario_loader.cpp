// SPDX-License-Identifier: GPL-3.0-or-later
#include "hovcov/io/scenario_loader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "hovcov/error.hpp"
#include "hovcov/io/positions_csv.hpp"
#include "hovcov/io/random_agents.hpp"

namespace hovcov::io {
namespace {

// OrderKDiagram forms squares of coordinates exactly; beyond this they overflow a double.
constexpr double max_abs_coordinate = 1e150;

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// The valid name closest to `word`, if it is close enough to be a plausible typo.
std::optional<std::string_view> nearest(std::string_view word,
                                        const std::vector<std::string_view>& names) {
  std::optional<std::string_view> best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::string_view name : names) {
    const std::size_t d = edit_distance(word, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  if (best && best_distance <= std::max<std::size_t>(2, std::min(word.size(), best->size()) / 3)) {
    return best;
  }
  return std::nullopt;
}

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

// How a node looks, for "(got ...)".
std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a sequence";
  std::string text = node.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  if (node.Tag() == "!") return "string \"" + text + "\"";
  return text;
}

bool mark_known(const YAML::Mark& m) { return m.line >= 0 && m.column >= 0; }

// A value together with its key path and the place to report it at.
struct Value {
  YAML::Node node;
  std::string path;
  YAML::Mark mark;  // the value's own position, or its key's when it has none (null)
  const std::string* origin = nullptr;  // the override it came from (Override::origin); null: the file
};

SourceMark source_mark(const Value& v) {
  SourceMark m = mark_known(v.mark) ? SourceMark{v.mark.line + 1, v.mark.column + 1, {}} : SourceMark{};
  if (v.origin != nullptr) m = SourceMark{0, 0, *v.origin};
  return m;
}

class Reader;

// A mapping whose keys have been checked: all strings, none duplicated, all known.
class Mapping {
 public:
  Mapping(const Reader& reader, const Value& value, std::vector<std::string_view> allowed);
  std::optional<Value> find(std::string_view key) const;
  Value require(std::string_view key) const;
  bool has(std::string_view key) const { return find(key).has_value(); }
  const YAML::Mark& mark() const { return mark_; }
  const std::string* origin() const { return origin_; }
  const std::string& path() const { return path_; }
  // The mapping itself as a Value (for messages about the whole mapping).
  Value self() const { return Value{node_, path_, mark_, origin_}; }

 private:
  struct Entry {
    std::string key;
    YAML::Node value;
    YAML::Mark key_mark;
    const std::string* origin;
  };
  const Reader& reader_;
  YAML::Node node_;
  std::string path_;
  YAML::Mark mark_;
  const std::string* origin_;
  std::vector<Entry> entries_;
};

std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

class Reader {
 public:
  Reader(std::string file, std::filesystem::path base_dir)
      : file_(std::move(file)), base_dir_(std::move(base_dir)) {}

  // An override's value node and its origin (the nodes that came from --set), see origin_of.
  void add_override(const YAML::Node& node, const std::string* origin) {
    overrides_.emplace_back(node, origin);
  }
  // The origin of `node` if it is an override's value, else `parent` (a child of an override's
  // value belongs to it too).
  const std::string* origin_of(const YAML::Node& node, const std::string* parent) const {
    for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
      if (it->first.is(node)) return it->second;
    }
    return parent;
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string* origin,
                         const std::string& message) const {
    if (origin != nullptr) throw ScenarioError(*origin, message);
    if (mark_known(mark)) throw ScenarioError(file_, mark.line + 1, mark.column + 1, message);
    throw ScenarioError(file_, 1, 1, message);
  }
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    fail(mark, nullptr, message);
  }
  [[noreturn]] void fail(const Value& v, const std::string& what) const {
    fail(v.mark, v.origin, v.path + ": " + what);
  }
  [[noreturn]] void fail_got(const Value& v, const std::string& expected) const {
    fail(v, "must be " + expected + " (got " + describe(v.node) + ")");
  }

  const std::filesystem::path& base_dir() const { return base_dir_; }

  // ---- scalars ----------------------------------------------------------------------------

  // The text of a plain (unquoted) scalar, or an error naming `expected`.
  const std::string& plain(const Value& v, const std::string& expected,
                           std::initializer_list<std::string_view> tags) const {
    if (!v.node.IsScalar()) fail_got(v, expected);
    const std::string& tag = v.node.Tag();
    if (tag != "?" && std::find(tags.begin(), tags.end(), tag) == tags.end()) fail_got(v, expected);
    return v.node.Scalar();
  }

  // Parses a YAML number; nullopt if the text is not one. Non-finite values are returned.
  static std::optional<double> parse_double(std::string_view s) {
    std::string lower;
    for (char c : s) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (lower == ".nan") return std::numeric_limits<double>::quiet_NaN();
    if (lower == ".inf" || lower == "+.inf") return std::numeric_limits<double>::infinity();
    if (lower == "-.inf") return -std::numeric_limits<double>::infinity();
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    if (s.empty() || s.front() == '+') return std::nullopt;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (end != s.data() + s.size()) return std::nullopt;
    // Out of range: strtod gives the overflow (+-inf) or underflow (subnormal, 0) value.
    if (ec == std::errc::result_out_of_range) return std::strtod(std::string(s).c_str(), nullptr);
    if (ec != std::errc()) return std::nullopt;
    return value;
  }

  double number(const Value& v) const {
    const std::string& text =
        plain(v, "a number", {"tag:yaml.org,2002:float", "tag:yaml.org,2002:int"});
    const std::optional<double> value = parse_double(text);
    if (!value) fail_got(v, "a number");
    if (!std::isfinite(*value)) fail_got(v, "a finite number");
    return *value;
  }

  double positive(const Value& v) const {
    const double x = number(v);
    if (!(x > 0.0)) fail_got(v, "a positive number");
    return x;
  }

  double non_negative(const Value& v) const {
    const double x = number(v);
    if (!(x >= 0.0)) fail_got(v, "a number >= 0");
    return x;
  }

  // An integer in lo..hi; `expected` describes the range in messages.
  long long integer(const Value& v, long long lo, long long hi, const std::string& expected) const {
    const std::string& text = plain(v, expected, {"tag:yaml.org,2002:int"});
    std::string_view s = text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    long long value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size() || value < lo || value > hi) {
      fail_got(v, expected);
    }
    return value;
  }

  std::uint64_t unsigned64(const Value& v, const std::string& expected) const {
    const std::string& text = plain(v, expected, {"tag:yaml.org,2002:int"});
    std::string_view s = text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    std::uint64_t value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) fail_got(v, expected);
    return value;
  }

  bool boolean(const Value& v) const {
    const std::string& text = plain(v, "true or false", {"tag:yaml.org,2002:bool"});
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
    fail_got(v, "true or false");
  }

  std::string string(const Value& v) const {
    if (!v.node.IsScalar() || v.node.Scalar().empty()) fail_got(v, "a non-empty string");
    return v.node.Scalar();
  }

  // Index of the value in `names`.
  std::size_t choice(const Value& v, const std::vector<std::string_view>& names) const {
    if (!v.node.IsScalar()) fail_got(v, "one of " + join(names));
    const std::string& text = v.node.Scalar();
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (text == names[i]) return i;
    }
    std::string message = "unknown value '" + text + "'";
    if (auto near = nearest(text, names)) {
      message += " (did you mean '" + std::string(*near) + "'?)";
    } else {
      message += " (expected one of " + join(names) + ")";
    }
    fail(v, message);
  }

  // ---- structure --------------------------------------------------------------------------

  std::vector<Value> sequence(const Value& v, const std::string& expected) const {
    if (!v.node.IsSequence()) fail_got(v, expected);
    std::vector<Value> items;
    std::size_t i = 0;
    for (const YAML::Node& item : v.node) {
      items.push_back(element(v, item, i++));
    }
    return items;
  }

  Value element(const Value& parent, const YAML::Node& item, std::size_t index) const {
    const YAML::Mark mark =
        (item.IsNull() || !mark_known(item.Mark())) ? parent.mark : item.Mark();
    return Value{item, parent.path + "[" + std::to_string(index) + "]", mark, parent.origin};
  }

  Vec2 point(const Value& v) const {
    if (!v.node.IsSequence() || v.node.size() != 2) fail_got(v, "a point [x, y]");
    const std::vector<Value> xy = sequence(v, "a point [x, y]");
    return Vec2(number(xy[0]), number(xy[1]));
  }

  Points points(const Value& v, const std::string& expected) const {
    Points out;
    for (const Value& item : sequence(v, expected)) out.push_back(point(item));
    return out;
  }

 private:
  std::string file_;
  std::filesystem::path base_dir_;
  std::vector<std::pair<YAML::Node, const std::string*>> overrides_;
};

Mapping::Mapping(const Reader& reader, const Value& value, std::vector<std::string_view> allowed)
    : reader_(reader), node_(value.node), path_(value.path), mark_(value.mark), origin_(value.origin) {
  if (!value.node.IsMap()) {
    if (path_.empty()) {
      reader.fail(value.mark, value.origin, "the scenario must be a mapping with keys region, order, agents (got " +
                                  describe(value.node) + ")");
    }
    reader.fail_got(value, "a mapping");
  }
  for (auto it = value.node.begin(); it != value.node.end(); ++it) {
    const YAML::Node key = it->first;  // a copy: `it->` returns a temporary proxy
    const std::string* origin = reader.origin_of(it->second, origin_);
    if (!key.IsScalar()) {
      reader.fail(key.Mark(), origin, (path_.empty() ? std::string() : path_ + ": ") +
                                  "keys must be names (got " + describe(key) + " as a key)");
    }
    const std::string& name = key.Scalar();
    const std::string full = child_path(path_, name);
    for (const Entry& e : entries_) {
      if (e.key == name) {
        reader.fail(key.Mark(), origin, full + ": duplicated key (first given at line " +
                                    std::to_string(e.key_mark.line + 1) + ", column " +
                                    std::to_string(e.key_mark.column + 1) + ")");
      }
    }
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string message = full + ": unknown key";
      if (auto near = nearest(name, allowed)) {
        message += " (did you mean '" + std::string(*near) + "'?)";
      } else {
        message += " (valid keys here: " + join(allowed) + ")";
      }
      reader.fail(key.Mark(), origin, message);
    }
    entries_.push_back(Entry{name, it->second, key.Mark(), origin});
  }
}

std::optional<Value> Mapping::find(std::string_view key) const {
  for (const Entry& e : entries_) {
    if (e.key == key) {
      const bool own_mark = !e.value.IsNull() && mark_known(e.value.Mark());
      return Value{e.value, child_path(path_, key), own_mark ? e.value.Mark() : e.key_mark, e.origin};
    }
  }
  return std::nullopt;
}

Value Mapping::require(std::string_view key) const {
  if (auto v = find(key)) return *v;
  reader_.fail(mark_, origin_, child_path(path_, key) + ": required key is missing");
}

// ---- sections ---------------------------------------------------------------------------------

struct Bounds {
  Vec2 lo;
  Vec2 hi;
};

Bounds bounding_box(const Points& pts) {
  Bounds b{pts.front(), pts.front()};
  for (const Vec2& p : pts) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

// A key the chosen type does not use is a mistake, not something to ignore: `key` of `section`
// is used only when `type_key` is `user`; it is an error when the value (`chosen`, `defaulted`
// when the file left the type out) is another.
void only_for(const Reader& r, const Mapping& section, std::string_view key, std::string_view type_key,
              std::string_view user, std::string_view chosen, bool defaulted) {
  if (chosen == user) return;
  const std::optional<Value> v = section.find(key);
  if (!v) return;
  r.fail(v->mark, v->origin,
         v->path + ": only " + section.path() + "." + std::string(type_key) + " " + std::string(user) +
             " uses " + std::string(key) + " (" + section.path() + "." + std::string(type_key) + " is " +
             std::string(chosen) + (defaulted ? ", the default)" : ")"));
}

// The corners of one ring (`region.polygon` or `region.holes[h]`), with their YAML values.
Points read_ring(const Reader& r, const Value& ring, std::vector<Value>& corners) {
  corners = r.sequence(ring, "a list of points [[x, y], ...]");
  Points vertices;
  for (const Value& corner : corners) {
    const Vec2 v = r.point(corner);
    if (std::abs(v.x()) >= max_abs_coordinate || std::abs(v.y()) >= max_abs_coordinate) {
      r.fail(corner, "coordinates must be smaller than 1e150 in magnitude");
    }
    vertices.push_back(v);
  }
  return vertices;
}

// The library's message without its own "region: " prefix (the key path replaces it).
std::string reason_of(const InvalidInput& e) {
  std::string reason = e.what();
  for (const std::string_view prefix : {"region: ", "region "}) {
    if (reason.rfind(prefix, 0) == 0) reason.erase(0, prefix.size());
  }
  return reason;
}

// region.polygon (and region.holes): a convex polygon as before (ConvexPolygon's cleaning and
// messages), else a Region, whose errors point at the ring's or the vertex's line.
void read_region(const Reader& r, const Mapping& root, Scenario& s) {
  const Mapping region(r, root.require("region"), {"polygon", "holes"});
  const Value polygon = region.require("polygon");
  std::vector<Value> outer_corners;
  const Points outer = read_ring(r, polygon, outer_corners);
  const std::optional<Value> holes_value = region.find("holes");
  std::vector<Value> hole_values;
  std::vector<std::vector<Value>> hole_corners;
  std::vector<Points> holes;
  if (holes_value) {
    hole_values = r.sequence(*holes_value, "a list of rings [[[x, y], ...], ...]");
    hole_corners.resize(hole_values.size());
    for (std::size_t h = 0; h < hole_values.size(); ++h) holes.push_back(read_ring(r, hole_values[h], hole_corners[h]));
  }
  if (holes.empty()) {
    try {
      s.region = ConvexPolygon(outer).vertices();
      return;
    } catch (const InvalidInput&) {
      // not convex: validated as a Region below (a simple polygon is fine)
    }
  }
  try {
    const Region q(outer, holes);
    s.region = q.outer();
    s.holes = q.holes();
  } catch (const InvalidRegion& e) {
    const bool outer_ring = e.ring() < 0;
    const std::vector<Value>& corners = outer_ring ? outer_corners : hole_corners[static_cast<std::size_t>(e.ring())];
    const Value& ring = outer_ring ? polygon : hole_values[static_cast<std::size_t>(e.ring())];
    const std::string name = outer_ring ? polygon.path : holes_value->path + "[" + std::to_string(e.ring()) + "]";
    std::string reason = reason_of(e);
    const std::string ring_word = outer_ring ? "outer boundary: " : "hole " + std::to_string(e.ring()) + ": ";
    if (reason.rfind(ring_word, 0) == 0) reason.erase(0, ring_word.size());
    const Value& at = e.vertex() >= 0 ? corners[static_cast<std::size_t>(e.vertex())] : ring;
    r.fail(at.mark, at.origin, name + ": " + reason);
  }
}

std::string list_indices(const std::vector<std::size_t>& indices) {
  constexpr std::size_t shown = 10;
  std::string out;
  for (std::size_t i = 0; i < indices.size() && i < shown; ++i) {
    if (i > 0) out += ", ";
    out += std::to_string(indices[i]);
  }
  if (indices.size() > shown) out += " and " + std::to_string(indices.size() - shown) + " more";
  return out;
}

// agents.file: positions from a CSV file relative to the scenario (positions_csv.hpp); errors in
// the CSV name the CSV's own line, an agent outside the region names its line too.
AgentsSpec read_agents_file(const Reader& r, const Value& file, const Region& region) {
  AgentsSpec spec;
  spec.source = AgentSource::file;
  const std::filesystem::path path(r.string(file));
  spec.file = path.is_absolute() ? path : (r.base_dir() / path).lexically_normal();
  PositionsCsv csv;
  try {
    csv = read_positions_csv(spec.file);
  } catch (const IoError& e) {
    r.fail(file, std::string("cannot read the positions file: ") + e.what());
  }
  for (std::size_t i = 0; i < csv.positions.size(); ++i)
    if (!region.contains(csv.positions[i]))
      throw ScenarioError(spec.file.string(), csv.lines[i], 1,
                          "agents.file: agent " + std::to_string(i) + " lies outside the region");
  spec.positions = std::move(csv.positions);
  spec.count = spec.positions.size();
  return spec;
}

// agents.dynamics (control/agent_dynamics.hpp) for n agents.
DynamicsSpec read_dynamics(const Reader& r, const Mapping& agents, std::size_t n) {
  DynamicsSpec spec;
  const std::optional<Value> value = agents.find("dynamics");
  if (!value) return spec;
  const Mapping d(r, *value, {"type", "max_speed", "max_turn_rate", "lookahead", "headings", "max_accel",
                              "damping", "velocities"});
  const std::optional<Value> type = d.find("type");
  if (type) {
    spec.type = static_cast<DynamicsType>(r.choice(*type, {"single_integrator", "unicycle", "double_integrator"}));
  }
  if (const auto v = d.find("max_speed")) spec.max_speed = r.positive(*v);
  if (const auto v = d.find("max_turn_rate")) spec.max_turn_rate = r.positive(*v);
  if (const auto v = d.find("lookahead")) spec.lookahead = r.positive(*v);
  if (const auto v = d.find("headings")) {
    if (v->node.IsSequence()) {
      for (const Value& item : r.sequence(*v, "a number or a list of numbers")) spec.headings.push_back(r.number(item));
      if (spec.headings.size() != n) {
        r.fail(*v, "expected one heading per agent (" + std::to_string(n) + ") or a single number, got " +
                       std::to_string(spec.headings.size()));
      }
    } else {
      spec.headings.push_back(r.number(*v));
    }
  }
  if (const auto v = d.find("max_accel")) spec.max_accel = r.positive(*v);
  if (const auto v = d.find("damping")) spec.damping = r.non_negative(*v);
  if (const auto v = d.find("velocities")) {
    spec.velocities = r.points(*v, "a list of velocities [[vx, vy], ...]");
    if (spec.velocities.size() != n) {
      r.fail(*v, "expected one velocity per agent (" + std::to_string(n) + "), got " +
                     std::to_string(spec.velocities.size()));
    }
  }
  const std::string_view chosen = to_string(spec.type);
  for (const char* key : {"max_speed", "max_turn_rate", "lookahead", "headings"}) {
    only_for(r, d, key, "type", "unicycle", chosen, !type);
  }
  for (const char* key : {"max_accel", "damping", "velocities"}) {
    only_for(r, d, key, "type", "double_integrator", chosen, !type);
  }
  return spec;
}

AgentsSpec read_agents_positions(const Reader& r, const Mapping& agents, const Region& region);

AgentsSpec read_agents(const Reader& r, const Mapping& root, const Region& region) {
  const Mapping agents(r, root.require("agents"), {"positions", "random", "file", "dynamics"});
  AgentsSpec spec = read_agents_positions(r, agents, region);
  spec.dynamics = read_dynamics(r, agents, spec.positions.size());
  return spec;
}

AgentsSpec read_agents_positions(const Reader& r, const Mapping& agents, const Region& region) {
  const std::optional<Value> positions = agents.find("positions");
  const std::optional<Value> random = agents.find("random");
  const std::optional<Value> file = agents.find("file");
  if (positions && random && !file) {
    r.fail(random->mark, random->origin, "agents: give either positions or random, not both");
  }
  if ((positions || random) && file) {
    r.fail(file->mark, file->origin, "agents: give one of positions, random or file, not several");
  }
  if (!positions && !random && !file) {
    r.fail(agents.mark(), agents.origin(),
           "agents: required key is missing: positions or random (or file, a CSV of x,y)");
  }
  AgentsSpec spec;
  if (file) return read_agents_file(r, *file, region);
  if (positions) {
    spec.source = AgentSource::positions;
    const std::vector<Value> items = r.sequence(*positions, "a list of points [[x, y], ...]");
    std::vector<std::size_t> outside;
    std::optional<Value> first_outside;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const Vec2 p = r.point(items[i]);
      if (!region.contains(p)) {
        outside.push_back(i);
        if (!first_outside) first_outside = items[i];
      }
      spec.positions.push_back(p);
    }
    if (spec.positions.size() < 2) {
      r.fail(*positions, "need at least 2 agents (got " + std::to_string(spec.positions.size()) + ")");
    }
    if (!outside.empty()) {
      r.fail(first_outside->mark, first_outside->origin,
             positions->path + ": " + (outside.size() == 1 ? "agent " : "agents ") +
                 list_indices(outside) + (outside.size() == 1 ? " lies" : " lie") +
                 " outside the region");
    }
    spec.count = spec.positions.size();
  } else {
    spec.source = AgentSource::random;
    const Mapping rnd(r, *random, {"count", "seed"});
    const Value count = rnd.require("count");
    spec.count = static_cast<std::uint64_t>(
        r.integer(count, 2, static_cast<long long>(max_random_agents),
                  "an integer in 2.." + std::to_string(max_random_agents)));
    spec.seed = r.unsigned64(rnd.require("seed"), "an integer in 0..18446744073709551615");
    try {
      spec.positions = random_points_in(region, spec.count, spec.seed);
    } catch (const InvalidInput& e) {
      r.fail(*random, e.what());
    }
  }
  return spec;
}

// density.components[i].velocity / .waypoints: how the component's mean (and weight) move.
void read_motion(const Reader& r, const Mapping& c, GaussianComponent& g) {
  const std::optional<Value> velocity = c.find("velocity");
  const std::optional<Value> waypoints = c.find("waypoints");
  if (velocity && waypoints) r.fail(*waypoints, "give either velocity or waypoints, not both");
  if (velocity) g.velocity = r.point(*velocity);
  if (!waypoints) return;
  const std::vector<Value> items = r.sequence(*waypoints, "a list of {t, mean, weight}");
  if (items.size() < 2) r.fail(*waypoints, "needs at least 2 waypoints (got " + std::to_string(items.size()) + ")");
  for (const Value& item : items) {
    const Mapping w(r, item, {"t", "mean", "weight"});
    WaypointSpec p;
    const Value t = w.require("t");
    p.t = r.number(t);
    if (!g.waypoints.empty() && !(p.t > g.waypoints.back().t)) {
      r.fail_got(t, "a time after the previous waypoint's " + std::to_string(g.waypoints.back().t));
    }
    p.mean = r.point(w.require("mean"));
    p.weight = g.weight;
    if (const auto weight = w.find("weight")) p.weight = r.non_negative(*weight);
    g.waypoints.push_back(p);
  }
  if (!c.has("mean")) g.mean = g.waypoints.front().mean;
}

// density.frames: [{t, file}, ...], at least 2, times increasing (the images are read later,
// by make_density_over_time, where their errors name the frame's file).
void read_frames(const Reader& r, const Value& value, DensitySpec& spec) {
  spec.frames_mark = source_mark(value);
  const std::vector<Value> items = r.sequence(value, "a list of frames [{t, file}, ...]");
  if (items.size() < 2) r.fail(value, "needs at least 2 frames (got " + std::to_string(items.size()) + ")");
  for (std::size_t j = 0; j < items.size(); ++j) {
    const Mapping m(r, items[j], {"t", "file"});
    RasterFrameSpec f;
    const Value t = m.require("t");
    f.t = r.number(t);
    if (j > 0 && !(f.t > spec.frames.back().t)) {
      r.fail_got(t, "a time after frames[" + std::to_string(j - 1) + "].t = " + std::to_string(spec.frames.back().t));
    }
    const Value file = m.require("file");
    f.file_mark = source_mark(file);
    const std::filesystem::path path(r.string(file));
    f.file = path.is_absolute() ? path : (r.base_dir() / path).lexically_normal();
    spec.frames.push_back(std::move(f));
  }
}

DensitySpec read_density(const Reader& r, const Mapping& root, const Points& region) {
  DensitySpec spec;
  const Bounds box = bounding_box(region);
  spec.bounds_min = box.lo;
  spec.bounds_max = box.hi;
  const std::optional<Value> value = root.find("density");
  if (!value) return spec;
  const Mapping density(r, *value, {"type", "components", "file", "bounds", "frames"});
  spec.mark = source_mark(*value);
  spec.type_mark = spec.components_mark = spec.file_mark = spec.bounds_mark = spec.mark;
  std::optional<Value> type_value = density.find("type");
  if (type_value) {
    spec.type_mark = source_mark(*type_value);
    spec.type = static_cast<DensityType>(
        r.choice(*type_value, {"uniform", "gaussian_mixture", "raster", "raster_sequence"}));
  }

  if (const auto components = density.find("components")) {
    spec.components_mark = source_mark(*components);
    const std::vector<Value> items = r.sequence(*components, "a list of {weight, mean, cov}");
    for (const Value& item : items) {
      const Mapping c(r, item, {"weight", "mean", "cov", "velocity", "waypoints"});
      GaussianComponent g;
      g.mark = g.weight_mark = source_mark(item);
      if (const auto w = c.find("weight")) {
        g.weight_mark = source_mark(*w);
        g.weight = r.positive(*w);
      }
      // With waypoints the mean is the waypoints' (then `mean` may be left out).
      const std::optional<Value> mean = c.has("waypoints") ? c.find("mean") : c.require("mean");
      if (mean) {
        g.mean_mark = source_mark(*mean);
        g.mean = r.point(*mean);
      }
      const Value cov = c.require("cov");
      g.cov_mark = source_mark(cov);
      const std::string expected = "a 2x2 matrix [[a, b], [b, c]]";
      if (!cov.node.IsSequence() || cov.node.size() != 2) r.fail_got(cov, expected);
      const std::vector<Value> rows = r.sequence(cov, expected);
      for (int i = 0; i < 2; ++i) {
        if (!rows[static_cast<std::size_t>(i)].node.IsSequence()) {
          r.fail_got(rows[static_cast<std::size_t>(i)], "a row [a, b]");
        }
        const Vec2 row = r.point(rows[static_cast<std::size_t>(i)]);
        g.cov(i, 0) = row.x();
        g.cov(i, 1) = row.y();
      }
      if (g.cov(0, 1) != g.cov(1, 0)) r.fail(cov, "must be symmetric (cov[0][1] == cov[1][0])");
      if (!(g.cov(0, 0) > 0.0 && g.cov(0, 0) * g.cov(1, 1) - g.cov(0, 1) * g.cov(1, 0) > 0.0)) {
        r.fail(cov, "must be positive definite");
      }
      read_motion(r, c, g);
      spec.components.push_back(g);
    }
    if (spec.components.empty()) r.fail(*components, "needs at least one component");
  }
  if (const auto file = density.find("file")) {
    spec.file_mark = source_mark(*file);
    const std::filesystem::path path(r.string(*file));
    spec.file = path.is_absolute() ? path : (r.base_dir() / path).lexically_normal();
  }
  if (const auto frames = density.find("frames")) read_frames(r, *frames, spec);
  if (const auto bounds = density.find("bounds")) {
    spec.bounds_mark = source_mark(*bounds);
    const std::string expected = "[[xmin, ymin], [xmax, ymax]]";
    if (!bounds->node.IsSequence() || bounds->node.size() != 2) r.fail_got(*bounds, expected);
    const Points corners = r.points(*bounds, expected);
    if (!(corners[0].x() < corners[1].x() && corners[0].y() < corners[1].y())) {
      r.fail(*bounds, "must be " + expected + " with xmin < xmax and ymin < ymax");
    }
    spec.bounds_min = corners[0];
    spec.bounds_max = corners[1];
  }

  // Values first (their own mistakes), then the keys the type does not use.
  const std::string_view chosen = to_string(spec.type);
  only_for(r, density, "components", "type", "gaussian_mixture", chosen, !type_value);
  only_for(r, density, "file", "type", "raster", chosen, !type_value);
  if (spec.type != DensityType::raster_sequence) only_for(r, density, "bounds", "type", "raster", chosen, !type_value);
  only_for(r, density, "frames", "type", "raster_sequence", chosen, !type_value);
  if (spec.type == DensityType::gaussian_mixture && spec.components.empty()) {
    r.fail(density.mark(), density.origin(), density.path() + ".components: required key is missing (type gaussian_mixture)");
  }
  if (spec.type == DensityType::raster && spec.file.empty()) {
    r.fail(density.mark(), density.origin(), density.path() + ".file: required key is missing (type raster)");
  }
  if (spec.type == DensityType::raster_sequence && spec.frames.empty()) {
    r.fail(density.mark(), density.origin(), density.path() + ".frames: required key is missing (type raster_sequence)");
  }
  return spec;
}

CostSpec read_cost(const Reader& r, const Mapping& root, int order) {
  CostSpec spec;
  const std::optional<Value> value = root.find("cost");
  if (!value) return spec;
  const Mapping cost(r, *value, {"type", "p", "K", "pfa"});
  spec.mark = source_mark(*value);
  spec.type_mark = spec.p_mark = spec.K_mark = spec.pfa_mark = spec.mark;
  const std::optional<Value> type = cost.find("type");
  if (type) {
    spec.type_mark = source_mark(*type);
    spec.type = static_cast<CostType>(
        r.choice(*type, {"sum_sq", "sum", "pnorm", "max", "bistatic_radar"}));
    if (spec.type == CostType::bistatic_radar && order != 2) {
      r.fail(*type, "bistatic_radar needs order 2 (got order " + std::to_string(order) + ")");
    }
  }

  if (const auto p = cost.find("p")) {
    spec.p_mark = source_mark(*p);
    spec.p = r.number(*p);
    if (!(spec.p >= 1.0)) r.fail_got(*p, "a number >= 1");
  }
  if (const auto K = cost.find("K")) {
    spec.K_mark = source_mark(*K);
    spec.K = r.positive(*K);
  }
  if (const auto pfa = cost.find("pfa")) {
    spec.pfa_mark = source_mark(*pfa);
    spec.pfa = r.number(*pfa);
    if (!(spec.pfa > 0.0 && spec.pfa < 1.0)) r.fail_got(*pfa, "a probability in (0, 1)");
  }
  // Values first (their own mistakes), then the keys the type does not use.
  const std::string_view chosen = to_string(spec.type);
  only_for(r, cost, "p", "type", "pnorm", chosen, !type);
  only_for(r, cost, "K", "type", "bistatic_radar", chosen, !type);
  only_for(r, cost, "pfa", "type", "bistatic_radar", chosen, !type);
  return spec;
}

ControllerSpec read_controller(const Reader& r, const Mapping& root) {
  ControllerSpec spec;
  const std::optional<Value> value = root.find("controller");
  if (!value) return spec;
  const Mapping controller(r, *value,
                           {"type", "gain", "max_speed", "separation", "mode", "neighbours", "tracking_terms"});
  if (const auto type = controller.find("type")) {
    spec.type = static_cast<ControllerType>(r.choice(*type, {"gradient", "centroid", "tracking"}));
  }
  const std::optional<Value> mode = controller.find("mode");
  if (mode) spec.mode = static_cast<ControlMode>(r.choice(*mode, {"centralised", "decentralised"}));
  only_for(r, controller, "neighbours", "mode", "decentralised", to_string(spec.mode), !mode);
  if (const auto rule = controller.find("neighbours")) {
    spec.neighbours = static_cast<NeighbourSet>(r.choice(*rule, {"two_hop", "paper"}));
  }
  if (const auto terms = controller.find("tracking_terms")) {
    spec.tracking_terms = static_cast<int>(r.integer(*terms, 0, 8, "an integer in 0..8"));
  }
  only_for(r, controller, "tracking_terms", "type", "tracking", to_string(spec.type), !controller.has("type"));
  if (spec.type == ControllerType::tracking && spec.mode == ControlMode::decentralised) {
    r.fail(*controller.find("type"), "tracking runs in centralised mode only (controller.mode is decentralised)");
  }
  if (const auto gain = controller.find("gain")) spec.gain = r.positive(*gain);
  if (const auto speed = controller.find("max_speed")) spec.max_speed = r.positive(*speed);
  if (const auto sep = controller.find("separation")) {
    const Mapping separation(r, *sep, {"radius", "gain"});
    SeparationSpec s;
    if (const auto radius = separation.find("radius")) s.radius = r.positive(*radius);
    if (const auto gain = separation.find("gain")) s.gain = r.non_negative(*gain);
    spec.separation = s;
  }
  return spec;
}

IntegratorSpec read_integrator(const Reader& r, const Mapping& root) {
  IntegratorSpec spec;
  const std::optional<Value> value = root.find("integrator");
  if (!value) return spec;
  const Mapping integrator(r, *value, {"method", "dt", "t_end", "tolerance", "stall"});
  if (const auto method = integrator.find("method")) {
    spec.method = static_cast<IntegratorMethod>(r.choice(*method, {"euler", "rk4", "dopri5"}));
  }
  if (const auto dt = integrator.find("dt")) spec.dt = r.positive(*dt);
  if (const auto t_end = integrator.find("t_end")) spec.t_end = r.positive(*t_end);
  if (const auto tol = integrator.find("tolerance")) spec.tolerance = r.positive(*tol);
  if (const auto stall = integrator.find("stall")) {
    const Mapping rule(r, *stall, {"window", "rel_change"});
    spec.stall_window = static_cast<long>(
        r.integer(rule.require("window"), 1, 1'000'000'000, "an integer in 1..1000000000"));
    spec.stall_rel_change = r.non_negative(rule.require("rel_change"));
  }
  return spec;
}

QuadratureSpec read_quadrature(const Reader& r, const Mapping& root) {
  QuadratureSpec spec;
  const std::optional<Value> value = root.find("quadrature");
  if (!value) return spec;
  const Mapping quadrature(r, *value, {"tolerance"});
  if (const auto tol = quadrature.find("tolerance")) spec.tolerance = r.positive(*tol);
  return spec;
}

// `output.figure:` (docs/scenario-reference.md, "Figures").
FigureSpec read_figure(const Reader& r, const Value& value) {
  FigureSpec spec;
  const Mapping figure(r, value, {"size", "size_inches", "dpi", "layers", "colour_map", "log_cost", "heat_map"});
  if (const auto dpi = figure.find("dpi")) spec.dpi = r.positive(*dpi);
  if (figure.has("size") && figure.has("size_inches")) r.fail(figure.self(), "give size or size_inches, not both");
  if (const auto size = figure.find("size")) {
    const std::vector<Value> wh = r.sequence(*size, "[width, height] in pixels");
    if (wh.size() != 2) r.fail_got(*size, "[width, height] in pixels");
    spec.width = static_cast<int>(r.integer(wh[0], 16, 16384, "an integer 16..16384"));
    spec.height = static_cast<int>(r.integer(wh[1], 0, 16384, "an integer 0..16384 (0: from the aspect)"));
  }
  if (const auto size = figure.find("size_inches")) {
    const std::vector<Value> wh = r.sequence(*size, "[width, height] in inches");
    if (wh.size() != 2) r.fail_got(*size, "[width, height] in inches");
    const double w = r.positive(wh[0]) * spec.dpi, h = r.non_negative(wh[1]) * spec.dpi;
    if (!(w >= 16 && w <= 16384)) r.fail(*size, "width times dpi must be 16..16384 pixels");
    if (!(h <= 16384)) r.fail(*size, "height times dpi must be at most 16384 pixels");
    spec.width = static_cast<int>(std::lround(w));
    spec.height = static_cast<int>(std::lround(h));
  }
  if (const auto layers = figure.find("layers")) {
    std::vector<std::string_view> names(figure_layer_names().begin(), figure_layer_names().end());
    spec.layers.clear();
    for (const Value& v : r.sequence(*layers, "a list of layer names")) spec.layers.emplace_back(names[r.choice(v, names)]);
  }
  if (const auto map = figure.find("colour_map")) {
    std::vector<std::string_view> names(colour_map_names().begin(), colour_map_names().end());
    spec.colour_map = std::string(names[r.choice(*map, names)]);
  }
  if (const auto log = figure.find("log_cost")) spec.log_cost = r.boolean(*log);
  if (const auto heat = figure.find("heat_map")) spec.heat_map = r.choice(*heat, {"density", "cost"}) == 0 ? "density" : "cost";
  return spec;
}

// `output.animation:`; the file is a plain name in the run directory.
AnimationSpec read_animation(const Reader& r, const Value& value) {
  AnimationSpec spec;
  const Mapping animation(r, value, {"file", "fps", "every", "width"});
  const Value file = animation.require("file");
  spec.file = r.string(file);
  std::string lower = spec.file;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool known = lower.size() > 4 && (lower.ends_with(".mp4") || lower.ends_with(".gif"));
  if (!known || spec.file.find('/') != std::string::npos || spec.file.find('\\') != std::string::npos) {
    r.fail_got(file, "a file name ending in .mp4 or .gif, without a directory");
  }
  if (const auto fps = animation.find("fps")) spec.fps = static_cast<int>(r.integer(*fps, 1, 120, "an integer 1..120"));
  if (const auto every = animation.find("every")) {
    spec.every = static_cast<int>(r.integer(*every, 1, std::numeric_limits<int>::max(), "an integer >= 1"));
  }
  if (const auto width = animation.find("width")) spec.width = static_cast<int>(r.integer(*width, 16, 4096, "an integer 16..4096"));
  return spec;
}

OutputSpec read_output(const Reader& r, const Mapping& root, const std::filesystem::path& source) {
  OutputSpec spec;
  spec.dir = std::filesystem::path("out") / source.stem();
  const std::optional<Value> value = root.find("output");
  if (!value) return spec;
  const Mapping output(r, *value, {"dir", "every", "png", "frames", "checkpoint", "formats", "figure", "animation"});
  if (const auto dir = output.find("dir")) spec.dir = r.string(*dir);
  if (const auto every = output.find("every")) {
    spec.every = static_cast<int>(r.integer(*every, 1, std::numeric_limits<int>::max(),
                                            "an integer >= 1"));
  }
  if (const auto png = output.find("png")) spec.png = r.boolean(*png);
  if (const auto frames = output.find("frames")) spec.frames = r.boolean(*frames);
  if (const auto formats = output.find("formats")) {
    spec.formats.clear();
    for (const Value& v : r.sequence(*formats, "a list of png, svg, pdf")) {
      const std::string_view names[] = {"png", "svg", "pdf"};
      const std::string name(names[r.choice(v, {"png", "svg", "pdf"})]);
      if (std::find(spec.formats.begin(), spec.formats.end(), name) != spec.formats.end()) r.fail(v, "'" + name + "' twice");
      spec.formats.push_back(name);
    }
  }
  if (const auto figure = output.find("figure")) spec.figure = read_figure(r, *figure);
  if (const auto animation = output.find("animation")) spec.animation = read_animation(r, *animation);
  if (const auto checkpoint = output.find("checkpoint")) {
    const Mapping c(r, *checkpoint, {"every", "seconds"});
    if (const auto every = c.find("every")) {
      spec.checkpoint_every = static_cast<long>(r.integer(*every, 1, std::numeric_limits<long>::max(),
                                                          "an integer >= 1"));
    }
    if (const auto seconds = c.find("seconds")) spec.checkpoint_seconds = r.positive(*seconds);
  }
  return spec;
}

// ---- events ------------------------------------------------------------------------------------

// Who is present while the events are read: the ids present, the next arrival's id, and for an
// id that left, the event it left at.
struct Team {
  std::vector<int> left_at;  // per id: the event index it left at, -1 while present
  int present = 0;
};

std::string time_text(double t) {
  std::ostringstream out;
  out << t;
  return out.str();
}

void read_leaves(const Reader& r, const Value& value, std::size_t e, double t, Team& team, EventSpec& ev) {
  for (const Value& item : r.sequence(value, "a list of agent ids [i, ...]")) {
    const long long id = r.integer(item, 0, std::numeric_limits<int>::max(), "an agent id (an integer >= 0)");
    const auto slot = static_cast<std::size_t>(id);
    if (slot >= team.left_at.size()) {
      r.fail(item, "agent " + std::to_string(id) + " does not exist at t = " + time_text(t) + " (ids 0.." +
                       std::to_string(team.left_at.size() - 1) + " so far: the initial agents, then the arrivals)");
    }
    if (team.left_at[slot] >= 0) {
      r.fail(item, "agent " + std::to_string(id) + " has already left (events[" + std::to_string(team.left_at[slot]) +
                       "])");
    }
    team.left_at[slot] = static_cast<int>(e);
    --team.present;
    ev.leave.push_back(static_cast<int>(id));
  }
}

void read_arrivals(const Reader& r, const Value& value, const Region& region, Team& team, EventSpec& ev) {
  for (const Value& item : r.sequence(value, "a list of points [[x, y], ...]")) {
    const Vec2 p = r.point(item);
    if (!region.contains(p)) {
      const bool in_hole = !region.holes().empty() && Region(region.outer(), {}).contains(p);
      r.fail(item, in_hole ? "the arrival lies inside an obstacle (region.holes)" : "the arrival lies outside the region");
    }
    ev.arrive.push_back(p);
    team.left_at.push_back(-1);
    ++team.present;
  }
}

// events: [{t, leave: [ids], arrive: [[x, y], ...]}, ...], times increasing in [0, t_end].
std::vector<EventSpec> read_events(const Reader& r, const Mapping& root, const Scenario& s, const Region& region) {
  std::vector<EventSpec> events;
  const std::optional<Value> value = root.find("events");
  if (!value) return events;
  Team team{std::vector<int>(s.agents.positions.size(), -1), s.num_agents()};
  const std::vector<Value> items = r.sequence(*value, "a list of events [{t, leave, arrive}, ...]");
  for (std::size_t e = 0; e < items.size(); ++e) {
    const Mapping m(r, items[e], {"t", "leave", "arrive"});
    EventSpec ev;
    ev.mark = source_mark(items[e]);
    const Value t = m.require("t");
    ev.t = r.number(t);
    if (!(ev.t >= 0.0 && ev.t <= s.integrator.t_end)) {
      r.fail_got(t, "a time in [0, integrator.t_end = " + time_text(s.integrator.t_end) + "]");
    }
    if (!events.empty() && !(ev.t > events.back().t)) {
      r.fail_got(t, "a time after events[" + std::to_string(e - 1) + "].t = " + time_text(events.back().t));
    }
    if (!m.has("leave") && !m.has("arrive")) r.fail(items[e], "needs leave: [ids] or arrive: [[x, y], ...]");
    if (const auto leave = m.find("leave")) read_leaves(r, *leave, e, ev.t, team, ev);
    if (const auto arrive = m.find("arrive")) read_arrivals(r, *arrive, region, team, ev);
    const int needed = std::max(2, s.order + 1);
    if (team.present < needed) {
      r.fail(items[e], "leaves " + std::to_string(team.present) + " agents at t = " + time_text(ev.t) + ", order " +
                           std::to_string(s.order) + " needs at least " + std::to_string(needed));
    }
    events.push_back(std::move(ev));
  }
  return events;
}

// Where the root node of each YAML document of `text` is, from an event pass that builds no nodes.
// YAML::LoadAll would do, but yaml-cpp 0.7 (Debian 12) loops for ever, allocating, on some
// invalid input such as a lone ',' (yaml-cpp issue #1040, fixed upstream in 0.8): its parser
// returns the same empty document again without consuming the token. A document that starts
// where the previous one did is that case, reported here as the invalid YAML it is.
class DocumentStarts final : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;  ///< each document's first token ('---' or its first node)
  std::vector<YAML::Mark> nodes;   ///< each document's root node (where errors point)
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    nodes.push_back(mark);
    root_seen_ = false;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override {
    node(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& m) {
    if (!root_seen_ && !nodes.empty()) nodes.back() = m;
    root_seen_ = true;
  }
  bool root_seen_ = false;
};

std::vector<YAML::Mark> document_roots(const Reader& r, const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentStarts handler;
  while (parser.HandleNextDocument(handler)) {
    const std::size_t n = handler.starts.size();
    if (n >= 2 && handler.starts[n - 1].pos == handler.starts[n - 2].pos) {
      const YAML::Mark& at = handler.starts[n - 1];
      const auto pos = static_cast<std::size_t>(at.pos);
      const unsigned char c = pos < text.size() ? static_cast<unsigned char>(text[pos]) : 0;
      r.fail(at, std::isprint(c) ? std::string("invalid YAML: unexpected '") + static_cast<char>(c) + "'"
                                 : std::string("invalid YAML: unexpected character"));
    }
  }
  return handler.nodes;
}

// The dotted key's parts; empty if it is not a dotted path of names.
std::vector<std::string> key_parts(std::string_view key) {
  std::vector<std::string> parts(1);
  for (char c : key) {
    if (c == '.') {
      if (parts.back().empty()) return {};
      parts.emplace_back();
    } else if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
      parts.back() += c;
    } else {
      return {};
    }
  }
  if (parts.back().empty()) return {};
  return parts;
}

// The entry of the sequence `node` (at `path`) that the key part `part` numbers.
YAML::Node sequence_entry(const YAML::Node& node, const std::string& part, const std::string& path,
                          const Override& o) {
  std::size_t i = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), i);
  if (ec != std::errc() || end != part.data() + part.size() || i >= node.size()) {
    throw ScenarioError(o.origin, o.key + ": " + path + " is a sequence of " + std::to_string(node.size()) +
                                      ", so '" + part + "' is not an index of it (0.." +
                                      std::to_string(node.size()) + " exclusive)");
  }
  return node[i];
}

// Puts the override's value at its key in `document`, making the mappings on the way; a numeric
// part indexes a sequence (`density.components.0.weight`).
void apply_override(Reader& r, YAML::Node& document, const Override& o) {
  const std::vector<std::string> parts = key_parts(o.key);
  if (parts.empty()) {
    throw ScenarioError(o.origin, "the key must be a dotted path of names such as controller.gain (got '" +
                                      o.key + "')");
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(o.origin, o.key + ": invalid YAML value: " + e.msg);
  }
  YAML::Node node;
  node.reset(document);  // reset, not =: assigning a Node would overwrite the node it refers to
  std::string path;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string parent = i == 0 ? std::string("the scenario") : path;
    path = child_path(path, parts[i]);
    const bool last = i + 1 == parts.size();
    if (node.IsSequence()) {
      YAML::Node entry = sequence_entry(node, parts[i], parent, o);
      if (last) {
        entry = value;  // writes through to the sequence's entry
        r.add_override(value, &o.origin);
        return;
      }
      node.reset(entry);
      continue;
    }
    if (!node.IsMap()) {
      throw ScenarioError(o.origin, o.key + ": " + parent + " is not a mapping, so it has no key " + parts[i]);
    }
    if (last) break;
    if (!node[parts[i]] || node[parts[i]].IsNull()) {
      // A mapping made on the way belongs to the override (its mistakes are located there).
      YAML::Node made(YAML::NodeType::Map);
      node[parts[i]] = made;
      r.add_override(made, &o.origin);
    }
    YAML::Node next = node[parts[i]];
    if (!next.IsMap() && !next.IsSequence()) {
      throw ScenarioError(o.origin, o.key + ": " + path + " is not a mapping (got " + describe(next) + ")");
    }
    node.reset(next);
  }
  node[parts.back()] = value;
  r.add_override(value, &o.origin);
}

}  // namespace

Scenario parse_scenario(std::string_view yaml, const std::filesystem::path& file) {
  return parse_scenario(yaml, file, {});
}

Scenario parse_scenario(std::string_view yaml, const std::filesystem::path& file,
                        const std::vector<Override>& overrides) {
  Reader r(file.string(), file.parent_path());
  const std::string text(yaml);
  YAML::Node document;
  try {
    const std::vector<YAML::Mark> roots = document_roots(r, text);
    if (roots.size() > 1) {
      r.fail(roots[1], "expected one YAML document (got " + std::to_string(roots.size()) + ")");
    }
    if (!roots.empty()) document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    r.fail(e.mark, "invalid YAML: " + e.msg);
  }
  if (!document || document.IsNull()) {
    r.fail(YAML::Mark::null_mark(),
           "empty scenario (expected a mapping with keys region, order, agents)");
  }
  for (const Override& o : overrides) apply_override(r, document, o);
  const Mapping root(r, Value{document, "", document.Mark()},
                     {"region", "order", "agents", "density", "cost", "controller", "integrator",
                      "quadrature", "output", "events"});

  Scenario s;
  s.source = file;
  read_region(r, root, s);
  const Region region = s.region_shape();
  s.agents = read_agents(r, root, region);
  const long long n = static_cast<long long>(s.agents.positions.size());
  s.order = static_cast<int>(
      r.integer(root.require("order"), 1, n - 1, "an integer in 1.." + std::to_string(n - 1)));
  s.density = read_density(r, root, s.region);
  s.cost = read_cost(r, root, s.order);
  s.controller = read_controller(r, root);
  s.integrator = read_integrator(r, root);
  s.quadrature = read_quadrature(r, root);
  s.output = read_output(r, root, file);
  s.events = read_events(r, root, s, region);
  s.overrides = overrides;
  return s;
}

Scenario load_scenario(const std::filesystem::path& file) { return load_scenario(file, {}); }

Scenario load_scenario(const std::filesystem::path& file, const std::vector<Override>& overrides) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw IoError(name, "cannot read: is a directory");
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(name.c_str(), "rb"), &std::fclose);
  if (!in) throw IoError(name, std::string("cannot read: ") + std::strerror(errno));
  std::string content;
  char buffer[1 << 16];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, in.get())) > 0) content.append(buffer, got);
  if (std::ferror(in.get())) throw IoError(name, std::string("cannot read: ") + std::strerror(errno));
  return parse_scenario(content, file, overrides);
}

}  // namespace hovcov::io
