// TopicFilter: which topics a recording (or a replay) takes, by name pattern.
//
// Patterns are shell-style globs: `*` any run of characters, `?` one character, anything
// else literal; a pattern matches a topic when it matches the whole name
// ("deckhand/VehicleState") or the name without the "deckhand/" prefix ("VehicleState"), so
// `--topics 'Vehicle*,TireForces'` and `--topics 'deckhand/*'` both work. A topic is selected
// when it matches an include pattern (no include pattern: every topic) and no exclude pattern.
#pragma once

#include <string>
#include <vector>

namespace deckhand::record {

// Whether `pattern` (glob) matches all of `text`.
bool glob_match(const std::string& pattern, const std::string& text);

struct TopicFilter {
  std::vector<std::string> include;  // empty: every topic
  std::vector<std::string> exclude;

  bool selects(const std::string& topic) const;
  // "every topic", or the patterns, for messages.
  std::string describe() const;
};

// Splits "a,b , c" into {"a","b","c"} (empty items dropped).
std::vector<std::string> split_patterns(const std::string& list);

}  // namespace deckhand::record
