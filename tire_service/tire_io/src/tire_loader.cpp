#include "deckhand/tire_io/tire_loader.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

tire_model::TireData parse_tire_data(const std::string& text, const std::string& file_name, TireFileFormat format) {
  tire_model::TireData data;
  try {
    if (format == TireFileFormat::kTir) {
      data.mf = parse_tir_magic_formula(text, file_name, TirCompleteness::kForceModel);
      data.properties = tire_model::properties_from_mf_coefficients(data.mf);
      data.properties.source = file_name;
    } else {
      data.properties = parse_tire_yaml(text, file_name);
      data.mf = tire_model::mf_coefficients_from_properties(data.properties);
    }
  } catch (const TireFileError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    // The tire model refusing the data it was given: still the file's fault, named.
    throw TireFileError(file_name, 0, "", e.what());
  }
  check_tire_gives_forces(data, file_name);
  return data;
}

tire_model::TireData load_tire_data(const std::string& path) {
  TireFileFormat format = TireFileFormat::kTir;
  if (ends_with(path, ".tir") || ends_with(path, ".TIR")) {
    format = TireFileFormat::kTir;
  } else if (ends_with(path, ".yaml") || ends_with(path, ".yml")) {
    format = TireFileFormat::kYaml;
  } else {
    throw TireFileError(path, 0, "", "unknown tire file type (expected .tir or .yaml)");
  }
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw TireFileError(path, 0, "", "not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TireFileError(path, 0, "", "cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  tire_model::TireData data = parse_tire_data(ss.str(), path, format);
  data.properties.source = path;
  return data;
}

}  // namespace deckhand::tire_io
