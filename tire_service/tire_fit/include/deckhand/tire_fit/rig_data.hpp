// Tire-rig data: measured steady-state force and moment at given slips and loads,
// read from and written to CSV.
//
// CSV format (one header line, then one row per operating point):
//   - Lines whose first non-blank character is '#' are comments; blank lines are skipped.
//   - Input columns (any subset; a missing input column means 0 for every row):
//       fz_N (required: a rig always sets the load), alpha_deg or alpha_rad,
//       gamma_deg or gamma_rad, phi_per_m, kappa
//   - Measured output columns (at least one): fx_N, fy_N, mz_Nm. An empty output cell means
//     "not measured at this point"; an empty input cell is an error.
//   - Unknown columns are ignored with a warning (RigData::warnings).
//   - Cells are plain decimals (config/decimal.hpp) within the plausible range of their
//     column (config/plausible.hpp: load, slip angle, turn slip, slip ratio, force, torque).
//   The column names and order of `deckhand tire sweep` output are valid rig CSV.
// Frames and signs: tire_model/tire_types.hpp (wheel frame W, z down; alpha > 0 gives Fy > 0).
// Errors: RigDataError names file, line (1-based) and column (1-based index and name).
#pragma once

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace deckhand::tire_fit {

class RigDataError : public std::runtime_error {
 public:
  RigDataError(const std::string& file, int line, int column, const std::string& column_name,
               const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }                  // 0: the file as a whole
  int column() const { return column_; }              // 0: the line as a whole
  const std::string& column_name() const { return column_name_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string column_name_;
  std::string reason_;
};

// One rig operating point (SI, radians) and what was measured there.
struct RigPoint {
  int line = 0;              // line in the source file (0 if generated)
  double fz_N = 0.0;
  double alpha_rad = 0.0;
  double gamma_rad = 0.0;
  double phi_per_m = 0.0;
  double kappa = 0.0;
  double fx_N = 0.0;
  double fy_N = 0.0;
  double mz_Nm = 0.0;
  bool has_fx = false;       // measured at this point
  bool has_fy = false;
  bool has_mz = false;
};

struct RigData {
  std::string source;                  // file name (or a label for generated data)
  std::vector<std::string> comments;   // '#' lines, without the '#', in file order
  std::vector<std::string> warnings;   // e.g. ignored unknown columns
  std::vector<RigPoint> points;

  bool any_fx() const;
  bool any_fy() const;
  bool any_mz() const;
};

// Parses rig CSV from a stream; `source` names it in errors.
RigData parse_rig_csv(std::istream& in, const std::string& source);

// Reads a rig CSV file. Throws RigDataError (also when the file cannot be opened).
RigData read_rig_csv(const std::string& path);

// Writes rig CSV with the columns alpha_deg,kappa,gamma_deg,phi_per_m,fz_N,fx_N,fy_N,mz_Nm
// (the `deckhand tire sweep` columns); unmeasured outputs are empty cells. Comments first.
void write_rig_csv(std::ostream& out, const RigData& data);
void write_rig_csv_file(const std::string& path, const RigData& data);  // throws std::runtime_error

}  // namespace deckhand::tire_fit
