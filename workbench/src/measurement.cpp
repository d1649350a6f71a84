#include "deckhand/workbench/measurement.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "deckhand/config/decimal.hpp"
#include "deckhand/config/plausible.hpp"
#include "deckhand/config/yaml_reader.hpp"
#include "deckhand/measurement/channel_catalogue.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::workbench {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using numeric::kDegPerRad;

std::string locate(const std::string& file, int line, int column) {
  std::string s = file;
  if (line > 0) s += ":" + std::to_string(line);
  if (column > 0) s += ":" + std::to_string(column);
  return s;
}

// The measurement channels of the catalogue (measurement/channel_catalogue.hpp), in its order.
const std::vector<ChannelInfo> kChannels = [] {
  std::vector<ChannelInfo> v;
  for (const auto& c : measurement::kChannels) {
    if (c.scope == measurement::Scope::kMeasured) v.push_back(c);
  }
  return v;
}();

const std::vector<std::string> kUnits = {"m", "mps", "N", "Nm", "deg", "degps", "rad", "s"};

// The canonical unit, or rad for a channel stored in deg.
bool unit_fits(const ChannelInfo& info, const std::string& unit) {
  return unit == info.unit || (info.unit == "deg" && unit == "rad");
}

std::string_view trim_view(std::string_view s) {
  std::size_t b = 0;
  std::size_t e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r')) --e;
  return s.substr(b, e - b);
}

// Cells of one line, trimmed, into `cells` (reused: no allocation per row once grown).
void split_cells(std::string_view line, std::vector<std::string_view>& cells) {
  cells.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      cells.push_back(trim_view(line.substr(start)));
      return;
    }
    cells.push_back(trim_view(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

// Parses one numeric cell; throws for non-numbers, NaN/inf and values outside the
// plausible range of `q` (checked after `scale`, the conversion to the canonical unit).
double parse_cell(std::string_view cell, const std::string& file, int line, int column, const std::string& header,
                  config::Quantity q, double scale) {
  const std::string where = " in column '" + std::string(header) + "'";
  double v = 0.0;
  switch (config::parse_decimal(cell, v)) {
    case config::DecimalStatus::kOk: break;
    case config::DecimalStatus::kOutOfRange:
      throw MeasurementError(file, line, column, "'" + std::string(cell) + "' is beyond the range of a double" + where);
    case config::DecimalStatus::kNotANumber: {
      for (const char c : cell) {
        if (c == 'n' || c == 'N' || c == 'i' || c == 'I') {
          throw MeasurementError(file, line, column,
                                 "'" + std::string(cell) + "' is not a finite number" + where +
                                     " (leave the cell empty for 'not measured')");
        }
      }
      throw MeasurementError(file, line, column, "'" + std::string(cell) + "' is not a number" + where);
    }
  }
  v *= scale;
  if (const auto bad = config::check(q, v)) {
    throw MeasurementError(file, line, column, "'" + std::string(cell) + "'" + where + ": " + config::describe(*bad));
  }
  return v;
}

// How one CSV column maps into the measurement.
struct ColumnPlan {
  int channel_index = -1;  // -1 = ignored
  double scale = 1.0;      // to the canonical unit
  config::Quantity quantity = config::Quantity::kForce_N;
};

std::string format_double(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);  // shortest round-trip form
  return std::string(buf, res.ptr);
}

// Quantity of a channel's noise sigma (> 0, at most the channel's own scale).
config::Quantity noise_quantity(const ChannelInfo& info) {
  using config::Quantity;
  using measurement::Dimension;
  switch (measurement::dimension(info)) {
    case Dimension::kLength: return Quantity::kNoiseLength_m;
    case Dimension::kSpeed: return Quantity::kNoiseSpeed_mps;
    case Dimension::kForce: return Quantity::kNoiseForce_N;
    case Dimension::kTorque: return Quantity::kNoiseTorque_Nm;
    case Dimension::kAngle: return Quantity::kNoiseAngle_deg;
    case Dimension::kAngleRate: return Quantity::kNoiseAngle_deg;
    case Dimension::kDimensionless: return Quantity::kNoiseFriction;
  }
  return Quantity::kNoiseForce_N;
}

}  // namespace

