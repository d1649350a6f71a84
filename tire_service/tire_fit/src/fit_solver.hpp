// Ceres options shared by every fit of tire_fit: dense QR, single-threaded (deterministic), silent,
// tight tolerances (the problems are small). Internal to tire_fit.
#pragma once

#include <ceres/ceres.h>

namespace deckhand::tire_fit::detail {

ceres::Solver::Options solver_options(int max_iterations);

}  // namespace deckhand::tire_fit::detail
