// Validation of an effect-switch specification as a user writes it ("+turn_slip,
// -nonlinear_relaxation", docs/physics.md section 6): in one specification (one --effects
// option, one file key) each effect may be switched once, every name must be a catalogue
// effect, and a sign must be followed by a name. Layers are still relative to each other
// (a scenario's "+turn_slip" then an option's "-turn_slip" is an override, not a
// contradiction); only within one specification is "+turn_slip,-turn_slip" refused.
#pragma once

#include <optional>
#include <string>

namespace deckhand::sim_core {

// Why `spec` is not a valid switch specification, or nullopt. Does not throw.
std::optional<std::string> switch_spec_problem(const std::string& spec);

}  // namespace deckhand::sim_core
