// Effect sensor_gain (docs/physics.md section 6): scale error on a named output channel.
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class SensorGain final : public Effect {
 public:
  std::string_view name() const override { return "sensor_gain"; }
  std::string_view description() const override {
    return "Sensor gain error (measurement model; Ljung, System Identification, 1999, sec. 4): the "
           "measured channel reads the true value times a calibration factor, y_meas = k y (a wrong "
           "load-cell or amplifier calibration).";
  }
  std::string_view signature() const override { return "scale"; }
  bool default_on() const override { return false; }
  bool acts_on_channel() const override { return true; }
  std::vector<EffectParameter> parameters() const override { return {{"gain", "-", 0.5, 2.0, 1.0}}; }
  void transform_outputs(OutputTable& t, const EffectSettings& s) const override {
    for (double& v : t.column(s.channel)) v *= s.values[0];
  }
};

}  // namespace

const Effect& sensor_gain_effect() {
  static const SensorGain e;
  return e;
}

}  // namespace deckhand::sim_core
