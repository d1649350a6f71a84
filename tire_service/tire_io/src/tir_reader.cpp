#include "deckhand/tire_io/tir_reader.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "deckhand/config/decimal.hpp"
#include "deckhand/tire_io/tire_file_error.hpp"

namespace deckhand::tire_io {
namespace {

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i])))
      return false;
  }
  return true;
}

std::string trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

bool is_key(std::string_view k) {
  if (k.empty() || !(std::isalpha(static_cast<unsigned char>(k[0])) || k[0] == '_')) return false;
  for (char c : k) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

// A decimal number (config/decimal.hpp): no 'nan', 'inf', hex or trailing text.
bool parse_double(const std::string& s, double& out) {
  return config::parse_decimal(s, out) == config::DecimalStatus::kOk;
}

// A table row: whitespace-separated numbers only.
bool is_number_row(const std::string& s) {
  std::istringstream is(s);
  std::string tok;
  bool any = false;
  while (is >> tok) {
    double v = 0.0;
    if (!parse_double(tok, v)) return false;
    any = true;
  }
  return any;
}

}  // namespace

TirFile TirFile::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TireFileError(path, 0, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

TirFile TirFile::parse(const std::string& text, const std::string& file_name) {
  TirFile f;
  f.file_name_ = file_name;
  std::istringstream in(text);
  std::string raw;
  int line_no = 0;
  // Upper-cased names -> first line, for the duplicate checks (linear in the file length).
  std::unordered_map<std::string, int> section_lines;
  std::unordered_map<std::string, int> key_lines;  // of the current section
  while (std::getline(in, raw)) {
    ++line_no;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '$' || line[0] == '!') continue;
    if (line[0] == '[') {
      const auto close = line.find(']');
      const std::string rest = close == std::string::npos ? std::string() : trim(line.substr(close + 1));
      if (close == std::string::npos || (!rest.empty() && rest[0] != '$' && rest[0] != '!'))
        throw TireFileError(file_name, line_no, "", "malformed section header '" + line + "'");
      const std::string name = trim(line.substr(1, close - 1));
      if (!is_key(name)) throw TireFileError(file_name, line_no, "", "malformed section name '" + name + "'");
      const auto [it, fresh] = section_lines.emplace(upper(name), line_no);
      if (!fresh)
        throw TireFileError(file_name, line_no, name, "duplicate section (first at line " + std::to_string(it->second) + ")");
      key_lines.clear();
      f.sections_.push_back(TirSection{name, line_no, {}, {}});
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos) {
      if (!f.sections_.empty() && (line[0] == '{' || is_number_row(line))) {
        f.sections_.back().table_lines.push_back(line);
        continue;
      }
      throw TireFileError(file_name, line_no, "", "malformed line (expected KEY = value): '" + line + "'");
    }
    const std::string key = trim(line.substr(0, eq));
    if (!is_key(key)) throw TireFileError(file_name, line_no, key, "malformed key in '" + line + "'");
    if (f.sections_.empty()) throw TireFileError(file_name, line_no, key, "entry outside any [SECTION]");
    std::string rest = trim(line.substr(eq + 1));
    TirEntry e;
    e.key = key;
    e.line = line_no;
    if (!rest.empty() && (rest[0] == '\'' || rest[0] == '"')) {
      const auto close = rest.find(rest[0], 1);
      if (close == std::string::npos) throw TireFileError(file_name, line_no, key, "unterminated quoted string");
      const std::string after = trim(rest.substr(close + 1));
      if (!after.empty() && after[0] != '$' && after[0] != '!')
        throw TireFileError(file_name, line_no, key, "unexpected text after quoted string: '" + after + "'");
      e.value = trim(rest.substr(1, close - 1));
      e.quoted = true;
    } else {
      const auto comment = rest.find('$');
      e.value = trim(rest.substr(0, comment));
      if (e.value.empty()) throw TireFileError(file_name, line_no, key, "missing value");
      if (e.value.find_first_of(" \t") != std::string::npos)
        throw TireFileError(file_name, line_no, key, "malformed value '" + e.value + "'");
    }
    TirSection& sec = f.sections_.back();
    const auto [it, fresh] = key_lines.emplace(upper(key), line_no);
    if (!fresh)
      throw TireFileError(file_name, line_no, key,
                          "duplicate key in [" + sec.name + "] (first at line " + std::to_string(it->second) + ")");
    sec.entries.push_back(std::move(e));
  }
  return f;
}

const TirSection* TirFile::section(std::string_view name) const {
  for (const auto& s : sections_) {
    if (iequals(s.name, name)) return &s;
  }
  return nullptr;
}

const TirEntry* TirFile::find(std::string_view section_name, std::string_view key) const {
  const TirSection* s = section(section_name);
  if (s == nullptr) return nullptr;
  for (const auto& e : s->entries) {
    if (iequals(e.key, key)) return &e;
  }
  return nullptr;
}

const TirEntry* TirFile::find_any(std::string_view key) const {
  for (const auto& s : sections_) {
    for (const auto& e : s.entries) {
      if (iequals(e.key, key)) return &e;
    }
  }
  return nullptr;
}

double TirFile::number(const TirEntry& entry) const {
  double v = 0.0;
  const config::DecimalStatus st = entry.quoted ? config::DecimalStatus::kNotANumber : config::parse_decimal(entry.value, v);
  if (st == config::DecimalStatus::kOutOfRange)
    throw TireFileError(file_name_, entry.line, entry.key, "'" + entry.value + "' is beyond the range of a double");
  if (st != config::DecimalStatus::kOk)
    throw TireFileError(file_name_, entry.line, entry.key, "expected a number, got '" + entry.value + "'");
  return v;
}

std::optional<double> TirFile::optional_number(std::string_view section_name, std::string_view key) const {
  const TirEntry* e = find(section_name, key);
  if (e == nullptr) return std::nullopt;
  return number(*e);
}

double TirFile::required_number(std::string_view section_name, std::string_view key) const {
  const TirEntry* e = find(section_name, key);
  if (e == nullptr)
    throw TireFileError(file_name_, 0, std::string(key),
                        "required key missing from [" + std::string(section_name) + "]");
  return number(*e);
}

}  // namespace deckhand::tire_io
