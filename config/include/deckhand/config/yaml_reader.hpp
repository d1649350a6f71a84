// Strict reading of YAML configuration files (vehicles, tires, scenarios, sidecars).
// A YamlMap wraps one mapping node: every key must be read exactly once (required or
// optional); finish() then rejects the keys nobody asked for. Every error is a
// ConfigError naming the file, the line and the dotted key path. A missing key that is
// present in another unit (same name up to the unit suffix, e.g. 'heading_rad' for
// 'heading_deg') is reported with that hint. Loading refuses a document with a repeated
// key in any mapping (YAML says keys are unique; yaml-cpp would keep the first silently),
// a mapping key that is not a plain scalar, and documents whose aliases expand beyond
// kMaxYamlNodes nodes. Numbers read with a Quantity must also lie in its plausible range
// (plausible.hpp); the error then states that range.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "deckhand/config/plausible.hpp"

namespace deckhand::config {

// Largest number of nodes a configuration document may have, counting each use of an
// alias again (a 'billion laughs' document expands exponentially).
constexpr std::size_t kMaxYamlNodes = 1000000;

class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& key, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

// Allowed range of a number (inclusive unless told otherwise).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
  static Range between(double lo, double hi) { return {lo, hi, false}; }
};

class YamlMap {
 public:
  // Loads `path` and returns its top-level mapping.
  static YamlMap load_file(const std::string& path);
  // Same from text in memory; `file_name` names it in errors.
  static YamlMap parse(const std::string& text, const std::string& file_name);
  // `node` must be a mapping (ConfigError at its line otherwise); `path` is its dotted key.
  YamlMap(YAML::Node node, std::string file, std::string path);

  bool has(const std::string& key) const;
  // The keys of this mapping, in file order (for maps whose keys are names, e.g. effects).
  std::vector<std::string> keys() const;
  double number(const std::string& key, Range range = {});
  double number_or(const std::string& key, double fallback, Range range = {});
  // With the plausible range of `q` checked as well as `range`.
  double number(const std::string& key, Quantity q, Range range = {});
  double number_or(const std::string& key, double fallback, Quantity q, Range range = {});
  bool boolean(const std::string& key);
  bool boolean_or(const std::string& key, bool fallback);
  std::string string(const std::string& key);
  std::string string_or(const std::string& key, const std::string& fallback);
  std::vector<double> numbers(const std::string& key, Range range = {});
  std::vector<double> numbers(const std::string& key, Quantity q, Range range = {});
  std::vector<std::string> strings(const std::string& key);
  YamlMap map(const std::string& key);
  // Sequence of mappings (e.g. waypoints).
  std::vector<YamlMap> maps(const std::string& key);
  // Raw node of a required key (marked as read), for values of a shape of their own
  // (e.g. a number or a mapping); convert its scalars with number_at.
  YAML::Node node(const std::string& key);
  // A scalar node under this map as a finite number in `range`; errors at the node's line
  // with key_path(key).
  double number_at(const YAML::Node& n, const std::string& key, Range range = {}) const;
  double number_at(const YAML::Node& n, const std::string& key, Quantity q, Range range = {}) const;

  // Raises ConfigError for the first key that was never read.
  void finish() const;

  const std::string& file() const { return file_; }
  // Error at this map's node (or at `key` if given).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // Error at node `n` (its line), named key_path(key).
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& key, const std::string& what) const;
  // Dotted path of `key` in this file ("" gives this map's own path).
  std::string key_path(const std::string& key) const;

 private:
  YAML::Node get(const std::string& key) const;  // throws if missing (with the other-unit hint)
  int line_of(const std::string& key) const;
  static YamlMap from_root(const YAML::Node& root, const std::string& file);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> read_;
};

}  // namespace deckhand::config
