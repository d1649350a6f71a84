// EffectSet: which catalogue effects a run includes, with their parameter values.
// Starts from the default model (each effect's default_on()), with the values of the
// tire-data parameters from the loaded tires and the others from the vehicle file's
// effects block where it gives them; switches are applied with the
// syntax of docs/physics.md section 6: "+turn_slip,-castor_friction" (relative to the default).
// It is the LoadHook of the vehicle model for the effects that add loads.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "deckhand/sim_core/effects/effect.hpp"
#include "deckhand/sim_core/model/vehicle_params.hpp"

namespace deckhand::sim_core {

class EffectSet final : public LoadHook {
 public:
  // The default model; tire-data parameters from tires.main_tire / tail_tire
  // (Effect::read_tire_values), then values from vehicle.effect_parameters (throws
  // std::invalid_argument on an unknown effect or parameter name there).
  EffectSet(const VehicleParams& vehicle, const ModelConfig& tires);
  // Without loaded tires: tire-data parameters keep their in-code fallback (only for
  // uses that do not simulate with them: active(), measurement effects).
  explicit EffectSet(const VehicleParams& vehicle);
  EffectSet(const EffectSet& other);
  EffectSet& operator=(const EffectSet& other);

  // "+a,-b,c" (c = +c). Throws std::invalid_argument naming an unknown effect and listing the known ones.
  void apply_switches(const std::string& spec);
  void set_on(const std::string& effect, bool on);
  // Throws std::invalid_argument on unknown effect / parameter, or a value outside its bounds.
  void set_parameter(const std::string& effect, const std::string& parameter, double value);
  void set_channel(const std::string& effect, const std::string& channel);

  bool is_on(const std::string& effect) const;
  std::vector<std::string> active() const;            // names of the effects that are on
  double parameter(const std::string& effect, const std::string& parameter) const;
  const EffectSettings& settings(const std::string& effect) const;

  // Reset every catalogue switch of config to off, then let each active effect configure.
  void configure(ModelConfig& config) const;
  void add_body_loads(const VehicleView& view, Loads& loads) const override;
  void transform_outputs(OutputTable& table) const;

 private:
  struct Entry {
    const Effect* effect;
    bool on;
    EffectSettings settings;
  };
  Entry& entry(const std::string& name);
  const Entry& entry(const std::string& name) const;
  void rebuild_load_list();
  void init(const VehicleParams& vehicle, const ModelConfig* tires);
  std::vector<Entry> entries_;
  std::vector<const Entry*> with_loads_;               // active effects that add loads
};

}  // namespace deckhand::sim_core
