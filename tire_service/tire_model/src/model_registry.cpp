#include "deckhand/tire_model/model_registry.hpp"

#include <stdexcept>

#include "deckhand/tire_model/brush.hpp"
#include "deckhand/tire_model/contact_point_transient.hpp"
#include "deckhand/tire_model/magic_formula.hpp"
#include "deckhand/tire_model/similarity.hpp"
#include "deckhand/tire_model/smiley_horne.hpp"

namespace deckhand::tire_model {
namespace {

struct Registration {
  const char* name;
  std::unique_ptr<SteadyStateModel> (*make)(const TireData&);
};

// One line per steady-state model.
constexpr Registration kSteadyStateModels[] = {
    {"mf", &make_magic_formula_model},
    {"similarity", &make_similarity_model},
    {"smiley_horne", &make_smiley_horne_model},
    {"brush", &make_brush_model},
};

}  // namespace

std::vector<std::string> steady_state_model_names() {
  std::vector<std::string> names;
  for (const auto& r : kSteadyStateModels) names.emplace_back(r.name);
  return names;
}

std::string steady_state_model_list() {
  std::string known;
  for (const auto& r : kSteadyStateModels) known += std::string(known.empty() ? "" : ", ") + r.name;
  return known;
}

std::string unknown_model_message(std::string_view name) {
  return "unknown tire model '" + std::string(name) + "' (known: " + steady_state_model_list() + ")";
}

bool is_steady_state_model(std::string_view name) {
  for (const auto& r : kSteadyStateModels) {
    if (name == r.name) return true;
  }
  return false;
}

std::unique_ptr<SteadyStateModel> make_steady_state_model(std::string_view name, const TireData& data) {
  for (const auto& r : kSteadyStateModels) {
    if (name == r.name) return r.make(data);
  }
  throw std::invalid_argument(unknown_model_message(name));
}

std::unique_ptr<TransientTireModel> make_transient_model(const SteadyStateModel& steady,
                                                         const TireData& data) {
  return make_contact_point_transient_model(steady, data);
}

}  // namespace deckhand::tire_model
