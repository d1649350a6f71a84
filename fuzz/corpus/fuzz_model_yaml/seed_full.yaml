effects: "+turn_slip,-nonlinear_relaxation"
effect_parameters: {turn_slip: {spin_relaxation_length_m: 0.3}}
effect_channels: {sensor_bias: probe_fy_N}
deck_mu: 0.8
tires: {model: mf, transient: true}
integrator: {rtol: 1.0e-6, atol: 1.0e-8}
