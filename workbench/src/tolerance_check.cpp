#include "deckhand/workbench/tolerance_check.hpp"

#include <cmath>
#include <stdexcept>

namespace deckhand::workbench {
namespace {

const ChannelComparison* find_column(const CompareResult& r, const std::string& column) {
  for (const auto& c : r.channels) {
    if (c.column == column) return &c;
  }
  return nullptr;
}

// The scale a difference is measured against: the noise sigma, else the RMS error.
double scale_of(const ChannelComparison& c) {
  if (c.metrics.noise_sigma && *c.metrics.noise_sigma > 0.0) return *c.metrics.noise_sigma;
  return c.metrics.rms;
}

}  // namespace

ToleranceCheck tolerance_check(const CompareResult& a, const CompareResult& b, const ToleranceCheckOptions& options) {
  if (a.time_s != b.time_s) throw std::invalid_argument("tolerance_check: the two comparisons have different sample times");
  const std::size_t n = a.time_s.size();
  // Per sample: the channel with the largest difference over its sigma.
  std::vector<double> worst(n, 0.0), worst_diff(n, 0.0);
  std::vector<const ChannelComparison*> worst_channel(n, nullptr);
  ToleranceCheck out;
  for (const auto& ca : a.channels) {
    const ChannelComparison* cb = find_column(b, ca.column);
    const double s = scale_of(ca);
    if (cb == nullptr || !(s > 0.0) || !std::isfinite(s)) continue;
    for (std::size_t k = 0; k < n && k < ca.model.size() && k < cb->model.size(); ++k) {
      const double d = std::abs(ca.model[k] - cb->model[k]);
      if (!std::isfinite(d)) continue;
      const double r = d / s;
      if (r > worst[k]) {
        worst[k] = r;
        worst_diff[k] = d;
        worst_channel[k] = &ca;
      }
      if (r > out.worst_over_sigma) {
        out.worst_over_sigma = r;
        out.worst_difference = d;
        out.worst_column = ca.column;
      }
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (!(worst[k] > options.sensitive_fraction)) continue;
    const double t = a.time_s[k];
    if (out.windows.empty() || t - out.windows.back().end_s > options.merge_gap_s) {
      out.windows.push_back({t, t, "", 0.0, 0.0});
    }
    SensitiveWindow& w = out.windows.back();
    w.end_s = t;
    if (worst[k] > w.worst_over_sigma) {
      w.worst_over_sigma = worst[k];
      w.worst_difference = worst_diff[k];
      w.worst_column = worst_channel[k]->column;
    }
  }
  return out;
}

}  // namespace deckhand::workbench
