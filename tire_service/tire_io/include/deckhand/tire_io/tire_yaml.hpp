// YAML tire files (the project's own tire format: the data-sheet form). Every number is
// checked against its key's range and its quantity's plausible range (plausible.hpp).
#pragma once

#include <string>

#include "deckhand/tire_model/tire_properties.hpp"

namespace deckhand::tire_io {

// Throws TireFileError naming file, line and key (missing, unknown, wrong type, out of range).
tire_model::TireProperties read_tire_yaml(const std::string& path);
// Same from text in memory (`file_name` names it in errors).
tire_model::TireProperties parse_tire_yaml(const std::string& text, const std::string& file_name);

}  // namespace deckhand::tire_io
