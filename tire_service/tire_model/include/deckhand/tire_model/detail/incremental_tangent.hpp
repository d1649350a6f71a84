// tan(theta) along a sequence of nearby angles theta in [0, 90 deg] (the iterates of the contact-point
// transient model's post-peak Newton solve, contact_point_transient.cpp): internal to tire_model, here
// so that it can be tested on its own. From the previous angle theta0 and its tangent T0:
//     tan(theta0 + h) = (T0 + tan h) / (1 - T0 tan h),   tan h = h + h^3/3 + 2 h^5/15 + 17 h^7/315 + 62 h^9/2835
// for a small step |h| <= kMaxStep_rad (series remainder < 1e-19 relative), std::tan otherwise. A step
// toward 90 deg is used only up to half the distance left, where 1 - T0 tan h >= 1/2 (the relative
// error grows by at most T / T0 <= 2 per step and shrinks on steps away from 90 deg). At exactly
// 90 deg (the saturated post-peak map) the tangent is the constant tan(kHalfPi) without a call.
// Inline: it runs in every wheel step.
#pragma once

#include <cmath>

#include "deckhand/numeric/constants.hpp"

namespace deckhand::tire_model::detail {

class IncrementalTangent {
 public:
  static constexpr double kMaxStep_rad = 0.02;

  // tan(theta), theta in [0, kHalfPi].
  double at(double theta) {
    double t;
    const double h = theta - theta_;
    if (theta == numeric::kHalfPi) {
      t = tangent_at_half_pi();
    } else if (theta_ >= 0.0 && theta_ < numeric::kHalfPi && std::abs(h) <= kMaxStep_rad &&
               h <= 0.5 * (numeric::kHalfPi - theta_)) {
      const double h2 = h * h;
      const double tan_h =
          h * (1.0 + h2 * (1.0 / 3.0 + h2 * (2.0 / 15.0 + h2 * (17.0 / 315.0 + h2 * (62.0 / 2835.0)))));
      t = (tangent_ + tan_h) / (1.0 - tangent_ * tan_h);
    } else {
      t = std::tan(theta);
    }
    theta_ = theta;
    tangent_ = t;
    return t;
  }

  static double tangent_at_half_pi() {
    static const double t = std::tan(numeric::kHalfPi);
    return t;
  }

 private:
  double theta_ = -1.0;   // previous angle (-1: none yet)
  double tangent_ = 0.0;  // its tangent
};

}  // namespace deckhand::tire_model::detail
