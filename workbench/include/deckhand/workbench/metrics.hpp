// Per-channel error metrics between a measured and a model time series sampled at the
// same times. Only samples where both are finite count.
//
// Convention: error e = model - measured (positive = the model reads high).
//   RMS    = sqrt(mean(e^2))
//   NRMSE  = RMS / (max(y) - min(y)), normalised by the MEASURED RANGE over the used samples
//   fit %  = 100 (1 - ||e|| / ||y - mean(y)||)  (100 = perfect, 0 = no better than the mean,
//            negative = worse); NaN if the measurement is constant (max(y) = min(y))
//   max    = max |e|;  bias = mean(e)
//   Theil's inequality coefficient U = RMS / (sqrt(mean(yhat^2)) + sqrt(mean(y^2))), and the
//   decomposition of the mean square error MSE = (mean(yhat) - mean(y))^2 + (s_yhat - s_y)^2
//   + 2 (1 - rho) s_yhat s_y (population moments; Theil, "Applied Economic Forecasting",
//   1966): bias share U_M, variance share U_S, covariance share U_C, summing to 1.
//   With a known noise sigma: RMS / sigma (about 1 when only noise remains).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace deckhand::workbench {

struct ChannelMetrics {
  std::string column;
  std::string unit;
  std::size_t samples = 0;       // samples used (both finite)
  double rms = 0.0;
  double nrmse = 0.0;            // RMS / measured range
  double fit_percent = 0.0;
  double max_abs_error = 0.0;
  double bias = 0.0;             // mean(model - measured)
  double theil_u = 0.0;
  double theil_bias_share = 0.0;
  double theil_variance_share = 0.0;
  double theil_covariance_share = 0.0;
  std::optional<double> noise_sigma;
  std::optional<double> rms_over_noise;
};

// Throws std::invalid_argument if lengths differ. With no usable sample every metric is NaN.
ChannelMetrics channel_metrics(const std::vector<double>& measured, const std::vector<double>& model,
                               std::optional<double> noise_sigma = std::nullopt);

}  // namespace deckhand::workbench
