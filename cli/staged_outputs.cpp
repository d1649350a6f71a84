#include "cli/staged_outputs.hpp"

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace deckhand::cli {
namespace {

namespace fs = std::filesystem;

std::string canonical(const std::string& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal().string() : c.string();
}

}  // namespace

StagedOutputs::StagedOutputs(std::vector<std::string> inputs) {
  for (const auto& i : inputs) inputs_.push_back(canonical(i));
}

StagedOutputs::~StagedOutputs() {
  if (committed_) return;
  std::error_code ec;
  for (const auto& e : entries_) fs::remove(e.temp, ec);
  for (auto it = created_dirs_.rbegin(); it != created_dirs_.rend(); ++it) fs::remove(*it, ec);  // only if empty
}

void StagedOutputs::claim(const std::string& final_path, const std::string& option) {
  const std::string c = canonical(final_path);
  if (std::find(inputs_.begin(), inputs_.end(), c) != inputs_.end()) {
    throw CLI::ValidationError(option, "'" + final_path + "' is an input of this command: it would be overwritten");
  }
  if (std::find(claimed_.begin(), claimed_.end(), c) != claimed_.end()) {
    throw CLI::ValidationError(option, "'" + final_path + "' is written twice by this command (two outputs, one path)");
  }
  std::error_code ec;
  if (fs::is_directory(c, ec)) throw CLI::ValidationError(option, "'" + final_path + "' is a folder");
  claimed_.push_back(c);
}

std::string StagedOutputs::temp_for(const std::string& final_path) const {
  const fs::path p(final_path);
  const std::string name = ".deckhand-partial-" + std::to_string(::getpid()) + "-" + p.stem().string() +
                           p.extension().string();
  return (p.parent_path() / name).string();
}

std::string StagedOutputs::stage(const std::string& final_path, const std::string& option) {
  if (final_path.empty()) return "";
  claim(final_path, option);
  const fs::path parent = fs::path(final_path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    // Create missing folders one by one, remembering them for a rollback.
    std::vector<fs::path> missing;
    for (fs::path d = fs::absolute(parent); !d.empty() && !fs::exists(d, ec); d = d.parent_path()) {
      missing.push_back(d);
      if (d == d.parent_path()) break;
    }
    for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
      if (!fs::create_directory(*it, ec) && ec) {
        throw CLI::ValidationError(option, "cannot create the folder '" + it->string() + "': " + ec.message());
      }
      created_dirs_.push_back(it->string());
    }
    if (!fs::is_directory(parent, ec)) throw CLI::ValidationError(option, "'" + parent.string() + "' is not a folder");
  }
  const std::string temp = temp_for(final_path);
  entries_.push_back({temp, final_path});
  return temp;
}

std::string StagedOutputs::stage_measurement(const std::string& csv_path, const std::string& option) {
  const std::string temp = stage(csv_path, option);
  fs::path side(csv_path);
  side.replace_extension(".yaml");
  claim(side.string(), option + " (its sidecar)");
  fs::path temp_side(temp);
  temp_side.replace_extension(".yaml");
  entries_.push_back({temp_side.string(), side.string()});
  return temp;
}

void StagedOutputs::commit() {
  for (const auto& e : entries_) {
    std::error_code ec;
    if (!fs::exists(e.temp, ec)) continue;  // an optional output the command did not write
    fs::rename(e.temp, e.final_path, ec);
    if (ec) throw std::runtime_error("cannot move the output into place as '" + e.final_path + "': " + ec.message());
  }
  committed_ = true;
}

}  // namespace deckhand::cli
