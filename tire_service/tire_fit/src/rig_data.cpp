#include "deckhand/tire_fit/rig_data.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <istream>
#include <limits>
#include <ostream>
#include <sstream>

#include "deckhand/config/decimal.hpp"
#include "deckhand/config/plausible.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::tire_fit {

namespace {

using numeric::kPi;
constexpr double kDegToRad = numeric::kRadPerDeg;
constexpr double kMaxSlipAngleRad = kPi / 2.0;   // steady-state models' domain: |alpha| <= 90 deg
constexpr double kMinKappa = -1.0;                // locked wheel
constexpr int kCsvSignificantDigits = 9;          // well below rig resolution, exact for sweep steps

enum class Column { fz, alpha_deg, alpha_rad, gamma_deg, gamma_rad, phi, kappa, fx, fy, mz, unknown };

struct ColumnName {
  const char* name;
  Column column;
};

constexpr ColumnName kColumns[] = {
    {"fz_N", Column::fz},         {"alpha_deg", Column::alpha_deg}, {"alpha_rad", Column::alpha_rad},
    {"gamma_deg", Column::gamma_deg}, {"gamma_rad", Column::gamma_rad}, {"phi_per_m", Column::phi},
    {"kappa", Column::kappa},     {"fx_N", Column::fx},             {"fy_N", Column::fy},
    {"mz_Nm", Column::mz},
};

Column column_of(const std::string& name) {
  for (const ColumnName& c : kColumns) {
    if (name == c.name) return c.column;
  }
  return Column::unknown;
}

bool is_output(Column c) { return c == Column::fx || c == Column::fy || c == Column::mz; }

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const std::size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return std::string();
  const std::size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

// Cells of one line, trimmed (a trailing comma gives a trailing empty cell).
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

// Plausible range of a column's values (in degrees for the angles, before conversion).
config::Quantity quantity_of(Column c) {
  using config::Quantity;
  switch (c) {
    case Column::fz: return Quantity::kLoad_N;
    case Column::alpha_deg:
    case Column::gamma_deg: return Quantity::kSlipAngle_deg;
    case Column::alpha_rad:
    case Column::gamma_rad: return Quantity::kSlipAngle_deg;  // checked after conversion to deg
    case Column::phi: return Quantity::kTurnSlip_per_m;
    case Column::kappa: return Quantity::kSlipRatio;
    case Column::fx:
    case Column::fy: return Quantity::kForce_N;
    case Column::mz: return Quantity::kTorque_Nm;
    case Column::unknown: break;
  }
  return Quantity::kForce_N;
}

}  // namespace

RigDataError::RigDataError(const std::string& file, int line, int column, const std::string& column_name,
                           const std::string& what)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                         (column > 0 ? ": column " + std::to_string(column) +
                                           (column_name.empty() ? std::string() : " (" + column_name + ")")
                                     : std::string()) +
                         ": " + what),
      file_(file), line_(line), column_(column), column_name_(column_name), reason_(what) {}

bool RigData::any_fx() const {
  for (const RigPoint& p : points) if (p.has_fx) return true;
  return false;
}
bool RigData::any_fy() const {
  for (const RigPoint& p : points) if (p.has_fy) return true;
  return false;
}
bool RigData::any_mz() const {
  for (const RigPoint& p : points) if (p.has_mz) return true;
  return false;
}

