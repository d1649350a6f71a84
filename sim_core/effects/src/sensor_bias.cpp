// Effect sensor_bias (docs/physics.md section 6): constant offset on a named output channel.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class SensorBias final : public Effect {
 public:
  std::string_view name() const override { return "sensor_bias"; }
  std::string_view description() const override {
    return "Sensor bias (measurement model; Ljung, System Identification, 1999, sec. 4): the measured "
           "channel reads the true value plus a constant offset (zero drift of a load cell, an encoder "
           "datum), y_meas = y + b.";
  }
  std::string_view signature() const override { return "constant offset"; }
  bool default_on() const override { return false; }
  bool acts_on_channel() const override { return true; }
  std::vector<EffectParameter> parameters() const override {
    return {{"bias", "channel", -1.0e6, 1.0e6, 0.0}};
  }
  void transform_outputs(OutputTable& t, const EffectSettings& s) const override {
    for (double& v : t.column(s.channel)) v += s.values[0];
  }
};

}  // namespace

const Effect& sensor_bias_effect() {
  static const SensorBias e;
  return e;
}

}  // namespace deckhand::sim_core
