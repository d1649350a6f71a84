#include "deckhand/sim_core/io/csv_table.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "deckhand/sim_core/io/sim_file_error.hpp"

namespace deckhand::sim_core {

const std::vector<double>& CsvColumns::column(const std::string& name, const std::string& file) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return columns[i];
  }
  throw SimFileError(file, 1, name, "missing column");
}

CsvColumns read_csv_columns(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw SimFileError(path, 0, "", "not a regular file");
  }
  std::ifstream in(path);
  if (!in) throw SimFileError(path, 0, "", "cannot open file");
  CsvColumns t;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.names.empty()) {
      t.names = cells;
      t.columns.resize(cells.size());
      continue;
    }
    if (cells.size() != t.names.size()) {
      throw SimFileError(path, line_no, "", "expected " + std::to_string(t.names.size()) + " cells");
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::size_t pos = 0;
      double v = 0.0;
      try {
        v = std::stod(cells[i], &pos);
      } catch (const std::exception&) {
        pos = 0;
      }
      if (pos == 0 || !std::isfinite(v)) {
        throw SimFileError(path, line_no, t.names[i], "not a finite number: '" + cells[i] + "'");
      }
      t.columns[i].push_back(v);
    }
  }
  if (t.names.empty()) throw SimFileError(path, 0, "", "empty file");
  return t;
}

}  // namespace deckhand::sim_core