MeasurementError::MeasurementError(std::string file, int line, int column, const std::string& what)
    : std::runtime_error(locate(file, line, column) + ": " + what),
      file_(std::move(file)), line_(line), column_(column), reason_(what) {}

const std::vector<ChannelInfo>& known_channels() { return kChannels; }

const ChannelInfo* find_channel(std::string_view channel) {
  const ChannelInfo* c = measurement::find_channel(channel);
  return c != nullptr && c->scope == measurement::Scope::kMeasured ? c : nullptr;
}

std::string canonical_column(const ChannelInfo& info) { return measurement::column_name(info); }

const Channel* Measurement::find(std::string_view column) const {
  for (const auto& c : channels) {
    if (c.column == column) return &c;
  }
  return nullptr;
}

Channel* Measurement::find(std::string_view column) {
  for (auto& c : channels) {
    if (c.column == column) return &c;
  }
  return nullptr;
}

bool Measurement::is_input(std::string_view column) const {
  return std::find(sidecar.inputs.begin(), sidecar.inputs.end(), column) != sidecar.inputs.end();
}

std::vector<const Channel*> Measurement::outputs() const {
  std::vector<const Channel*> out;
  for (const auto& c : channels) {
    if (!is_input(c.column)) out.push_back(&c);
  }
  return out;
}

std::optional<double> Measurement::noise_sigma(std::string_view column) const {
  const auto it = sidecar.noise.find(std::string(column));
  if (it == sidecar.noise.end()) return std::nullopt;
  return it->second;
}

