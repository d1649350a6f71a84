// Effect: one named, documented, switchable piece of physics of the effects catalogue
// (docs/physics.md section 6). Adding an effect = one C++ file in sim_core/effects/src/
// (compiled by a glob: no CMake line) defining a class derived from Effect and a
// `const Effect& <name>_effect()` accessor, plus one line in effect_registry.cpp's table.
// docs/workbench.md: "How to add an effect".
//
// What an effect can contribute (override only what it needs):
//  - configure(config, s, on): its switch and parameters fixed for the run (tire options,
//    tire data, vehicle geometry), applied before the tire models are built. Called for
//    every effect, on or off: an effect that owns a switch sets it to `on` (so the model is
//    exactly the catalogue's switches, whatever config held before).
//  - read_tire_values(): for parameters that are tire data, the tire files are their one
//    source: the defaults are read from the loaded tires (configure() writes them back).
//  - add_body_loads(): extra loads at every right-hand-side evaluation (body force and
//    yaw moment, castor-pivot moment, wheel spin torques). Pure: no I/O, no allocation,
//    no exceptions.
//  - transform_outputs(): measurement effects on a named output channel (bias, gain,
//    delay), applied to the finished output table.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "deckhand/sim_core/model/model_config.hpp"
#include "deckhand/sim_core/model/output_table.hpp"

namespace deckhand::sim_core {

struct EffectParameter {
  std::string name;            // e.g. "torque_Nm" (unit in the name, as in config files)
  std::string unit;            // e.g. "Nm"; "channel" for the channel's own unit
  double lower = 0.0;          // plausible bounds (for fitting)
  double upper = 0.0;
  // Starting value when the vehicle file gives none. For a parameter that is tire data
  // (see Effect::read_tire_values) only a fallback where no tire is loaded (the workbench
  // catalogue's fitting start, an EffectSet built without tires).
  double default_value = 0.0;
};

// Values of an effect's parameters for one run, in parameters() order, and the output
// channel it acts on (measurement effects only).
struct EffectSettings {
  std::vector<double> values;
  std::string channel;
};

// The value of a parameter that serves both tires, read from the main and the tail tire
// data (for Effect::read_tire_values); throws std::invalid_argument when they disagree.
inline double same_on_both_tires(std::string_view parameter, double main_value, double tail_value) {
  if (main_value != tail_value) {
    throw std::invalid_argument("effect parameter '" + std::string(parameter) + "' serves both tires, but the " +
                                "main and tail tire files give " + std::to_string(main_value) + " and " +
                                std::to_string(tail_value));
  }
  return main_value;
}

class Effect {
 public:
  virtual ~Effect() = default;
  virtual std::string_view name() const = 0;
  // One paragraph: the physics it represents, with its source.
  virtual std::string_view description() const = 0;
  // The measured quantity its error follows.
  virtual std::string_view signature() const = 0;
  virtual bool default_on() const = 0;
  virtual std::vector<EffectParameter> parameters() const { return {}; }
  // Measurement effects act on a named output channel (EffectSettings::channel).
  virtual bool acts_on_channel() const { return false; }

  virtual void configure(ModelConfig& /*config*/, const EffectSettings& /*s*/, bool /*on*/) const {}
  // Parameters that are tire data: copy their values from the loaded tires of config into
  // s.values (parameters() order), the inverse of configure(). Throws std::invalid_argument
  // when one parameter serves both tires and the tire files disagree.
  virtual void read_tire_values(const ModelConfig& /*config*/, EffectSettings& /*s*/) const {}
  virtual bool has_body_loads() const { return false; }
  virtual void add_body_loads(const VehicleView& /*view*/, const EffectSettings& /*s*/, Loads& /*loads*/) const {}
  virtual void transform_outputs(OutputTable& /*table*/, const EffectSettings& /*s*/) const {}
};

}  // namespace deckhand::sim_core
