// Model configuration files for `deckhand compare/diagnose --model <config>` (YAML):
//
//   effects: "+turn_slip,-nonlinear_relaxation"    # docs/physics.md section 6, relative to the default
//   effect_parameters: {turn_slip: {spin_relaxation_length_m: 0.3}}
//   effect_channels: {sensor_bias: probe_fy_N}      # measurement effects
//   deck_mu: 0.8                                    # optional: overrides the measurement's
//   tires: {model: mf, transient: true}             # optional
//   integrator: {rtol: 1.0e-6, atol: 1.0e-8}        # optional
//
// `compare --add ... --save-model f.yaml` writes the fitted model in this format.
// Read strictly (config::YamlMap): unknown or repeated keys, wrong types, deck_mu and
// tolerances outside their plausible ranges are config::ConfigError naming file, line, key.
#pragma once

#include <string>

#include "deckhand/workbench/sim_runner.hpp"
#include "deckhand/workbench/study.hpp"

namespace deckhand::workbench {

struct ModelFile {
  ModelSetup setup;
  SimRunnerOptions runner;
};

ModelFile read_model_file(const std::string& path);
// Same from text in memory (`file_name` names it in errors).
ModelFile parse_model_file(const std::string& text, const std::string& file_name);
void write_model_file(const std::string& path, const ModelFile& model);

}  // namespace deckhand::workbench
