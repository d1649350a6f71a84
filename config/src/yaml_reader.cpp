#include "deckhand/config/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace deckhand::config {

ConfigError::ConfigError(const std::string& file, int line, const std::string& key,
                         const std::string& what)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                         (key.empty() ? std::string() : ": " + key) + ": " + what),
      file_(file), line_(line), key_(key), reason_(what) {}

namespace {

std::string dotted(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// Every mapping in the document: plain scalar keys, each once. Counts nodes (aliases
// again at each use) against kMaxYamlNodes.
void check_keys(const YAML::Node& n, const std::string& file, const std::string& path, std::size_t& budget) {
  if (budget == 0) {
    throw ConfigError(file, n.Mark().line + 1, path,
                      "document too large: more than " + std::to_string(kMaxYamlNodes) +
                          " nodes (aliases are counted at every use)");
  }
  --budget;
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) check_keys(n[i], file, path + "[" + std::to_string(i) + "]", budget);
    return;
  }
  if (!n.IsMap()) return;
  std::unordered_map<std::string, int> seen;  // key -> line
  for (const auto& kv : n) {
    const int line = kv.first.Mark().line + 1;
    if (!kv.first.IsScalar()) throw ConfigError(file, line, path, "a mapping key must be a plain name");
    const std::string k = kv.first.Scalar();
    const auto [it, fresh] = seen.emplace(k, line);
    if (!fresh) {
      throw ConfigError(file, line, dotted(path, k), "duplicate key (first at line " + std::to_string(it->second) + ")");
    }
    check_keys(kv.second, file, dotted(path, k), budget);
  }
}

}  // namespace

YamlMap YamlMap::from_root(const YAML::Node& root, const std::string& file) {
  if (!root.IsMap()) throw ConfigError(file, 1, "", "expected a mapping of keys at the top level");
  std::size_t budget = kMaxYamlNodes;
  check_keys(root, file, "", budget);
  return YamlMap(root, file, "");
}

YamlMap YamlMap::load_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw ConfigError(path, 0, "", "not a regular file");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path, 0, "", "cannot open file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML error: " + e.msg);
  }
  return from_root(root, path);
}

YamlMap YamlMap::parse(const std::string& text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file_name, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_name, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML error: " + e.msg);
  }
  return from_root(root, file_name);
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  if (!node_.IsMap()) fail_at(node_, "", "expected a mapping");
}

std::string YamlMap::key_path(const std::string& key) const {
  if (key.empty()) return path_.empty() ? "(top level)" : path_;
  return path_.empty() ? key : path_ + "." + key;
}

int YamlMap::line_of(const std::string& key) const {
  if (!key.empty() && node_[key]) return node_[key].Mark().line + 1;
  return node_.Mark().line >= 0 ? node_.Mark().line + 1 : 0;
}

void YamlMap::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(file_, line_of(key), key_path(key), what);
}

void YamlMap::fail_at(const YAML::Node& n, const std::string& key, const std::string& what) const {
  const int line = n.Mark().is_null() ? line_of("") : n.Mark().line + 1;
  throw ConfigError(file_, line, key_path(key), what);
}

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.Scalar());
  return out;
}

namespace {

// Longest unit suffix dropped when looking for the same quantity in another unit:
// up to three '_' segments (e.g. _N_per_m).
constexpr int kMaxUnitSegments = 3;

// A key of `map` that is `key` in another unit: the same name once the last one to
// kMaxUnitSegments '_' segments are dropped, followed by a single other segment
// (e.g. 'heading_rad' for 'heading_deg', 'trail_ft' for 'trail_m'). Empty if none.
std::string same_quantity_other_unit(const YAML::Node& map, const std::string& key) {
  std::string stem = key;
  for (int drop = 0; drop < kMaxUnitSegments; ++drop) {
    const auto cut = stem.rfind('_');
    if (cut == std::string::npos || cut == 0) break;
    stem.erase(cut);
    for (const auto& kv : map) {
      const std::string k = kv.first.Scalar();
      if (k != key && k.rfind(stem + "_", 0) == 0 && k.find('_', stem.size() + 1) == std::string::npos) return k;
    }
  }
  return "";
}

}  // namespace

YAML::Node YamlMap::get(const std::string& key) const {
  const YAML::Node n = node_[key];
  if (!n) {
    const std::string other = same_quantity_other_unit(node_, key);
    const std::string hint =
        other.empty() ? "" : " (found '" + other + "': give the value as '" + key + "', in that unit)";
    throw ConfigError(file_, line_of(""), key_path(key), "missing key" + hint);
  }
  return n;
}

