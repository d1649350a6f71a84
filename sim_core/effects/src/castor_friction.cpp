// Effect castor_friction (docs/physics.md section 6): Coulomb friction torque in the castor
// pivot, as a Dahl friction state (model_config.hpp, CastorFrictionConfig).
#include "deckhand/sim_core/effects/effect.hpp"

namespace deckhand::sim_core {
namespace {

class CastorFriction final : public Effect {
 public:
  std::string_view name() const override { return "castor_friction"; }
  std::string_view description() const override {
    return "Coulomb friction in the castor pivot bearing (Tremblay 2007, ch. 3; HeliMan castor model): a "
           "torque of magnitude T_c opposing the fork's swivel rate relative to the body, the body taking "
           "the reaction. Modelled as a Dahl friction state (Olsson et al. 1998): dT/dt = k_s (w - "
           "sqrt(w^2 + w_c^2) T / T_c), so the torque saturates at T_c while swivelling and the fork "
           "sticks elastically (pre-sliding angle T_c / k_s) at rest, creeping at a rate of order w_c under "
           "a held moment. It delays and steepens castor swivels and leaves the fork where it stops.";
  }
  std::string_view signature() const override { return "sign of the castor rate"; }
  bool default_on() const override { return false; }
  std::vector<EffectParameter> parameters() const override {
    // Stick stiffness: 2e4 Nm/rad gives a 0.4 deg pre-sliding angle at 150 Nm, with the
    // 3 kg m^2 fork a 13 Hz stick oscillation damped at 0.4 of critical by the 200 Nms/rad
    // pivot damper (stiffer values only make the ODE stiffer). Creep rate: 1e-4 rad/s,
    // a relaxation time of T_c / (k_s w_c) = 75 s at the defaults, longer than a run.
    return {{"torque_Nm", "Nm", 0.0, 2000.0, 150.0},
            {"stick_stiffness_Nm_per_rad", "Nm/rad", 1e3, 1e6, 2e4},
            {"creep_rate_radps", "rad/s", 1e-6, 1e-2, 1e-4}};
  }
  void configure(ModelConfig& config, const EffectSettings& s, bool on) const override {
    config.castor_friction = CastorFrictionConfig{};  // off: no friction torque
    if (!on) return;
    config.castor_friction.torque_Nm = s.values[0];
    config.castor_friction.stick_stiffness_Nm_per_rad = s.values[1];
    config.castor_friction.creep_rate_radps = s.values[2];
  }
};

}  // namespace

const Effect& castor_friction_effect() {
  static const CastorFriction e;
  return e;
}

}  // namespace deckhand::sim_core
