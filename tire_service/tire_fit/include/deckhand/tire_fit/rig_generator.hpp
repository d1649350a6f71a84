// Synthetic tire-rig data: any steady-state model (typically the brush/TreadSim model as the
// "truth" tire) swept like a flat-track rig test, plus Gaussian measurement noise.
//
// Sweeps, at each test load: slip-angle sweeps at each camber (kappa = 0), then optionally
// one slip-ratio sweep at alpha = gamma = 0. Turn slip is zero (a rig cannot impose it).
// Noise: independent N(0, sigma^2) on every measured channel, drawn from std::mt19937_64
// with an explicit seed through a Box-Muller transform written here, so a seed reproduces
// the same file bit for bit on any platform.
// Frames and signs: tire_model/tire_types.hpp.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "deckhand/tire_fit/rig_data.hpp"
#include "deckhand/tire_model/steady_state_model.hpp"

namespace deckhand::tire_fit {

struct RigSweepPlan {
  std::vector<double> loads_N;                 // test loads
  std::vector<double> camber_deg{0.0};         // camber of each slip-angle sweep
  double alpha_max_deg = 15.0;                 // sweep -alpha_max .. +alpha_max
  double alpha_step_deg = 1.0;
  bool kappa_sweep = true;                     // one pure-longitudinal sweep per load
  double kappa_max = 0.3;                      // sweep -kappa_max .. +kappa_max
  double kappa_step = 0.02;
  double mu = 0.0;                             // surface friction given to the model (> 0)
};

struct RigNoise {
  double force_sigma_N = 0.0;                  // on fx_N and fy_N
  double moment_sigma_Nm = 0.0;                // on mz_Nm
  std::uint64_t seed = 1;
};

// The thesis' rig test of the Airtrac 6.00-6 (docs/reference_vehicle_datasheet.yaml test_tire): loads
// 1561/2264/2629 N, cambers 0/2/4 deg, alpha -15..15 deg by 1 deg, kappa -0.3..0.3 by 0.02.
// mu: the rig surface's friction (the tire data's reference_mu).
RigSweepPlan airtrac_rig_plan(double mu);

// Sweeps `model` by `plan` and adds `noise`. `label` goes into the source and comment lines
// (e.g. "brush model, data/tires/airtrac_600_6.yaml"). Throws std::invalid_argument on an
// empty or invalid plan (no loads, non-positive steps or mu, negative sigma).
RigData generate_rig_data(const tire_model::SteadyStateModel& model, const RigSweepPlan& plan,
                          const RigNoise& noise, const std::string& label);

// Deterministic standard-normal sequence (Box-Muller on std::mt19937_64): exposed for tests.
class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed);
  double next();          // one N(0, 1) sample

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;      // Box-Muller makes samples in pairs
  bool has_spare_ = false;
};

}  // namespace deckhand::tire_fit