YAML::Node YamlMap::node(const std::string& key) {
  const YAML::Node n = get(key);
  read_.push_back(key);
  return n;
}

double YamlMap::number_at(const YAML::Node& n, const std::string& key, Range r) const {
  if (!n.IsScalar()) fail_at(n, key, "expected a number");
  const std::string s = n.Scalar();
  std::string low = s;
  std::transform(low.begin(), low.end(), low.begin(), [](unsigned char c) { return std::tolower(c); });
  if (low == ".nan" || low == "nan" || low.find("inf") != std::string::npos) {
    fail_at(n, key, "'" + s + "' is not a finite number");
  }
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(n, key, "expected a number, got '" + s + "'");
  }
  if (!std::isfinite(v)) fail_at(n, key, "'" + s + "' is not a finite number");
  const bool below = r.min_exclusive ? !(v > r.min) : v < r.min;
  if (below || v > r.max) {
    std::ostringstream os;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const char* rule = r.min_exclusive ? "must be positive" : "must not be negative";
    if (r.min == 0.0 && r.max == kInf) os << rule << ", got " << v << " (";
    os << "value " << v << " out of range " << (r.min_exclusive ? "(" : "[") << r.min << ", " << r.max << "]";
    if (r.min == 0.0 && r.max == kInf) os << ")";
    fail_at(n, key, os.str());
  }
  return v;
}

double YamlMap::number_at(const YAML::Node& n, const std::string& key, Quantity q, Range r) const {
  const double v = number_at(n, key, r);
  if (const auto bad = check(q, v)) fail_at(n, key, describe(*bad));
  return v;
}

double YamlMap::number(const std::string& key, Range range) { return number_at(node(key), key, range); }

double YamlMap::number(const std::string& key, Quantity q, Range range) {
  return number_at(node(key), key, q, range);
}

double YamlMap::number_or(const std::string& key, double fallback, Quantity q, Range range) {
  return has(key) ? number(key, q, range) : fallback;
}

double YamlMap::number_or(const std::string& key, double fallback, Range range) {
  return has(key) ? number(key, range) : fallback;
}

bool YamlMap::boolean(const std::string& key) {
  const YAML::Node n = get(key);
  read_.push_back(key);
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false");
  }
}

bool YamlMap::boolean_or(const std::string& key, bool fallback) {
  return has(key) ? boolean(key) : fallback;
}

std::string YamlMap::string(const std::string& key) {
  const YAML::Node n = get(key);
  read_.push_back(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::string YamlMap::string_or(const std::string& key, const std::string& fallback) {
  return has(key) ? string(key) : fallback;
}

std::vector<double> YamlMap::numbers(const std::string& key, Range range) {
  const YAML::Node n = node(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) out.push_back(number_at(n[i], key + "[" + std::to_string(i) + "]", range));
  return out;
}

std::vector<double> YamlMap::numbers(const std::string& key, Quantity q, Range range) {
  const YAML::Node n = node(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(number_at(n[i], key + "[" + std::to_string(i) + "]", q, range));
  }
  return out;
}

std::vector<std::string> YamlMap::strings(const std::string& key) {
  const YAML::Node n = get(key);
  read_.push_back(key);
  if (!n.IsSequence()) fail(key, "expected a list of strings");
  std::vector<std::string> out;
  for (const auto& e : n) {
    if (!e.IsScalar()) fail(key, "expected a list of strings");
    out.push_back(e.Scalar());
  }
  return out;
}

YamlMap YamlMap::map(const std::string& key) {
  const YAML::Node n = get(key);
  read_.push_back(key);
  if (!n.IsMap()) fail(key, "expected a mapping");
  return YamlMap(n, file_, key_path(key));
}

std::vector<YamlMap> YamlMap::maps(const std::string& key) {
  const YAML::Node n = get(key);
  read_.push_back(key);
  if (!n.IsSequence()) fail(key, "expected a list");
  std::vector<YamlMap> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) fail(key, "entry " + std::to_string(i) + " is not a mapping");
    out.emplace_back(n[i], file_, key_path(key) + "[" + std::to_string(i) + "]");  // checked: a mapping
  }
  return out;
}

void YamlMap::finish() const {
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (std::find(read_.begin(), read_.end(), k) == read_.end()) {
      throw ConfigError(file_, kv.first.Mark().line + 1, key_path(k), "unknown key");
    }
  }
}

}  // namespace deckhand::config
