// `deckhand mcap info FILE`, `deckhand mcap recover IN --out OUT` and `deckhand mcap export FILE
// --out run.csv`: thin adapters over deckhand::mcap (recorder/mcap) and
// deckhand::record_export (recorder/export).
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "cli/staged_outputs.hpp"
#include "deckhand/mcap/info.hpp"
#include "deckhand/mcap/recover.hpp"
#include "deckhand/record_export/measurement_export.hpp"

namespace deckhand::cli {
namespace {

struct McapInfoArgs {
  std::string file;
  bool verify = false;
};

struct McapRecoverArgs {
  std::string in;
  std::string out;
  std::string compression;
};

// 0: the file is complete and undamaged; 2: it was described as far as it is readable.
int run_info(const McapInfoArgs& a) {
  const mcap::FileInfo fi = mcap::file_info(a.file, a.verify);
  std::cout << mcap::format_info(fi);
  return fi.damage.empty() && fi.complete && fi.data_crc_problem.empty() ? 0 : 2;
}

int run_recover(const McapRecoverArgs& a) {
  mcap::RecoverOptions opt;
  if (!a.compression.empty()) opt.compression = mcap::parse_compression(a.compression);
  const mcap::RecoveryReport rep = mcap::recover(a.in, a.out, opt);
  std::cout << rep.describe();
  return 0;
}

struct McapExportArgs {
  std::string file;
  std::string out;
  record_export::ExportOptions options;
  double rate_hz = 0.0;
};

int run_export(McapExportArgs a) {
  std::vector<std::string> inputs = {a.file};
  if (!a.options.scenario_path.empty()) inputs.push_back(a.options.scenario_path);
  StagedOutputs outputs(inputs);
  const std::string csv = outputs.stage_measurement(a.out, "--out");
  if (a.rate_hz > 0.0) a.options.output_rate_hz = a.rate_hz;
  const record_export::ExportSummary sum = record_export::export_measurement(a.file, csv, a.options);
  outputs.commit();
  std::cout << sum.describe() << "wrote " << a.out << " and its sidecar\n";
  return 0;
}

}  // namespace

void add_mcap_commands(CLI::App& app) {
  auto* mcap = app.add_subcommand("mcap", "MCAP recordings: information, recovery of unclosed or damaged files, export to a measurement");
  mcap->require_subcommand(1);
  {
    auto a = std::make_shared<McapInfoArgs>();
    auto* cmd = mcap->add_subcommand(
        "info", "Topics, schemas, message counts, rates, time range, chunk statistics and damage of an MCAP file "
                "(exit code 2 when the file is unclosed or damaged)");
    cmd->add_option("file", a->file, "MCAP file (also an unclosed <name>.part)")->required()->check(CLI::ExistingFile);
    cmd->add_flag("--verify", a->verify,
                  "Also recompute the data-section CRC-32 (covers the records outside chunks; reads the whole file)");
    cmd->callback([a] {
      const int rc = run_info(*a);
      if (rc != 0) throw CLI::RuntimeError(rc);
    });
  }
  {
    auto a = std::make_shared<McapRecoverArgs>();
    auto* cmd = mcap->add_subcommand(
        "recover", "Rebuild an indexed MCAP file from an unclosed or damaged one; report exactly what was lost");
    cmd->add_option("in", a->in, "Damaged or unclosed MCAP file (e.g. a recorder's <name>.part)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--out", a->out, "Recovered file to write")->required();
    cmd->add_option("--compression", a->compression, "Chunk compression of the output (default: the input's)")
        ->check(CLI::IsMember({"none", "lz4", "zstd"}));
    cmd->callback([a] {
      const int rc = run_recover(*a);
      if (rc != 0) throw CLI::RuntimeError(rc);
    });
  }
  {
    auto a = std::make_shared<McapExportArgs>();
    auto* cmd = mcap->add_subcommand(
        "export", "A recorded run to the measurement CSV format with its YAML sidecar (for deckhand compare / diagnose)");
    cmd->add_option("file", a->file, "MCAP recording (deckhand record, deckhand launch --record)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--out", a->out, "Measurement CSV to write (sidecar: same stem, .yaml)")->required();
    cmd->add_option("--scenario", a->options.scenario_path, "Scenario of the run (default: the one the recording names)")
        ->check(CLI::ExistingFile);
    cmd->add_option("--vehicle-id", a->options.vehicle_id, "Vehicle to export (the DDS key)");
    cmd->add_option("--rate-hz", a->rate_hz, "Output rate (default: the scenario's)")
        ->check(plausible_positive(config::Quantity::kRate_Hz));
    cmd->add_option("--tire-model", a->options.tire_model, "Tire model the run used (sidecar)");
    cmd->add_option("--effects", a->options.effects, "Effects the run used, relative to the default model (sidecar)");
    cmd->callback([a] {
      const int rc = run_export(*a);
      if (rc != 0) throw CLI::RuntimeError(rc);
    });
  }
}

}  // namespace deckhand::cli
