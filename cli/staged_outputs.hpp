// The output files of one command, written under temporary names next to their final
// paths and renamed into place only when the whole command has succeeded (commit()). A
// command that fails at any point (a refused input, a failed fit, a plot that cannot be
// written) leaves the disk as it was: the destructor removes the temporary files and any
// folder stage() had to create. Refused before any work: two outputs to the same path and
// an output that is one of the command's input files.
#pragma once

#include <string>
#include <vector>

namespace deckhand::cli {

class StagedOutputs {
 public:
  // `inputs`: the files the command reads (never overwritten).
  explicit StagedOutputs(std::vector<std::string> inputs = {});
  ~StagedOutputs();
  StagedOutputs(const StagedOutputs&) = delete;
  StagedOutputs& operator=(const StagedOutputs&) = delete;

  // The temporary path to write instead of `final_path` (same folder and extension).
  // `option` names the output in errors (e.g. "--out"). Empty `final_path`: returns "".
  std::string stage(const std::string& final_path, const std::string& option);
  // A measurement CSV and its YAML sidecar (same stem, .yaml): the temporary CSV path,
  // whose sidecar (same stem) is staged too.
  std::string stage_measurement(const std::string& csv_path, const std::string& option);

  // Renames every staged file into place. Throws std::runtime_error if a rename fails.
  void commit();

 private:
  struct Entry {
    std::string temp;
    std::string final_path;
  };
  void claim(const std::string& final_path, const std::string& option);
  std::string temp_for(const std::string& final_path) const;

  std::vector<std::string> inputs_;     // canonical
  std::vector<std::string> claimed_;    // canonical final paths
  std::vector<Entry> entries_;
  std::vector<std::string> created_dirs_;
  bool committed_ = false;
};

}  // namespace deckhand::cli