Measurement parse_measurement_csv(const std::string& text_in, const std::string& file) {
  std::string_view text(text_in);
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    text.remove_prefix(3);  // UTF-8 byte-order mark
  }
  Measurement m;
  // At most one sample per line: reserving that keeps memory proportional to the data
  // (no doubling overshoot) and the parse linear.
  const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  int line_no = 0;
  bool have_header = false;
  std::vector<std::string> header;
  std::vector<ColumnPlan> plan;
  std::vector<std::string_view> cells;
  int header_line = 0;
  int first_sample_line = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t eol = std::min(text.find('\n', pos), text.size());
    const std::string_view t = trim_view(text.substr(pos, eol - pos));
    pos = eol + 1;
    ++line_no;
    if (t.empty() || t[0] == '#') continue;
    if (!have_header) {
      have_header = true;
      header_line = line_no;
      split_cells(t, cells);
      header.assign(cells.begin(), cells.end());
      if (header[0] != "time_s") {
        throw MeasurementError(file, line_no, 1,
                               "the first column must be 'time_s', found '" + header[0] + "'");
      }
      plan.resize(header.size());
      for (std::size_t c = 1; c < header.size(); ++c) {
        const std::string& h = header[c];
        const int col = static_cast<int>(c + 1);
        if (h.empty()) throw MeasurementError(file, line_no, col, "empty column name");
        if (h == "time_s") throw MeasurementError(file, line_no, col, "second 'time_s' column");
        auto [channel, unit] = measurement::split_column(h);
        const ChannelInfo* info = find_channel(channel);
        // A channel the workbench knows must carry a known unit; other columns (e.g. the
        // wheel spins a run writes, spin_left_radps) are ignored with a warning.
        if (info != nullptr && !(info->unit.empty() && h == info->name) && std::find(kUnits.begin(), kUnits.end(), unit) == kUnits.end()) {
          throw MeasurementError(file, line_no, col,
                                 "column '" + h + "': unknown unit suffix '" + unit +
                                     "' (expected <channel>_<unit> with unit one of m, mps, N, "
                                     "Nm, deg, degps, rad, s)");
        }
        if (info == nullptr) {
          spdlog::warn("{}: column {} '{}': unknown channel '{}', ignored", locate(file, line_no, 0),
                       col, h, channel);
          continue;
        }
        if (!unit_fits(*info, unit)) {
          throw MeasurementError(file, line_no, col,
                                 "column '" + h + "': unit '" + unit + "' does not fit channel '" +
                                     channel + "' (use '" + canonical_column(*info) + "')");
        }
        const std::string canon = canonical_column(*info);
        if (m.find(canon) != nullptr) {
          throw MeasurementError(file, line_no, col, "channel '" + channel + "' appears twice");
        }
        plan[c].channel_index = static_cast<int>(m.channels.size());
        plan[c].scale = (unit == "rad") ? kDegPerRad : 1.0;
        plan[c].quantity = info->range;
        m.channels.push_back({canon, std::string(info->name), std::string(info->unit), {}});
        m.channels.back().values.reserve(lines);
      }
      m.time_s.reserve(lines);
      continue;
    }
    split_cells(t, cells);
    if (cells.size() != header.size()) {
      throw MeasurementError(file, line_no, 0,
                             "row has " + std::to_string(cells.size()) + " cells, the header (line " +
                                 std::to_string(header_line) + ") has " +
                                 std::to_string(header.size()));
    }
    if (cells[0].empty()) throw MeasurementError(file, line_no, 1, "empty time_s cell");
    const double time = parse_cell(cells[0], file, line_no, 1, "time_s", config::Quantity::kTime_s, 1.0);
    if (m.time_s.empty()) {
      first_sample_line = line_no;
      if (time < 0.0) {
        throw MeasurementError(file, line_no, 1,
                               "time_s starts at " + format_double(time) +
                                   " s: the record must start at t = 0, where the sidecar's initial state holds "
                                   "(shift the times)");
      }
    } else if (!(time > m.time_s.back())) {
      throw MeasurementError(file, line_no, 1,
                             "time_s must be strictly increasing: " + std::string(cells[0]) +
                                 " follows " + format_double(m.time_s.back()));
    }
    m.time_s.push_back(time);
    for (std::size_t c = 1; c < cells.size(); ++c) {
      if (plan[c].channel_index < 0) continue;
      Channel& ch = m.channels[static_cast<std::size_t>(plan[c].channel_index)];
      ch.values.push_back(cells[c].empty() ? kNaN
                                           : parse_cell(cells[c], file, line_no, static_cast<int>(c + 1), header[c],
                                                        plan[c].quantity, plan[c].scale));
    }
  }
  if (!have_header) throw MeasurementError(file, 0, 0, "no header line (expected 'time_s,...')");
  if (m.time_s.empty()) throw MeasurementError(file, 0, 0, "no samples after the header");
  if (m.time_s.size() >= 2) {
    // The model starts at t = 0 from the sidecar's initial state: a record that starts
    // later (absolute time stamps, a cut file) would be compared with a run that never saw
    // its beginning. One sample interval of lead-in is allowed (a jittered logger).
    std::vector<double> dt(m.time_s.size() - 1);
    for (std::size_t i = 1; i < m.time_s.size(); ++i) dt[i - 1] = m.time_s[i] - m.time_s[i - 1];
    std::nth_element(dt.begin(), dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2), dt.end());
    const double median_dt = dt[dt.size() / 2];
    if (m.time_s.front() > median_dt) {
      throw MeasurementError(file, first_sample_line, 1,
                             "time_s starts at " + format_double(m.time_s.front()) +
                                 " s, more than one sample interval (" + format_double(median_dt) +
                                 " s) after t = 0, where the sidecar's initial state holds: shift the times so "
                                 "that the record starts at 0");
    }
  }
  return m;
}

std::string sidecar_path(const std::string& csv_path) {
  std::filesystem::path p(csv_path);
  p.replace_extension(".yaml");
  return p.string();
}

