#include "deckhand/sim_core/effects/effect_set.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "deckhand/sim_core/effects/effect_registry.hpp"

namespace deckhand::sim_core {
namespace {

std::string known_effects() {
  std::string s;
  for (const Effect* e : effect_registry()) s += (s.empty() ? "" : ", ") + std::string(e->name());
  return s;
}

std::size_t parameter_index(const Effect& e, const std::string& parameter) {
  const auto params = e.parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].name == parameter) return i;
  }
  std::string known;
  for (const auto& p : params) known += (known.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument("effect '" + std::string(e.name()) + "' has no parameter '" + parameter +
                              "' (parameters: " + (known.empty() ? "none" : known) + ")");
}

}  // namespace

EffectSet::EffectSet(const VehicleParams& vehicle, const ModelConfig& tires) { init(vehicle, &tires); }

EffectSet::EffectSet(const VehicleParams& vehicle) { init(vehicle, nullptr); }

void EffectSet::init(const VehicleParams& vehicle, const ModelConfig* tires) {
  for (const Effect* e : effect_registry()) {
    Entry en{e, e->default_on(), {}};
    for (const auto& p : e->parameters()) en.settings.values.push_back(p.default_value);
    if (tires != nullptr) e->read_tire_values(*tires, en.settings);
    if (e->acts_on_channel()) en.settings.channel = "probe_fy_N";
    entries_.push_back(en);
  }
  for (const auto& [effect, params] : vehicle.effect_parameters) {
    if (find_effect(effect) == nullptr) {
      throw std::invalid_argument(vehicle.source + ": effects: unknown effect '" + effect + "' (known: " +
                                  known_effects() + ")");
    }
    for (const auto& [name, value] : params) {
      try {
        set_parameter(effect, name, value);
      } catch (const std::invalid_argument& ex) {
        throw std::invalid_argument(vehicle.source + ": effects." + effect + "." + name + ": " + ex.what());
      }
    }
  }
  rebuild_load_list();
}

EffectSet::EffectSet(const EffectSet& other) : entries_(other.entries_) { rebuild_load_list(); }

EffectSet& EffectSet::operator=(const EffectSet& other) {
  entries_ = other.entries_;
  rebuild_load_list();
  return *this;
}

EffectSet::Entry& EffectSet::entry(const std::string& name) {
  for (auto& e : entries_) {
    if (e.effect->name() == name) return e;
  }
  throw std::invalid_argument("unknown effect '" + name + "' (known: " + known_effects() + ")");
}

const EffectSet::Entry& EffectSet::entry(const std::string& name) const {
  return const_cast<EffectSet*>(this)->entry(name);
}

void EffectSet::rebuild_load_list() {
  with_loads_.clear();
  for (const auto& e : entries_) {
    if (e.on && e.effect->has_body_loads()) with_loads_.push_back(&e);
  }
}

void EffectSet::apply_switches(const std::string& spec) {
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(std::remove_if(item.begin(), item.end(), [](unsigned char c) { return std::isspace(c); }), item.end());
    if (item.empty()) continue;
    bool on = true;
    if (item[0] == '+' || item[0] == '-') {
      on = item[0] == '+';
      item.erase(0, 1);
    }
    set_on(item, on);
  }
}

void EffectSet::set_on(const std::string& effect, bool on) {
  entry(effect).on = on;
  rebuild_load_list();
}

void EffectSet::set_parameter(const std::string& effect, const std::string& parameter, double value) {
  Entry& e = entry(effect);
  const std::size_t i = parameter_index(*e.effect, parameter);
  const EffectParameter p = e.effect->parameters()[i];
  if (!(value >= p.lower && value <= p.upper)) {
    std::ostringstream os;
    os << "effect '" << effect << "' parameter '" << parameter << "' = " << value << " outside [" << p.lower << ", "
       << p.upper << "]";
    throw std::invalid_argument(os.str());
  }
  e.settings.values[i] = value;
}

void EffectSet::set_channel(const std::string& effect, const std::string& channel) {
  Entry& e = entry(effect);
  if (!e.effect->acts_on_channel()) throw std::invalid_argument("effect '" + effect + "' does not act on a channel");
  e.settings.channel = channel;
}

bool EffectSet::is_on(const std::string& effect) const { return entry(effect).on; }

std::vector<std::string> EffectSet::active() const {
  std::vector<std::string> names;
  for (const auto& e : entries_) {
    if (e.on) names.emplace_back(e.effect->name());
  }
  return names;
}

double EffectSet::parameter(const std::string& effect, const std::string& parameter) const {
  const Entry& e = entry(effect);
  return e.settings.values[parameter_index(*e.effect, parameter)];
}

const EffectSettings& EffectSet::settings(const std::string& effect) const { return entry(effect).settings; }

void EffectSet::configure(ModelConfig& config) const {
  // Every effect sets its own part of the model, on or off.
  for (const auto& e : entries_) e.effect->configure(config, e.settings, e.on);
}

void EffectSet::add_body_loads(const VehicleView& view, Loads& loads) const {
  for (const Entry* e : with_loads_) e->effect->add_body_loads(view, e->settings, loads);
}

void EffectSet::transform_outputs(OutputTable& table) const {
  for (const auto& e : entries_) {
    if (e.on) e.effect->transform_outputs(table, e.settings);
  }
}

}  // namespace deckhand::sim_core
