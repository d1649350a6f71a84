#include "deckhand/measurement/channel_catalogue.hpp"

namespace deckhand::measurement {

std::string column_name(const Channel& c) {
  std::string s(c.name);
  if (!c.unit.empty()) s += "_" + std::string(c.unit);
  return s;
}

const Channel* find_channel(std::string_view name) {
  for (const Channel& c : kChannels) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

const Channel* find_column(std::string_view column) {
  for (const Channel& c : kChannels) {
    if (column_name(c) == column) return &c;
  }
  return nullptr;
}

std::size_t index_of(const Channel& c) { return static_cast<std::size_t>(&c - kChannels); }

ColumnParts split_column(std::string_view column) {
  if (const Channel* c = find_channel(column); c != nullptr && c->unit.empty()) return {std::string(column), ""};
  const std::size_t us = column.rfind('_');
  if (us == std::string_view::npos) return {std::string(column), ""};
  return {std::string(column.substr(0, us)), std::string(column.substr(us + 1))};
}

Dimension dimension(const Channel& c) {
  const std::string_view u = c.unit;
  if (u == "m") return Dimension::kLength;
  if (u == "mps") return Dimension::kSpeed;
  if (u == "N") return Dimension::kForce;
  if (u == "Nm") return Dimension::kTorque;
  if (u == "deg") return Dimension::kAngle;
  if (u == "degps" || u == "radps") return Dimension::kAngleRate;
  return Dimension::kDimensionless;
}

bool drives_model(const Channel& c, Drive drive) {
  switch (c.role) {
    case Role::kInput: return true;
    case Role::kClawInput: return drive == Drive::kClaw;
    case Role::kCommandInput: return drive == Drive::kCommand;
    case Role::kOutput: return false;
  }
  return false;
}

bool run_writes(const Channel& c, Drive drive) {
  return c.batch == Batch::kWritten && (c.role != Role::kCommandInput || drive == Drive::kCommand);
}

std::vector<std::string> run_columns(Drive drive) {
  std::vector<std::string> n = {std::string(kTimeColumn)};
  for (const Channel& c : kChannels) {
    if (run_writes(c, drive)) n.push_back(column_name(c));
  }
  return n;
}

std::vector<std::string> run_measurement_columns(Drive drive) {
  std::vector<std::string> n = {std::string(kTimeColumn)};
  for (const Channel& c : kChannels) {
    if (run_writes(c, drive) && c.scope == Scope::kMeasured) n.push_back(column_name(c));
  }
  return n;
}

std::vector<std::string> run_input_columns(Drive drive) {
  std::vector<std::string> own, others;
  for (const Channel& c : kChannels) {
    if (!run_writes(c, drive) || !drives_model(c, drive)) continue;
    (c.role == Role::kInput ? others : own).push_back(column_name(c));
  }
  own.insert(own.end(), others.begin(), others.end());
  return own;
}

}  // namespace deckhand::measurement