Sidecar read_sidecar(const std::string& yaml_path, const std::vector<std::string>& columns,
                     const ReadOptions& options) {
  using config::Range;
  config::YamlMap y = config::YamlMap::load_file(yaml_path);
  Sidecar s;
  s.vehicle = y.string("vehicle");
  if (!options.known_vehicles.empty() &&
      std::find(options.known_vehicles.begin(), options.known_vehicles.end(), s.vehicle) ==
          options.known_vehicles.end()) {
    const std::filesystem::path as_path =
        std::filesystem::path(yaml_path).parent_path() / std::filesystem::path(s.vehicle);
    std::error_code ec;
    if (!std::filesystem::exists(as_path, ec)) {  // error_code: a name too long for the system is "not found"
      std::string names;
      for (const auto& n : options.known_vehicles) names += (names.empty() ? "" : ", ") + n;
      y.fail("vehicle", "unknown vehicle '" + s.vehicle + "' (known: " + names +
                            "; or give the path of a vehicle file)");
    }
  }
  const std::string drive = y.string("drive");
  if (drive == "claw") {
    s.drive = Drive::Claw;
  } else if (drive == "command") {
    s.drive = Drive::Command;
  } else {
    y.fail("drive", "expected 'claw' or 'command', got '" + drive + "'");
  }
  config::YamlMap init = y.map("initial");
  s.initial.heading_deg = init.number("heading_deg", Range::between(-360.0, 360.0));
  s.initial.castor_deg = init.number("castor_deg", Range::between(-180.0, 180.0));
  s.initial.claw_x_m = init.number_or("claw_x_m", 0.0, config::Quantity::kPosition_m);
  s.initial.claw_y_m = init.number_or("claw_y_m", 0.0, config::Quantity::kPosition_m);
  init.finish();
  const bool has_mu_column = std::find(columns.begin(), columns.end(), "deck_mu") != columns.end();
  if (y.has("deck_mu")) {
    s.deck_mu = y.number("deck_mu", config::Quantity::kFriction, Range::positive());
  } else if (!has_mu_column) {
    y.fail("deck_mu", "missing: give deck_mu here or a deck_mu column in the CSV");
  }
  s.castor_locked = y.boolean_or("castor_locked", false);
  s.inputs = y.strings("inputs");
  for (const auto& in : s.inputs) {
    if (std::find(columns.begin(), columns.end(), in) == columns.end()) {
      y.fail("inputs", "input '" + in + "' is not a column of the CSV");
    }
  }
  const auto has_input = [&](const char* c) {
    return std::find(s.inputs.begin(), s.inputs.end(), c) != s.inputs.end();
  };
  // The drive's own inputs (claw position or RSD command, catalogue roles) must be logged.
  const measurement::Role own = s.drive == Drive::Claw ? measurement::Role::kClawInput : measurement::Role::kCommandInput;
  std::string needed;
  bool all = true;
  for (const auto& info : kChannels) {
    if (info.role != own) continue;
    const std::string col = canonical_column(info);
    needed += (needed.empty() ? "" : " and ") + col;
    all = all && has_input(col.c_str());
  }
  if (!all) y.fail("inputs", std::string("drive: ") + drive + " needs " + needed + " among the inputs");
  if (y.has("noise")) {
    config::YamlMap noise = y.map("noise");
    for (const auto& info : kChannels) {
      const std::string col = canonical_column(info);
      if (noise.has(col)) s.noise[col] = noise.number(col, noise_quantity(info), Range::positive());
    }
    noise.finish();  // anything else is an unknown (or non-canonical) column name
  }
  s.notes = y.string_or("notes", "");
  if (y.has("model")) {
    // Provenance written by `deckhand run` (sim_core/io/result_writer.hpp): the effects in
    // the model, tire models, integrator. Only the effect list is used; the rest is free-form.
    config::YamlMap model = y.map("model");
    if (model.has("effects")) s.effects = model.strings("effects");
  }
  y.finish();
  return s;
}

Measurement read_measurement(const std::string& csv_path, const ReadOptions& options) {
  std::error_code ec;
  if (std::filesystem::exists(csv_path, ec) && !std::filesystem::is_regular_file(csv_path, ec)) {
    throw MeasurementError(csv_path, 0, 0, "not a regular file");
  }
  std::ifstream f(csv_path, std::ios::binary);
  if (!f) throw MeasurementError(csv_path, 0, 0, "cannot open file");
  // One copy of the file in memory, read in one go.
  std::string text(static_cast<std::size_t>(std::filesystem::file_size(csv_path, ec)), '\0');
  if (ec || !f.read(text.data(), static_cast<std::streamsize>(text.size()))) {
    throw MeasurementError(csv_path, 0, 0, "cannot read file");
  }
  Measurement m = parse_measurement_csv(text, csv_path);
  text = std::string();
  m.csv_path = csv_path;
  const std::string yaml = sidecar_path(csv_path);
  if (!std::filesystem::exists(yaml, ec)) {
    throw MeasurementError(yaml, 0, 0, "missing sidecar (every measurement CSV needs one)");
  }
  std::vector<std::string> columns;
  for (const auto& c : m.channels) columns.push_back(c.column);
  m.sidecar = read_sidecar(yaml, columns, options);
  return m;
}

