// JSON documents for scripts: `compare --json` (per-channel metrics, worst windows) and
// `diagnose --json` (verdict and ranking). NaN values are written as null.
//
// compare: {"kind":"compare","effects":[...],"channels":[{"column","unit","samples","rms",
//   "nrmse","nrmse_normalisation":"measured range","fit_percent","max_abs_error","bias",
//   "theil_u","theil_bias_share","theil_variance_share","theil_covariance_share",
//   "noise_sigma","rms_over_noise"}...],"worst_windows":[{"start_s","end_s","energy","share","phase"}]}
// diagnose: {"kind":"diagnose","verdict","reason","confidence","samples","rss_baseline",
//   "noise_p_value","within_noise","posterior_none","model_error_excess",
//   "model_error_tempering","candidates":[{"rank","name",
//   "parameters":{name:{"value","unit","lower","upper","start"}},"error_reduction",
//   "rms_reduction","delta_bic","lr_statistic","p_value","p_adjusted","significant",
//   "signature_match","posterior","confounded_with":[...],"evaluations"}],
//   "confounded":[{"a","b","cosine","distinguishing_phase"}]}
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "deckhand/workbench/diagnose.hpp"
#include "deckhand/workbench/metrics.hpp"
#include "deckhand/workbench/phases.hpp"

namespace deckhand::workbench {

nlohmann::json metrics_to_json(const ChannelMetrics& m);
nlohmann::json compare_to_json(const std::vector<ChannelMetrics>& channels,
                               const std::vector<FailureWindow>& windows,
                               const std::vector<std::string>& effects = {});
nlohmann::json diagnose_to_json(const DiagnoseResult& result);

// Writes `doc` (indented) to `path`; throws std::runtime_error naming the path on failure.
void write_json(const nlohmann::json& doc, const std::string& path);

}  // namespace deckhand::workbench
