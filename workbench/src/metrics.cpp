#include "deckhand/workbench/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace deckhand::workbench {

ChannelMetrics channel_metrics(const std::vector<double>& measured, const std::vector<double>& model,
                               std::optional<double> noise_sigma) {
  if (measured.size() != model.size()) throw std::invalid_argument("channel_metrics: length mismatch");
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ChannelMetrics m;
  m.noise_sigma = noise_sigma;
  double sum_y = 0.0, sum_yh = 0.0;
  double y_min = std::numeric_limits<double>::infinity();
  double y_max = -y_min;
  std::size_t n = 0;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    if (!std::isfinite(measured[i]) || !std::isfinite(model[i])) continue;
    ++n;
    sum_y += measured[i];
    sum_yh += model[i];
    y_min = std::min(y_min, measured[i]);
    y_max = std::max(y_max, measured[i]);
  }
  m.samples = n;
  if (n == 0) {
    m.rms = m.nrmse = m.fit_percent = m.max_abs_error = m.bias = kNaN;
    m.theil_u = m.theil_bias_share = m.theil_variance_share = m.theil_covariance_share = kNaN;
    if (noise_sigma) m.rms_over_noise = kNaN;
    return m;
  }
  const double dn = static_cast<double>(n);
  const double mean_y = sum_y / dn;
  const double mean_yh = sum_yh / dn;
  double sse = 0.0, sst = 0.0, max_e = 0.0, sum_e = 0.0, sum_y2 = 0.0, sum_yh2 = 0.0;
  double var_y = 0.0, var_yh = 0.0, cov = 0.0;
  for (std::size_t i = 0; i < measured.size(); ++i) {
    if (!std::isfinite(measured[i]) || !std::isfinite(model[i])) continue;
    const double e = model[i] - measured[i];
    sse += e * e;
    sum_e += e;
    max_e = std::max(max_e, std::abs(e));
    sst += (measured[i] - mean_y) * (measured[i] - mean_y);
    sum_y2 += measured[i] * measured[i];
    sum_yh2 += model[i] * model[i];
    var_y += (measured[i] - mean_y) * (measured[i] - mean_y);
    var_yh += (model[i] - mean_yh) * (model[i] - mean_yh);
    cov += (measured[i] - mean_y) * (model[i] - mean_yh);
  }
  const double mse = sse / dn;
  m.rms = std::sqrt(mse);
  m.bias = sum_e / dn;
  m.max_abs_error = max_e;
  const double range = y_max - y_min;
  m.nrmse = range > 0.0 ? m.rms / range : kNaN;
  // Constant measurement (range exactly 0): fit % is undefined. Testing sst > 0 instead
  // would let the rounding error of the mean through (fit % of -1e15).
  m.fit_percent = range > 0.0 && sst > 0.0 ? 100.0 * (1.0 - std::sqrt(sse) / std::sqrt(sst)) : kNaN;
  const double denom = std::sqrt(sum_yh2 / dn) + std::sqrt(sum_y2 / dn);
  m.theil_u = denom > 0.0 ? m.rms / denom : kNaN;
  if (mse > 0.0) {
    const double s_y = std::sqrt(var_y / dn);
    const double s_yh = std::sqrt(var_yh / dn);
    const double d_mean = mean_yh - mean_y;
    m.theil_bias_share = d_mean * d_mean / mse;
    m.theil_variance_share = (s_yh - s_y) * (s_yh - s_y) / mse;
    // 2 (1 - rho) s_yh s_y = 2 (s_yh s_y - cov): computed directly, no division by s.
    m.theil_covariance_share = 2.0 * (s_yh * s_y - cov / dn) / mse;
  } else {
    m.theil_bias_share = m.theil_variance_share = m.theil_covariance_share = 0.0;
  }
  if (noise_sigma) m.rms_over_noise = *noise_sigma > 0.0 ? m.rms / *noise_sigma : kNaN;
  return m;
}

}  // namespace deckhand::workbench