void write_measurement(const Measurement& m, const std::string& csv_path,
                       const std::vector<std::string>& header_comment) {
  for (std::size_t i = 1; i < m.time_s.size(); ++i) {
    if (!(m.time_s[i] > m.time_s[i - 1])) {
      throw MeasurementError(csv_path, 0, 1, "time_s is not strictly increasing at sample " +
                                                 std::to_string(i));
    }
  }
  for (const auto& c : m.channels) {
    if (c.values.size() != m.time_s.size()) {
      throw MeasurementError(csv_path, 0, 0, "channel '" + c.column + "' has " +
                                                 std::to_string(c.values.size()) + " values for " +
                                                 std::to_string(m.time_s.size()) + " samples");
    }
  }
  {
    std::ofstream f(csv_path, std::ios::binary | std::ios::trunc);
    if (!f) throw MeasurementError(csv_path, 0, 0, "cannot write file");
    for (const auto& h : header_comment) f << "# " << h << "\n";
    f << "time_s";
    for (const auto& c : m.channels) f << "," << c.column;
    f << "\n";
    for (std::size_t i = 0; i < m.time_s.size(); ++i) {
      f << format_double(m.time_s[i]);
      for (const auto& c : m.channels) f << "," << format_double(c.values[i]);
      f << "\n";
    }
    if (!f) throw MeasurementError(csv_path, 0, 0, "write failed");
  }
  const std::string yaml = sidecar_path(csv_path);
  std::ofstream y(yaml, std::ios::binary | std::ios::trunc);
  if (!y) throw MeasurementError(yaml, 0, 0, "cannot write file");
  const Sidecar& s = m.sidecar;
  const auto quoted = [](const std::string& v) {
    std::string out = "\"";
    for (char ch : v) {
      if (ch == '"' || ch == '\\') out += '\\';
      if (ch == '\n') { out += "\\n"; continue; }
      out += ch;
    }
    return out + "\"";
  };
  y << "vehicle: " << quoted(s.vehicle) << "\n";
  y << "drive: " << (s.drive == Drive::Claw ? "claw" : "command") << "\n";
  y << "initial:\n";
  y << "  heading_deg: " << format_double(s.initial.heading_deg) << "\n";
  y << "  castor_deg: " << format_double(s.initial.castor_deg) << "\n";
  y << "  claw_x_m: " << format_double(s.initial.claw_x_m) << "\n";
  y << "  claw_y_m: " << format_double(s.initial.claw_y_m) << "\n";
  if (s.deck_mu) y << "deck_mu: " << format_double(*s.deck_mu) << "\n";
  y << "castor_locked: " << (s.castor_locked ? "true" : "false") << "\n";
  y << "inputs: [";
  for (std::size_t i = 0; i < s.inputs.size(); ++i) y << (i ? ", " : "") << s.inputs[i];
  y << "]\n";
  if (!s.noise.empty()) {
    y << "noise:\n";
    for (const auto& [col, sigma] : s.noise) y << "  " << col << ": " << format_double(sigma) << "\n";
  }
  if (!s.effects.empty()) {
    y << "model:\n  effects: [";
    for (std::size_t i = 0; i < s.effects.size(); ++i) y << (i ? ", " : "") << quoted(s.effects[i]);
    y << "]\n";
  }
  if (!s.notes.empty()) y << "notes: " << quoted(s.notes) << "\n";
  if (!y) throw MeasurementError(yaml, 0, 0, "write failed");
}

}  // namespace deckhand::workbench
