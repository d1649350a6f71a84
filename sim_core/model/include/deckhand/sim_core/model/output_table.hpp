// OutputTable: a run's output channels sampled at the output times, column-wise.
// Column names follow docs/measurement_format.md (`<channel>_<unit>`); column 0 is time_s.
#pragma once

#include <string>
#include <vector>

namespace deckhand::sim_core {

class OutputTable {
 public:
  explicit OutputTable(std::vector<std::string> names = {});
  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_[0].size(); }
  bool has(const std::string& name) const;
  // Throws std::out_of_range naming the channel if unknown.
  std::vector<double>& column(const std::string& name);
  const std::vector<double>& column(const std::string& name) const;
  std::vector<double>& column(std::size_t i) { return columns_[i]; }
  const std::vector<double>& column(std::size_t i) const { return columns_[i]; }
  void append_row(const std::vector<double>& row);  // row.size() == names().size()
  void reserve(std::size_t rows);

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

}  // namespace deckhand::sim_core
