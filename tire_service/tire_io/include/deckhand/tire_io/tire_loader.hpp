// Loads a tire by file: a .tir property file (Magic Formula coefficients; the data-sheet
// properties are derived from them) or a YAML tire file (data-sheet properties; the MF
// coefficients are derived). A .tir file must hold the force-curve coefficients
// (TirCompleteness::kForceModel), and the tire must give forces (tire_sanity.hpp).
// Throws TireFileError naming file, line and key.
#pragma once

#include <string>

#include "deckhand/tire_model/tire_data.hpp"

namespace deckhand::tire_io {

tire_model::TireData load_tire_data(const std::string& path);

enum class TireFileFormat { kTir, kYaml };

// Same from text in memory (`file_name` names it in errors).
tire_model::TireData parse_tire_data(const std::string& text, const std::string& file_name, TireFileFormat format);

}  // namespace deckhand::tire_io
