// Effect sensor_delay (docs/physics.md section 6): time shift of a named output channel.
#include <algorithm>
#include <vector>

#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class SensorDelay final : public Effect {
 public:
  std::string_view name() const override { return "sensor_delay"; }
  std::string_view description() const override {
    return "Sensor time delay (measurement model; Ljung, System Identification, 1999, sec. 4): the "
           "measured channel lags the true value by a dead time (filtering, acquisition latency), "
           "y_meas(t) = y(t - d), linearly interpolated, the first value held before t0 + d.";
  }
  std::string_view signature() const override { return "time shift"; }
  bool default_on() const override { return false; }
  bool acts_on_channel() const override { return true; }
  std::vector<EffectParameter> parameters() const override { return {{"delay_s", "s", 0.0, 2.0, 0.0}}; }
  void transform_outputs(OutputTable& t, const EffectSettings& s) const override {
    const std::vector<double>& time = t.column("time_s");
    std::vector<double>& y = t.column(s.channel);
    if (time.size() < 2) return;
    const std::vector<double> orig = y;
    for (std::size_t i = 0; i < time.size(); ++i) {
      const double td = time[i] - s.values[0];
      if (td <= time.front()) {
        y[i] = orig.front();
        continue;
      }
      const auto it = std::upper_bound(time.begin(), time.end(), td);
      const std::size_t j = static_cast<std::size_t>(it - time.begin()) - 1;
      if (j + 1 >= time.size()) {
        y[i] = orig.back();
        continue;
      }
      const double w = (td - time[j]) / (time[j + 1] - time[j]);
      y[i] = orig[j] + w * (orig[j + 1] - orig[j]);
    }
  }
};

}  // namespace

const Effect& sensor_delay_effect() {
  static const SensorDelay e;
  return e;
}

}  // namespace deckhand::sim_core
