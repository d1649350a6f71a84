#include "deckhand/tire_io/tir_reader.hpp"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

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

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

bool is_key(std::string_view k) {
  if (k.empty() || !(std::isalpha(static_cast<unsigned char>(k[0])) || k[0] == '_')) return false;
  for (char c : k) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// A table row: whitespace-separated decimal numbers only (config/decimal.hpp: no 'nan',
// 'inf', hex or trailing text).
bool is_number_row(std::string_view s) {
  bool any = false;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    const std::size_t b = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (b == i) break;
    double v = 0.0;
    if (config::parse_decimal(s.substr(b, i - b), v) != config::DecimalStatus::kOk) return false;
    any = true;
  }
  return any;
}

// FNV-1a of the upper-cased name, then a splitmix64 finaliser so that the low bits the
// table uses depend on every byte.
std::uint64_t upper_hash(std::string_view s) {
  std::uint64_t h = 14695981039346656037ull;
  for (char c : s) {
    h ^= static_cast<unsigned char>(std::toupper(static_cast<unsigned char>(c)));
    h *= 1099511628211ull;
  }
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

// Case-insensitive set of the names seen so far (section names, or the keys of one
// section), holding indices into the caller's list instead of copies of the names. One
// flat open-addressing array: N insertions cost O(N) time with one allocation per
// doubling, and reset() is O(1) however large the set was (a per-section
// std::unordered_map::clear() clears every bucket, which made a file with one large
// section and many small ones quadratic).
class NameSet {
 public:
  NameSet() { reset(); }
  void reset() {
    slots_.assign(kInitialSlots, Slot{});
    size_ = 0;
  }
  // Stores `index` under `name` and returns nullopt, or returns the index already stored
  // under an equal name; name_of(i) gives the name of index i.
  template <class NameOf>
  std::optional<std::size_t> insert(std::string_view name, std::size_t index, const NameOf& name_of) {
    if (2 * (size_ + 1) > slots_.size()) grow();
    const std::uint64_t h = upper_hash(name);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = static_cast<std::size_t>(h) & mask;; i = (i + 1) & mask) {
      Slot& s = slots_[i];
      if (s.index_plus_1 == 0) {
        s = Slot{h, index + 1};
        ++size_;
        return std::nullopt;
      }
      if (s.hash == h && iequals(name_of(s.index_plus_1 - 1), name)) return s.index_plus_1 - 1;
    }
  }

 private:
  struct Slot {
    std::uint64_t hash = 0;
    std::size_t index_plus_1 = 0;  // 0: empty
  };
  static constexpr std::size_t kInitialSlots = 16;  // a power of two

  void grow() {
    std::vector<Slot> bigger(2 * slots_.size());
    const std::size_t mask = bigger.size() - 1;
    for (const Slot& s : slots_) {
      if (s.index_plus_1 == 0) continue;
      std::size_t i = static_cast<std::size_t>(s.hash) & mask;
      while (bigger[i].index_plus_1 != 0) i = (i + 1) & mask;
      bigger[i] = s;
    }
    slots_.swap(bigger);
  }

  std::vector<Slot> slots_;
  std::size_t size_ = 0;
};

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
  // Lines are views into `text`: only what is kept (names, values, table rows) is copied.
  const std::string_view all(text);
  NameSet sections;  // duplicate checks, linear in the file length
  NameSet keys;      // of the current section
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < all.size()) {
    const std::size_t nl = all.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? all.size() : nl;
    const std::string_view line = trim(all.substr(pos, end - pos));  // also drops a '\r'
    pos = end + 1;
    ++line_no;
    if (line.empty() || line[0] == '$' || line[0] == '!') continue;
    if (line[0] == '[') {
      const auto close = line.find(']');
      const std::string_view rest = close == std::string_view::npos ? std::string_view() : trim(line.substr(close + 1));
      if (close == std::string_view::npos || (!rest.empty() && rest[0] != '$' && rest[0] != '!'))
        throw TireFileError(file_name, line_no, "", "malformed section header '" + std::string(line) + "'");
      const std::string_view name = trim(line.substr(1, close - 1));
      if (!is_key(name))
        throw TireFileError(file_name, line_no, "", "malformed section name '" + std::string(name) + "'");
      const auto first = sections.insert(name, f.sections_.size(),
                                         [&](std::size_t i) { return std::string_view(f.sections_[i].name); });
      if (first)
        throw TireFileError(file_name, line_no, std::string(name),
                            "duplicate section (first at line " + std::to_string(f.sections_[*first].line) + ")");
      keys.reset();
      f.sections_.push_back(TirSection{std::string(name), line_no, {}, {}});
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) {
      if (!f.sections_.empty() && (line[0] == '{' || is_number_row(line))) {
        f.sections_.back().table_lines.emplace_back(line);
        continue;
      }
      throw TireFileError(file_name, line_no, "", "malformed line (expected KEY = value): '" + std::string(line) + "'");
    }
    std::string key(trim(line.substr(0, eq)));
    if (!is_key(key)) throw TireFileError(file_name, line_no, key, "malformed key in '" + std::string(line) + "'");
    if (f.sections_.empty()) throw TireFileError(file_name, line_no, key, "entry outside any [SECTION]");
    const std::string_view rest = trim(line.substr(eq + 1));
    TirEntry e;
    e.line = line_no;
    if (!rest.empty() && (rest[0] == '\'' || rest[0] == '"')) {
      const auto close = rest.find(rest[0], 1);
      if (close == std::string_view::npos) throw TireFileError(file_name, line_no, key, "unterminated quoted string");
      const std::string_view after = trim(rest.substr(close + 1));
      if (!after.empty() && after[0] != '$' && after[0] != '!')
        throw TireFileError(file_name, line_no, key, "unexpected text after quoted string: '" + std::string(after) + "'");
      e.value = std::string(trim(rest.substr(1, close - 1)));
      e.quoted = true;
    } else {
      const std::string_view value = trim(rest.substr(0, rest.find('$')));
      if (value.empty()) throw TireFileError(file_name, line_no, key, "missing value");
      if (value.find_first_of(" \t") != std::string_view::npos)
        throw TireFileError(file_name, line_no, key, "malformed value '" + std::string(value) + "'");
      e.value = std::string(value);
    }
    TirSection& sec = f.sections_.back();
    const auto first =
        keys.insert(key, sec.entries.size(), [&](std::size_t i) { return std::string_view(sec.entries[i].key); });
    if (first)
      throw TireFileError(file_name, line_no, key,
                          "duplicate key in [" + sec.name + "] (first at line " +
                              std::to_string(sec.entries[*first].line) + ")");
    e.key = std::move(key);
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
