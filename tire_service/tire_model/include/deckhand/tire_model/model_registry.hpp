// Factory of tire models by name. Adding a steady-state model: its header/source,
// one line in model_registry.cpp's table, a data file, a test file.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"
#include "deckhand/tire_model/transient_model.hpp"

namespace deckhand::tire_model {

// Names of the registered steady-state models ("mf", "similarity", "smiley_horne", "brush").
std::vector<std::string> steady_state_model_names();
// The same names as one text, "mf, similarity, smiley_horne, brush" (for messages and help).
std::string steady_state_model_list();
// The error of an unknown name: "unknown tire model '<name>' (known: <list>)".
std::string unknown_model_message(std::string_view name);
bool is_steady_state_model(std::string_view name);

// Throws std::invalid_argument naming the model and the known names if unknown.
std::unique_ptr<SteadyStateModel> make_steady_state_model(std::string_view name, const TireData& data);

// The nonlinear single-contact-point transient model wrapped around `steady`
// (which must outlive the returned model).
std::unique_ptr<TransientTireModel> make_transient_model(const SteadyStateModel& steady,
                                                         const TireData& data);

}  // namespace deckhand::tire_model
