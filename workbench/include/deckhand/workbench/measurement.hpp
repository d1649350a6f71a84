// Measurement files: a CSV of time series plus a YAML sidecar with the same stem
// (run42.csv + run42.yaml), exactly as docs/measurement_format.md says.
//
// CSV: UTF-8, '#' comment lines, one header line, first column time_s (strictly
// increasing), every other column `<channel>_<unit>` with unit one of m, mps, N, Nm, deg,
// degps, rad, s (the dimensionless deck friction column is plain `deck_mu`). An empty
// cell means "not measured at that time" and is stored as NaN. Columns whose channel the
// project does not know are ignored with a warning; everything else that is wrong
// (missing time_s, non-monotonic time, unknown unit suffix, a unit that does not fit the
// channel, non-numeric cells, NaN or inf, a value outside the plausible range of its
// channel's quantity, config/plausible.hpp) is a MeasurementError naming file, line, column.
// Time: the model starts at t = 0 from the sidecar's initial state, so time_s must not be
// negative and the first sample may come at most one (median) sample interval after 0.
// Reading is linear in the file length, with one copy of the file and the parsed
// columns in memory.
//
// Storage: each channel is kept in its canonical unit (the one in the format's table:
// angles in deg, angle rates in degps); `rad` columns are converted on reading. Signs and
// frames are those of docs/measurement_format.md (deck x forward, y starboard; body x forward,
// y right; heading and castor positive clockwise seen from above, castor wrapped to
// (-180, 180]).
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "deckhand/measurement/channel_catalogue.hpp"

namespace deckhand::workbench {

// A measurement file problem: file, 1-based line (0 = whole file) and 1-based CSV column
// (0 = not tied to one column); `key` is the sidecar key for YAML errors.
class MeasurementError : public std::runtime_error {
 public:
  MeasurementError(std::string file, int line, int column, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  int column_;
  std::string reason_;
};

// A channel a measurement may carry: the measurement channels (Scope::kMeasured) of the
// channel catalogue (measurement/include/deckhand/measurement/channel_catalogue.hpp), with their
// canonical unit (the one the channel is stored in, "" = dimensionless), role and range.
using ChannelInfo = measurement::Channel;

// The measurement channels of the catalogue, by name. nullptr if `channel` is not one
// (unknown, or a column only a run writes, such as spin_left_radps).
const ChannelInfo* find_channel(std::string_view channel);
// The measurement channels, in catalogue order.
const std::vector<ChannelInfo>& known_channels();

// The column name of a channel in its canonical unit: "probe_fy" -> "probe_fy_N".
std::string canonical_column(const ChannelInfo& info);

// One measured channel; values in the canonical unit, NaN where not measured.
struct Channel {
  std::string column;               // canonical column name, e.g. "heading_deg"
  std::string channel;              // e.g. "heading"
  std::string unit;                 // canonical unit, e.g. "deg" ("" for deck_mu)
  std::vector<double> values;       // one per sample time, NaN = not measured
};

enum class Drive { Claw, Command };

struct InitialState {
  double heading_deg = 0.0;
  double castor_deg = 0.0;
  double claw_x_m = 0.0;
  double claw_y_m = 0.0;
};

// The YAML sidecar.
struct Sidecar {
  std::string vehicle;                     // known vehicle name or a path to a vehicle file
  Drive drive = Drive::Claw;
  InitialState initial;
  std::optional<double> deck_mu;           // required unless a deck_mu column is given
  bool castor_locked = false;
  std::vector<std::string> inputs;         // canonical column names that drive the model
  std::map<std::string, double> noise;     // canonical column -> sensor noise sigma (canonical unit, > 0)
  std::string notes;
  // The effects in the model that produced the file (sidecar `model: {effects: [...]}`,
  // as `deckhand run` writes it with its integrator and tire provenance, which is accepted
  // and not interpreted). Synthetic data never records its hidden effects here: the
  // answer key is a separate file.
  std::vector<std::string> effects;
};

struct Measurement {
  std::string csv_path;                    // where it was read from (empty if built in code)
  std::vector<double> time_s;              // strictly increasing
  std::vector<Channel> channels;           // in file order
  Sidecar sidecar;

  const Channel* find(std::string_view column) const;   // by canonical column name
  Channel* find(std::string_view column);
  bool is_input(std::string_view column) const;
  // Output channels (present in the file and not listed as inputs).
  std::vector<const Channel*> outputs() const;
  // Noise sigma of a column from the sidecar, if given.
  std::optional<double> noise_sigma(std::string_view column) const;
};

struct ReadOptions {
  // Vehicle names the project knows. A sidecar vehicle that is neither one of these nor
  // an existing file (relative to the sidecar's folder) is an error. Empty list = accept
  // any name (the caller checks).
  std::vector<std::string> known_vehicles = {"seahawk_dltv"};
};

// Reads `csv_path` and its sidecar (same stem, .yaml). Throws MeasurementError, or
// deckhand::config::ConfigError (file/line/key) for sidecar problems.
Measurement read_measurement(const std::string& csv_path, const ReadOptions& options = {});

// Parses CSV text only (for tests and for readers of other sources); `file` names it in errors.
Measurement parse_measurement_csv(const std::string& text, const std::string& file);

// Reads a sidecar; `columns` are the canonical columns present in the CSV (to check inputs).
Sidecar read_sidecar(const std::string& yaml_path, const std::vector<std::string>& columns,
                     const ReadOptions& options = {});

// Writes `m` as `csv_path` plus the sidecar next to it (same stem, .yaml), in the same
// format the reader accepts (numbers round-trip exactly; NaN -> empty cell). `header_comment`
// lines are written as '#' comments at the top. Throws MeasurementError if a file cannot
// be written or `m` is inconsistent.
void write_measurement(const Measurement& m, const std::string& csv_path,
                       const std::vector<std::string>& header_comment = {});

// The sidecar path of a CSV path: run42.csv -> run42.yaml.
std::string sidecar_path(const std::string& csv_path);

}  // namespace deckhand::workbench
