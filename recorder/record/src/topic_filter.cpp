#include "deckhand/record/topic_filter.hpp"

#include <sstream>

namespace deckhand::record {
namespace {

constexpr const char* kPrefix = "deckhand/";

bool matches_name(const std::string& pattern, const std::string& topic) {
  if (glob_match(pattern, topic)) return true;
  const std::string prefix = kPrefix;
  return topic.compare(0, prefix.size(), prefix) == 0 && glob_match(pattern, topic.substr(prefix.size()));
}

}  // namespace

bool glob_match(const std::string& pattern, const std::string& text) {
  // Iterative glob with one backtracking point (the last `*`): linear in practice.
  std::size_t p = 0, t = 0, star = std::string::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool TopicFilter::selects(const std::string& topic) const {
  bool in = include.empty();
  for (const auto& p : include) in = in || matches_name(p, topic);
  if (!in) return false;
  for (const auto& p : exclude) {
    if (matches_name(p, topic)) return false;
  }
  return true;
}

std::string TopicFilter::describe() const {
  std::ostringstream os;
  if (include.empty()) os << "every topic";
  for (std::size_t i = 0; i < include.size(); ++i) os << (i ? "," : "") << include[i];
  if (!exclude.empty()) {
    os << " except ";
    for (std::size_t i = 0; i < exclude.size(); ++i) os << (i ? "," : "") << exclude[i];
  }
  return os.str();
}

std::vector<std::string> split_patterns(const std::string& list) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(list);
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    const auto e = item.find_last_not_of(" \t");
    if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
  }
  return out;
}

}  // namespace deckhand::record