RigData parse_rig_csv(std::istream& in, const std::string& source) {
  RigData data;
  data.source = source;
  std::vector<Column> columns;
  std::vector<std::string> names;
  bool header_seen = false;
  std::string raw;
  int line_no = 0;
  while (std::getline(in, raw)) {
    ++line_no;
    const std::string line = trim(raw);
    if (line.empty()) continue;
    if (line.front() == '#') {
      data.comments.push_back(line.substr(1));
      continue;
    }
    const std::vector<std::string> cells = split_csv(line);
    if (!header_seen) {
      header_seen = true;
      names = cells;
      bool has_fz = false, has_output = false, has_alpha = false, has_gamma = false;
      for (std::size_t i = 0; i < cells.size(); ++i) {
        const int col = static_cast<int>(i) + 1;
        const Column c = column_of(cells[i]);
        for (std::size_t j = 0; j < i; ++j) {
          if (cells[j] == cells[i] && c != Column::unknown)
            throw RigDataError(source, line_no, col, cells[i], "duplicate column");
        }
        if (c == Column::unknown) {
          data.warnings.push_back(source + ":" + std::to_string(line_no) + ": column " + std::to_string(col) +
                                  " (" + cells[i] + "): unknown column, ignored");
        }
        if (c == Column::alpha_deg || c == Column::alpha_rad) {
          if (has_alpha) throw RigDataError(source, line_no, col, cells[i], "slip angle given twice (alpha_deg and alpha_rad)");
          has_alpha = true;
        }
        if (c == Column::gamma_deg || c == Column::gamma_rad) {
          if (has_gamma) throw RigDataError(source, line_no, col, cells[i], "camber given twice (gamma_deg and gamma_rad)");
          has_gamma = true;
        }
        has_fz = has_fz || c == Column::fz;
        has_output = has_output || is_output(c);
        columns.push_back(c);
      }
      if (!has_fz) throw RigDataError(source, line_no, 0, "", "no normal-load column fz_N");
      if (!has_output) throw RigDataError(source, line_no, 0, "", "no measured column (fx_N, fy_N or mz_Nm)");
      continue;
    }
    if (cells.size() != columns.size()) {
      throw RigDataError(source, line_no, 0, "",
                         "expected " + std::to_string(columns.size()) + " cells, found " + std::to_string(cells.size()));
    }
    RigPoint p;
    p.line = line_no;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Column c = columns[i];
      if (c == Column::unknown) continue;
      const int col = static_cast<int>(i) + 1;
      const std::string& cell = cells[i];
      if (cell.empty()) {
        if (is_output(c)) continue;  // not measured here
        throw RigDataError(source, line_no, col, names[i], "empty input cell");
      }
      double v = 0.0;
      const config::DecimalStatus st = config::parse_decimal(cell, v);
      if (st == config::DecimalStatus::kOutOfRange)
        throw RigDataError(source, line_no, col, names[i], "beyond the range of a double: '" + cell + "'");
      if (st != config::DecimalStatus::kOk) {
        const bool nonfinite = cell.find_first_of("nNiI") != std::string::npos;
        throw RigDataError(source, line_no, col, names[i], (nonfinite ? "not finite: '" : "not a number: '") + cell + "'");
      }
      const bool radians = c == Column::alpha_rad || c == Column::gamma_rad;
      if (const auto bad = config::check(quantity_of(c), radians ? v / kDegToRad : v)) {
        throw RigDataError(source, line_no, col, names[i], config::describe(*bad));
      }
      switch (c) {
        case Column::fz:
          if (v < 0.0) throw RigDataError(source, line_no, col, names[i], "negative normal load: " + cell);
          p.fz_N = v;
          break;
        case Column::alpha_deg: p.alpha_rad = v * kDegToRad; break;
        case Column::alpha_rad: p.alpha_rad = v; break;
        case Column::gamma_deg: p.gamma_rad = v * kDegToRad; break;
        case Column::gamma_rad: p.gamma_rad = v; break;
        case Column::phi: p.phi_per_m = v; break;
        case Column::kappa:
          if (v < kMinKappa) throw RigDataError(source, line_no, col, names[i], "kappa below -1: " + cell);
          p.kappa = v;
          break;
        case Column::fx: p.fx_N = v; p.has_fx = true; break;
        case Column::fy: p.fy_N = v; p.has_fy = true; break;
        case Column::mz: p.mz_Nm = v; p.has_mz = true; break;
        case Column::unknown: break;
      }
      if ((c == Column::alpha_deg || c == Column::alpha_rad) && std::abs(p.alpha_rad) > kMaxSlipAngleRad)
        throw RigDataError(source, line_no, col, names[i], "slip angle beyond +-90 deg: " + cell);
    }
    data.points.push_back(p);
  }
  if (!header_seen) throw RigDataError(source, 0, 0, "", "no header line (empty file)");
  if (data.points.empty()) throw RigDataError(source, 0, 0, "", "no data rows");
  return data;
}

RigData read_rig_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw RigDataError(path, 0, 0, "", "cannot open file");
  return parse_rig_csv(in, path);
}

void write_rig_csv(std::ostream& out, const RigData& data) {
  for (const std::string& c : data.comments) out << '#' << c << '\n';
  out << "alpha_deg,kappa,gamma_deg,phi_per_m,fz_N,fx_N,fy_N,mz_Nm\n";
  std::ostringstream row;
  row << std::setprecision(kCsvSignificantDigits);
  for (const RigPoint& p : data.points) {
    row.str(std::string());
    row << p.alpha_rad / kDegToRad << ',' << p.kappa << ',' << p.gamma_rad / kDegToRad << ',' << p.phi_per_m << ','
        << p.fz_N << ',';
    if (p.has_fx) row << p.fx_N;
    row << ',';
    if (p.has_fy) row << p.fy_N;
    row << ',';
    if (p.has_mz) row << p.mz_Nm;
    out << row.str() << '\n';
  }
}

void write_rig_csv_file(const std::string& path, const RigData& data) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  write_rig_csv(out, data);
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace deckhand::tire_fit
