// Test-only grid of steady-state operating points shared by the symmetry tests (mirror image of
// the other-side tire, rolling backward): turn slip off and on, two loads, longitudinal and
// lateral slip, camber and path curvature, each with both signs or zero.
#pragma once

#include "deckhand/tire_model/steady_state_model.hpp"

namespace deckhand::tire_model::testing {

// Calls visit(options, inputs) at every grid point: inputs.fz_N = load * fz0_N with kappa,
// alpha, gamma, phi set; the caller sets mu and vcx (the defaults of SlipInputs otherwise).
template <class Visit>
void for_each_slip_grid_point(double fz0_N, Visit&& visit) {
  for (bool turn_slip : {false, true}) {
    SteadyStateOptions o;
    o.turn_slip = turn_slip;
    for (double load : {0.6, 1.3})
      for (double kappa : {0.0, 0.05, -0.1})
        for (double alpha : {0.0, 0.03, -0.12, 0.4})
          for (double gamma : {0.0, 0.03, -0.05})
            for (double phi : {0.0, 0.3}) {
              SlipInputs in;
              in.fz_N = load * fz0_N;
              in.kappa = kappa;
              in.alpha_rad = alpha;
              in.gamma_rad = gamma;
              in.phi_per_m = phi;
              visit(o, in);
            }
  }
}

}  // namespace deckhand::tire_model::testing
