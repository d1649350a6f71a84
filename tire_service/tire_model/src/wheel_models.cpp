// The three wheels' tire models (see wheel_models.hpp).
#include "deckhand/tire_model/wheel_models.hpp"

#include "deckhand/tire_model/model_registry.hpp"
#include "deckhand/tire_model/tire_side.hpp"

namespace deckhand::tire_model {

TireData wheel_tire_data(const TireData& main_tire, const TireData& tail_tire, int wheel) {
  if (wheel == WheelModels::kTail) return tail_tire;
  const std::string& side = main_tire.mf.TYRESIDE;
  const bool mirrored = (side == "LEFT" && wheel == WheelModels::kRightMain) ||
                        (side == "RIGHT" && wheel == WheelModels::kLeftMain);   // SYMMETRIC: unchanged
  return mirrored ? on_other_side(main_tire) : main_tire;
}

WheelModels make_wheel_models(const TireData& main_tire, const TireData& tail_tire, std::string_view main_model,
                              std::string_view tail_model, bool transient) {
  WheelModels w;
  for (int i = 0; i < WheelModels::kCount; ++i) w.data[i] = wheel_tire_data(main_tire, tail_tire, i);
  for (int i = 0; i < WheelModels::kCount; ++i) {
    w.steady[i] = make_steady_state_model(i == WheelModels::kTail ? tail_model : main_model, w.data[i]);
    if (transient) w.transient[i] = make_transient_model(*w.steady[i], w.data[i]);
  }
  return w;
}

}  // namespace deckhand::tire_model
