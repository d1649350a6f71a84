// Load-time check that a tire gives usable forces, whichever file it came from. A file
// can pass every per-key check and still describe a tire whose Magic Formula is zero or
// NaN (a coefficient missing, a shape factor 0, scaling factors that cancel); sweeps and
// runs would then print NaN. Checked: every derived data-sheet property is finite, and the
// Magic Formula at the nominal load on the reference surface has a finite, non-zero
// cornering stiffness, slip stiffness and peak lateral and longitudinal force.
#pragma once

#include <string>

#include "deckhand/tire_model/tire_data.hpp"

namespace deckhand::tire_io {

// Throws TireFileError naming `file` and the property or coefficients to look at.
void check_tire_gives_forces(const tire_model::TireData& data, const std::string& file);

}  // namespace deckhand::tire_io
