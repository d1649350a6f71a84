// Batch integration of the helicopter-on-deck model with SUNDIALS CVODE.
// Method: CVODE variable-order BDF (orders 1-5) with Newton iteration and the dense
// direct linear solver (SUNLinSol_Dense on a difference-quotient Jacobian). Why CVODE
// BDF and not ARKODE: the system is stiff throughout (castor inertia 3 kg m^2 against a
// 0.15 m trail, the 2 MN/m claw spring, wheel spin at 2 kg m^2 against ~1e6 N/m carcass
// springs, tire deflection ODEs that are pure springs at standstill) while the solution
// itself is smooth and slow; variable-order BDF takes large steps there, and with ~30
// states a dense Jacobian is cheap. ARKODE's ESDIRK methods would need more stages per
// step for the same accuracy.
// Outputs are taken at fixed output times by CVODE's interpolation (it integrates past
// an output time and interpolates with CVodeGetDky), so the steps, and so the results,
// do not depend on the output rate. The integrator stops (CVodeSetStopTime + reinit) at
// input breakpoints (kinks of the claw trajectory), where the solution is not smooth.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "deckhand/sim_core/model/helicopter_model.hpp"

namespace deckhand::sim_core {

struct IntegratorSettings {
  double rtol = 1e-6;           // relative tolerance
  double atol = 1e-8;           // absolute tolerance, scaled per state by state_scale()
  double max_step_s = 0.0;      // 0: no limit
  long max_steps_per_output = 100000;
  // Most steps between two difference-quotient Jacobians (CVodeSetJacEvalFrequency; 0:
  // CVODE's default, 51). CVODE still re-evaluates a Jacobian whenever Newton fails to
  // converge, so a larger value costs accuracy nothing and saves ~n right-hand sides per
  // Jacobian skipped (used by the workbench's many runs of one file).
  long jacobian_max_steps = 0;
};

struct IntegratorStats {
  std::string method = "CVODE BDF, Newton, dense direct linear solver, difference-quotient Jacobian";
  int states = 0;               // size of the system CVODE solves (active states)
  long steps = 0;
  long rhs_evals = 0;           // including those for the difference-quotient Jacobian
  long jac_evals = 0;
  long err_test_fails = 0;
  long nonlin_iters = 0;
  long nonlin_conv_fails = 0;
  double last_step_s = 0.0;
  int reinits = 0;              // restarts at input breakpoints
};

// Called at every output time with the state (for recording outputs).
using OutputCallback = std::function<void(double t_s, const double* x)>;

struct IntegrationResult {
  bool ok = true;
  double t_end_s = 0.0;         // last time reached with a good state
  std::string diagnostic;       // on failure: time, state, CVODE flag and message
  IntegratorStats stats;
  std::vector<double> x_end;
};

// Integrates from t = 0 to t_end_s; calls on_output at t = 0, dt, 2 dt, ... <= t_end_s.
// A failing or diverging integration stops with ok = false and a diagnostic; on_output
// is never called with a non-finite state.
IntegrationResult integrate(const HelicopterModel& model, std::vector<double> x0, double t_end_s,
                            double output_interval_s, const IntegratorSettings& settings,
                            const OutputCallback& on_output);

}  // namespace deckhand::sim_core
