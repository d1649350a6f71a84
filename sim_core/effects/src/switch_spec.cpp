#include "deckhand/sim_core/effects/switch_spec.hpp"

#include <cctype>
#include <map>
#include <sstream>

#include "deckhand/sim_core/effects/effect_registry.hpp"

namespace deckhand::sim_core {

std::optional<std::string> switch_spec_problem(const std::string& spec) {
  std::map<std::string, std::string> seen;  // effect -> the item that switched it
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    std::string t;
    for (char c : item) {
      if (!std::isspace(static_cast<unsigned char>(c))) t += c;
    }
    if (t.empty()) continue;
    const std::string name = (t[0] == '+' || t[0] == '-') ? t.substr(1) : t;
    if (name.empty()) return "'" + t + "' names no effect";
    if (find_effect(name) == nullptr) {
      std::string known;
      for (const Effect* e : effect_registry()) known += (known.empty() ? "" : ", ") + std::string(e->name());
      return "unknown effect '" + name + "' (known: " + known + ")";
    }
    const auto [it, fresh] = seen.emplace(name, t);
    if (!fresh) {
      return "effect '" + name + "' is switched twice ('" + it->second + "' and '" + t + "'): give each effect once";
    }
  }
  return std::nullopt;
}

}  // namespace deckhand::sim_core
