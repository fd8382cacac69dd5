// Strict reading of YAML maps: every value is checked for type and range, every error
// names the file, the line and the dotted key path, and keys that nobody read are
// reported as unknown.
#pragma once

#include "core/types.hpp"
#include "yaml/case_error.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace df {

// Where the text came from, to word messages.
struct YamlSource {
  std::string file;
  std::set<std::string> overridden;  // dotted paths set on the command line

  // "case.yaml:12: numerics.cfl: " (or "... (set on the command line)")
  std::string locate(const YAML::Node& node, const std::string& path) const;
  [[noreturn]] void fail(const YAML::Node& node, const std::string& path, const std::string& what) const;
};

struct Range {
  std::optional<Real> min;  // inclusive unless min_open
  std::optional<Real> max;
  bool min_open = false;
  bool max_open = false;

  static Range positive() { return {0.0, std::nullopt, true, false}; }
  static Range non_negative() { return {0.0, std::nullopt, false, false}; }
  static Range between(Real a, Real b) { return {a, b, false, false}; }      // [a, b]
  static Range closed_open(Real a, Real b) { return {a, b, false, true}; }   // [a, b)
  static Range open_closed(Real a, Real b) { return {a, b, true, false}; }   // (a, b]
  static Range open(Real a, Real b) { return {a, b, true, true}; }           // (a, b)
  static Range at_least(Real a) { return {a, std::nullopt, false, false}; }  // [a, inf)
};

class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string path, const YamlSource& src);

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const YamlSource& source() const { return src_; }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  // The raw child (marks the key as read). Fails if missing and required.
  YAML::Node child(const std::string& key, bool required = true);
  YamlMap map(const std::string& key);
  // An optional section: its map when the key is there, nothing when it is not; the key
  // counts as known either way (it is listed in "unknown key" messages).
  std::optional<YamlMap> optional_map(const std::string& key);

  Real real(const std::string& key, std::optional<Real> fallback = std::nullopt, Range range = {});
  int integer(const std::string& key, std::optional<int> fallback = std::nullopt, Range range = {});
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  // A point or vector of `dimension` components; a 2-D case may also give [x, y, z],
  // whose y is dropped (so one case file serves both dimensions).
  Vec3 vector(const std::string& key, int dimension, std::optional<Vec3> fallback = std::nullopt);
  // Exactly two numbers (not a spatial vector): [width, height], [y_min, y_max].
  std::array<Real, 2> pair(const std::string& key, std::optional<std::array<Real, 2>> fallback = std::nullopt);

  template <class E>
  E choice(const std::string& key, const std::vector<std::pair<std::string, E>>& options,
           std::optional<E> fallback = std::nullopt) {
    if (!has(key) && fallback) {
      used_.insert(key);
      return *fallback;
    }
    const std::string word = text(key);
    for (const auto& [name, value] : options)
      if (name == word) return value;
    std::string known;
    for (const auto& [name, value] : options) known += (known.empty() ? "" : ", ") + name;
    src_.fail(std::as_const(node_)[key], key_path(key),
              "unknown choice '" + word + "' (expected one of: " + known + ")");
  }

  // Reports the first key that was never read. Call once all keys are read.
  void finish() const;

  // A value that was read but is wrong for a reason only the caller knows.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  YAML::Node checked(const std::string& key, bool required);

  YAML::Node node_;
  std::string path_;
  const YamlSource& src_;
  std::set<std::string> used_;
};

// Fails on the first map in the tree that gives a key twice, naming both lines (yaml-cpp
// keeps both pairs and reads the first, so a repeated key would silently lose a value),
// or on nesting deeper than 64 levels (a recursive alias).
void check_duplicate_keys(const YAML::Node& root, const YamlSource& src);

// Reads a scalar node as a finite number, or fails naming the path.
Real yaml_real(const YAML::Node& n, const std::string& path, const YamlSource& src);

// Checks `value` against `range`, or fails naming the path.
void check_range(Real value, const Range& range, const YAML::Node& n, const std::string& path, const YamlSource& src);

}  // namespace df
