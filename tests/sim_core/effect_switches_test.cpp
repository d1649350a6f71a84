// The effects catalogue owns the model's switches: each effect sets its own part, on or off,
// so the model is exactly the catalogue's switches whatever the configuration held before,
// and switching one effect changes that effect's part and nothing else.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "deckhand/sim_core/effects/effect_registry.hpp"
#include "sim_test_support.hpp"

namespace deckhand::sim_core {
namespace {

// The model's catalogue-switched parts, by the name of the effect that owns each.
std::map<std::string, double> parts(const ModelConfig& c) {
  return {{"load_sensitivity", c.tire.steady.load_sensitivity},
          {"turn_slip", c.tire.steady.turn_slip},
          {"nonlinear_relaxation", c.tire.nonlinear_relaxation},
          {"low_speed_damping", c.tire.low_speed_damping},
          {"rolling_resistance", c.tire.rolling_resistance},
          {"camber_transient", c.tire.camber_transient},
          {"ply_steer_conicity", c.tire.ply_steer_conicity},
          {"deck_motion", c.deck_motion},
          {"camber", c.main_static_camber_rad},
          {"castor_friction", c.castor_friction.torque_Nm}};
}

// Every part switched on, whatever the effects would choose.
ModelConfig everything_on() {
  ModelConfig c;
  c.tire.steady.load_sensitivity = c.tire.steady.turn_slip = true;
  c.tire.nonlinear_relaxation = c.tire.low_speed_damping = c.tire.rolling_resistance = true;
  c.tire.camber_transient = c.tire.ply_steer_conicity = true;
  c.deck_motion = true;
  c.main_static_camber_rad = 0.01;
  c.castor_friction.torque_Nm = 50.0;
  return c;
}

EffectSet all_off() {
  EffectSet es(testing::reference_vehicle());
  for (const Effect* e : effect_registry()) es.set_on(std::string(e->name()), false);
  return es;
}

TEST(EffectSwitches, AllEffectsOffGiveTheBareModelWhateverTheConfigurationHeld) {
  ModelConfig c = everything_on();
  all_off().configure(c);
  for (const auto& [name, value] : parts(c)) EXPECT_EQ(value, 0.0) << name << " is still on";
}

TEST(EffectSwitches, EachEffectSwitchesItsOwnPartAndNothingElse) {
  ModelConfig bare = everything_on();
  all_off().configure(bare);
  const auto bare_parts = parts(bare);
  for (const Effect* e : effect_registry()) {
    const std::string name(e->name());
    EffectSet es = all_off();
    es.set_on(name, true);
    ModelConfig c = bare;
    es.configure(c);
    for (const auto& [part, value] : parts(c)) {
      if (part == name) {
        EXPECT_NE(value, 0.0) << name << " on left its part off";
      } else {
        EXPECT_EQ(value, bare_parts.at(part)) << name << " changed " << part;
      }
    }
    es.set_on(name, false);
    es.configure(c);
    EXPECT_EQ(parts(c), bare_parts) << name << " off did not restore the bare model";
  }
}

// The default model is each effect's default_on(), stated in the effect's own file.
TEST(EffectSwitches, DefaultModelIsEachEffectsOwnDefault) {
  ModelConfig c = everything_on();
  const EffectSet defaults(testing::reference_vehicle());
  defaults.configure(c);
  const auto p = parts(c);
  for (const Effect* e : effect_registry()) {
    const auto it = p.find(std::string(e->name()));
    if (it == p.end()) continue;  // an effect without a model part (body loads, measurement effects)
    EXPECT_EQ(it->second != 0.0, e->default_on()) << e->name();
  }
}

// The tire library used alone (`deckhand tire`, the tire service's defaults) starts from
// TransientOptions{}: those initial values must be the vehicle's default model, or a tire
// sweep and a vehicle run would differ by a switch nobody set.
TEST(EffectSwitches, TireLibraryDefaultsAreTheCataloguesDefaultModel) {
  ModelConfig c = everything_on();
  EffectSet(testing::reference_vehicle()).configure(c);
  const tire_model::TransientOptions lib{};
  EXPECT_EQ(lib.steady.load_sensitivity, c.tire.steady.load_sensitivity);
  EXPECT_EQ(lib.steady.turn_slip, c.tire.steady.turn_slip);
  EXPECT_EQ(lib.nonlinear_relaxation, c.tire.nonlinear_relaxation);
  EXPECT_EQ(lib.low_speed_damping, c.tire.low_speed_damping);
  EXPECT_EQ(lib.rolling_resistance, c.tire.rolling_resistance);
  EXPECT_EQ(lib.camber_transient, c.tire.camber_transient);
  EXPECT_EQ(lib.ply_steer_conicity, c.tire.ply_steer_conicity);
}

}  // namespace
}  // namespace deckhand::sim_core
