// The contract of an accepted tire file, shared by the .tir and YAML tire fuzz targets:
// finite coefficients, positive nominal load and radius, and a Magic Formula that gives
// finite forces at the nominal load.
#pragma once

#include <cmath>

#include "deckhand/tire_model/magic_formula.hpp"
#include "fuzz_support.hpp"

namespace deckhand::fuzz {

inline void check_accepted_tire(const deckhand::tire_model::TireData& d) {
  using deckhand::fuzz::require;
#define DECKHAND_FUZZ_FINITE(section, name, default_value, description) \
  require(std::isfinite(d.mf.name), #name " is not finite");
  DECKHAND_MF_NUMERIC_COEFFICIENTS(DECKHAND_FUZZ_FINITE)
#undef DECKHAND_FUZZ_FINITE
  require(d.mf.FNOMIN > 0.0 && d.mf.UNLOADED_RADIUS > 0.0, "FNOMIN or UNLOADED_RADIUS not positive");
  const auto mf = deckhand::tire_model::make_magic_formula_model(d);
  deckhand::tire_model::SlipInputs in;
  in.fz_N = d.mf.FNOMIN;
  in.mu = d.mf.reference_mu;
  for (const double alpha : {-0.1, 0.0, 0.1}) {
    in.alpha_rad = alpha;
    const auto f = mf->evaluate(in, deckhand::tire_model::SteadyStateOptions{});
    require(std::isfinite(f.fx_N) && std::isfinite(f.fy_N) && std::isfinite(f.mz_Nm),
            "an accepted tire gives a non-finite force at the nominal load");
  }
}

}  // namespace deckhand::fuzz
