// The tire models of the helicopter's three wheels (left main, right main, tail), built in one
// place from the main-wheel and the tail-wheel tire data.
//
// The main tire's data describe it mounted on the side its TYRESIDE names (a data-sheet YAML tire:
// 'RIGHT', the value mf_coefficients_from_properties gives it); the main on the other side gets
// on_other_side() of it (tire_side.hpp: conicity and the MF offsets mirrored, ply steer kept).
// TYRESIDE 'SYMMETRIC' data are used unchanged on both sides. The tail wheel sits on the centre
// line and takes its data as given.
// Indices follow the vehicle model's wheel order: 0 left main, 1 right main, 2 tail.
#pragma once

#include <array>
#include <memory>
#include <string_view>

#include "deckhand/tire_model/steady_state_model.hpp"
#include "deckhand/tire_model/tire_data.hpp"
#include "deckhand/tire_model/transient_model.hpp"

namespace deckhand::tire_model {

struct WheelModels {
  static constexpr int kLeftMain = 0, kRightMain = 1, kTail = 2, kCount = 3;
  std::array<TireData, kCount> data;                                    // what each model was built from
  std::array<std::unique_ptr<SteadyStateModel>, kCount> steady;
  std::array<std::unique_ptr<TransientTireModel>, kCount> transient;    // null unless built with transient

  std::array<const SteadyStateModel*, kCount> steady_models() const {
    return {steady[0].get(), steady[1].get(), steady[2].get()};
  }
  std::array<const TransientTireModel*, kCount> transient_models() const {
    return {transient[0].get(), transient[1].get(), transient[2].get()};
  }
};

// The tire data of wheel `wheel` (WheelModels index): the main tire as given or on_other_side() of it,
// the tail tire as given. The one place that decides which main is mirrored.
TireData wheel_tire_data(const TireData& main_tire, const TireData& tail_tire, int wheel);

// Steady-state models by registry name (model_registry.hpp, which throws for an unknown name) and,
// if `transient`, the transient model around each.
WheelModels make_wheel_models(const TireData& main_tire, const TireData& tail_tire, std::string_view main_model,
                              std::string_view tail_model, bool transient);

}  // namespace deckhand::tire_model
