// The elasto-plastic element of the contact-point transient model (contact_point_transient.hpp;
// docs/physics.md, transient section): internal to tire_model, here so that it can be tested on
// its own. One deflection d (m, or rad for the spin twist) driven by a slip velocity a (the
// elastic rate, m/s or rad/s):
//     dd/dt = a - a lambda(|d|) H(a sgn(d) / w_H) - sgn(d) E(|d| - d_top) / tau_E
// (the model adds its own relaxation term -W S to this). Parameters:
//  - d_onset < d_top: elastic for |d| <= d_onset; the ramp lambda = xi^2, xi = (|d| - d_onset) /
//    (d_top - d_onset), reaches 1 at d_top, where a loading slip velocity no longer deflects the
//    spring (sliding at the friction limit C d_top). Beyond d_top lambda continues C1 as 2 xi - 1.
//  - H: C1 loading switch, 0 when unloading (a sgn(d) <= -w_H), 1 when loading (>= w_H): an
//    unloading spring is elastic at once, whatever its deflection.
//  - E: C1 slide-back of a deflection the friction cannot hold (the load dropped): excess^2 / (2 w_E)
//    for an excess below w_E, excess - w_E / 2 beyond, relaxed with tau_E.
// Pure inline functions (they run in every wheel step: a separate translation unit would keep the
// compiler from inlining them). The arithmetic is the model's, term for term.
#pragma once

#include <cmath>

#include "deckhand/numeric/smooth.hpp"

namespace deckhand::tire_model::elasto_plastic {

// A deflection the friction cannot hold slides back with this time constant (s).
constexpr double kOverloadRelaxationTime_s = 1e-3;
// The overload slide-back E grows quadratically over this fraction of the ramp width
// (d_top - d_onset) beyond the top, then linearly with the rate 1 / kOverloadRelaxationTime_s.
constexpr double kOverloadSmoothingFraction = 0.5;

struct Element {
  double onset = 0.0;           // d_onset: end of the purely elastic range
  double top = 0.0;             // d_top: the friction limit (saturated deflection)
  double overload_width = 0.0;  // w_E: C1 band of the slide-back
  double switch_width = 0.0;    // w_H: slip velocity a sgn(d) of the loading switch (> 0)
};

// The element with the model's overload band kOverloadSmoothingFraction (top - onset).
inline Element make_element(double onset, double top, double switch_width) {
  return {onset, top, kOverloadSmoothingFraction * (top - onset), switch_width};
}

inline double sign_of(double x) { return x < 0.0 ? -1.0 : 1.0; }

// C1 step from 0 (x <= -1) to 1 (x >= 1), x = a sgn(d) / switch width: the loading switch H.
inline double loading_switch(double x) { return numeric::smoothstep(0.5 * (x + 1.0)); }

// C1 slide-back of an overload excess = |d| - top (0 below the top): excess^2 / (2 w) for
// excess < w, excess - w / 2 beyond; divided by the relaxation time by the caller. slope = dE/dexcess.
inline double overload(double excess, double width, double& slope) {
  if (excess <= 0.0) {
    slope = 0.0;
    return 0.0;
  }
  if (excess < width) {
    slope = excess / width;
    return 0.5 * excess * excess / width;
  }
  slope = 1.0;
  return excess - 0.5 * width;
}

// Ramp lambda(|d|) = xi^2, xi = (|d| - onset) / (top - onset) in [0, 1], and its derivative: C1 at
// the onset, finite slope at the top so that saturation is approached exponentially (a smoothstep
// would give a slow algebraic approach). Beyond the top it continues C1 as the tangent line
// 2 xi - 1 (> 1: a loading slip velocity is pushed back to the top), so the Jacobian has no jump
// there; the saturation (lambda = 1) stays at the top.
inline double ramp(double abs_d, double onset, double top, double& dlambda) {
  const double width = top - onset;
  if (width <= 0.0) {
    dlambda = 0.0;
    return abs_d >= top ? 1.0 : 0.0;
  }
  const double x = (abs_d - onset) / width;
  if (x <= 0.0) {
    dlambda = 0.0;
    return 0.0;
  }
  if (x >= 1.0) {
    dlambda = 2.0 / width;
    return 2.0 * x - 1.0;
  }
  dlambda = 2.0 * x / width;
  return x * x;
}

// Adds the element's plastic part -a lambda H - sgn(d) E / tau_E to a rate dd/dt at (d, a).
inline void add_plastic_rate(const Element& e, double d, double a, double& rate) {
  const double abs_d = std::abs(d);
  double dl = 0.0;
  const double lambda = ramp(abs_d, e.onset, e.top, dl);
  if (lambda > 0.0) rate -= a * lambda * loading_switch(a * sign_of(d) / e.switch_width);
  double de = 0.0;
  rate -= sign_of(d) * overload(abs_d - e.top, e.overload_width, de) / kOverloadRelaxationTime_s;
}

// Loading switch H of a backward-Euler step, frozen at the predictor: an = a sgn(d_predicted).
inline double step_switch(const Element& e, double an) { return loading_switch(an / e.switch_width); }

// Backward Euler on the positive branch x = |d_new| >= 0: adds the element's terms
// dt an H lambda(x) + dt E(x - top) / tau_E to the residual g(x) and their x-derivative to dg
// (dt_an_h = dt an H, H from step_switch).
inline void add_step_residual(const Element& e, double x, double dt, double dt_an_h, double& g, double& dg) {
  double dl = 0.0, de = 0.0;
  const double lambda = ramp(x, e.onset, e.top, dl);
  const double over = overload(x - e.top, e.overload_width, de);
  dg += dt_an_h * dl;
  dg += dt * de / kOverloadRelaxationTime_s;
  g += dt_an_h * lambda;
  g += dt * over / kOverloadRelaxationTime_s;
}

}  // namespace deckhand::tire_model::elasto_plastic
