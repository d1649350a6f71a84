#include "deckhand/tire_io/tire_loader.hpp"

#include "deckhand/tire_io/tir_magic_formula.hpp"
#include "deckhand/tire_io/tire_file_error.hpp"
#include "deckhand/tire_io/tire_sanity.hpp"
#include "deckhand/tire_io/tire_yaml.hpp"
#include "deckhand/tire_model/mf_from_properties.hpp"

namespace deckhand::tire_io {
namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

tire_model::TireData load_tire_data(const std::string& path) {
  tire_model::TireData data;
  if (ends_with(path, ".tir") || ends_with(path, ".TIR")) {
    data.mf = read_tir_magic_formula(path, TirCompleteness::kForceModel);
    data.properties = tire_model::properties_from_mf_coefficients(data.mf);
    data.properties.source = path;
  } else if (ends_with(path, ".yaml") || ends_with(path, ".yml")) {
    data.properties = read_tire_yaml(path);
    data.mf = tire_model::mf_coefficients_from_properties(data.properties);
  } else {
    throw TireFileError(path, 0, "", "unknown tire file type (expected .tir or .yaml)");
  }
  check_tire_gives_forces(data, path);
  return data;
}

}  // namespace deckhand::tire_io
