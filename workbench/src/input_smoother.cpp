#include "deckhand/workbench/input_smoother.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace deckhand::workbench {

namespace {

constexpr int kOrder = 3;  // state: position and its first kOrder - 1 derivatives
using Vec3 = Eigen::Matrix<double, kOrder, 1>;
using Mat3 = Eigen::Matrix<double, kOrder, kOrder>;

double factorial(int m) {
  double f = 1.0;
  for (int i = 2; i <= m; ++i) f *= i;
  return f;
}

// Integrated white noise of order kOrder: F_ij = h^(j-i) / (j-i)!,
// Q_ij = q h^(2N-1-i-j) / ((N-1-i)! (N-1-j)! (2N-1-i-j)).
Mat3 transition(double h) {
  Mat3 F = Mat3::Zero();
  for (int i = 0; i < kOrder; ++i) {
    for (int j = i; j < kOrder; ++j) F(i, j) = std::pow(h, j - i) / factorial(j - i);
  }
  return F;
}

Mat3 process_noise(double h, double q) {
  Mat3 Q;
  constexpr int N = kOrder;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      const int e = 2 * N - 1 - i - j;
      Q(i, j) = q * std::pow(h, e) / (factorial(N - 1 - i) * factorial(N - 1 - j) * e);
    }
  }
  return Q;
}

struct Pass {
  std::vector<Vec3> x;        // smoothed states (after smooth()), else filtered
  double log_likelihood = 0.0;
};

// Kalman filter (q[k]: process noise of the step into sample k), optionally followed by the
// RTS backward pass. Start: position from the first sample, rate and acceleration free on
// the scale of the record (range over duration).
Pass run(const std::vector<double>& t, const std::vector<double>& y, double r, const std::vector<double>& q,
         bool smooth) {
  const std::size_t n = t.size();
  const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
  const double span_s = std::max(t.back() - t.front(), 1e-9);
  const double scale = std::max(*hi - *lo, 10.0 * std::sqrt(r));
  Vec3 x = Vec3::Zero();
  x(0) = y[0];
  Mat3 P = Mat3::Zero();
  P(0, 0) = r;
  for (int i = 1; i < kOrder; ++i) P(i, i) = std::pow(std::pow(10.0, i) * scale / std::pow(span_s, i), 2);
  Pass out;
  std::vector<Vec3> x_pred, x_filt;
  std::vector<Mat3> P_pred, P_filt;
  if (smooth) {
    x_pred.resize(n);
    x_filt.resize(n);
    P_pred.resize(n);
    P_filt.resize(n);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (k > 0) {
      const Mat3 F = transition(t[k] - t[k - 1]);
      x = F * x;
      P = F * P * F.transpose() + process_noise(t[k] - t[k - 1], q[k]);
    }
    if (smooth) {
      x_pred[k] = x;
      P_pred[k] = P;
    }
    if (k > 0) {  // the first sample set the start
      const double s = P(0, 0) + r;
      const double e = y[k] - x(0);
      out.log_likelihood -= 0.5 * (std::log(s) + e * e / s);
      const Vec3 K = P.col(0) / s;
      x += K * e;
      P -= K * P.row(0);
      P = 0.5 * (P + P.transpose());
    }
    if (smooth) {
      x_filt[k] = x;
      P_filt[k] = P;
    }
  }
  if (!smooth) return out;
  out.x.resize(n);
  out.x[n - 1] = x_filt[n - 1];
  for (std::size_t k = n - 1; k-- > 0;) {
    const Mat3 F = transition(t[k + 1] - t[k]);
    const Mat3 C = P_filt[k] * F.transpose() * P_pred[k + 1].ldlt().solve(Mat3::Identity());
    out.x[k] = x_filt[k] + C * (out.x[k + 1] - x_pred[k + 1]);
  }
  return out;
}

double rss(const std::vector<double>& y, const std::vector<Vec3>& x) {
  double s = 0.0;
  for (std::size_t k = 0; k < y.size(); ++k) s += (y[k] - x[k](0)) * (y[k] - x[k](0));
  return s;
}

// The l1 fit for one lambda by iteratively reweighted smoothing (majorise-minimise: the
// penalty lambda |da| is bounded by a quadratic with variance |da_prev| / lambda, i.e. a
// process noise q_k = |da_k| / (lambda h_k) on the step's acceleration increment).
Pass l1_fit(const std::vector<double>& t, const std::vector<double>& y, double r, double q_start, double q_min,
            double lambda, int iterations, std::vector<double>& q) {
  q.assign(t.size(), q_start);
  Pass p;
  for (int it = 0; it < iterations; ++it) {
    p = run(t, y, r, q, true);
    for (std::size_t k = 1; k < t.size(); ++k) {
      const double da = std::abs(p.x[k](kOrder - 1) - p.x[k - 1](kOrder - 1));
      q[k] = std::max(q_min, da / (lambda * (t[k] - t[k - 1])));
    }
  }
  return run(t, y, r, q, true);
}

}  // namespace

SmoothedInput smooth_input(const std::vector<double>& t, const std::vector<double>& y, double sigma,
                           const SmootherOptions& opt) {
  const std::size_t n = t.size();
  if (y.size() != n || n < 3) throw std::invalid_argument("smooth_input: need at least 3 samples, time and value of equal length");
  if (!(sigma > 0.0) || !std::isfinite(sigma)) throw std::invalid_argument("smooth_input: sigma must be positive");
  for (std::size_t k = 0; k < n; ++k) {
    if (!std::isfinite(y[k]) || !std::isfinite(t[k])) throw std::invalid_argument("smooth_input: non-finite sample");
    if (k > 0 && !(t[k] > t[k - 1])) throw std::invalid_argument("smooth_input: times not strictly increasing");
  }
  if (!(opt.log10_q_step > 0.0) || !(opt.log10_q_hi >= opt.log10_q_lo) || opt.irls_iterations < 1) {
    throw std::invalid_argument("smooth_input: bad options");
  }
  const double r = sigma * sigma;
  // 1. One q for the record: maximum of the innovations likelihood over the grid.
  double q0 = r * std::pow(10.0, opt.log10_q_lo);
  double best = -std::numeric_limits<double>::infinity();
  for (double lq = opt.log10_q_lo; lq <= opt.log10_q_hi + 1e-9; lq += opt.log10_q_step) {
    const double q = r * std::pow(10.0, lq);
    const double ll = run(t, y, r, std::vector<double>(n, q), false).log_likelihood;
    if (ll > best) {
      best = ll;
      q0 = q;
    }
  }
  SmoothedInput out;
  std::vector<double> q;
  Pass p = run(t, y, r, std::vector<double>(n, q0), true);
  q.assign(n, q0);
  if (opt.adaptive) {
    // 2. l1 on the acceleration increments; lambda by two-fold cross-validation (fit the
    // even samples, predict the odd ones from the nearest fitted state, and back).
    std::vector<double> da;
    for (std::size_t k = 1; k < n; ++k) da.push_back(std::abs(p.x[k](kOrder - 1) - p.x[k - 1](kOrder - 1)) / (t[k] - t[k - 1]));
    std::nth_element(da.begin(), da.begin() + static_cast<std::ptrdiff_t>(da.size() / 2), da.end());
    const double da_med = std::max(da[da.size() / 2], std::numeric_limits<double>::min());
    const double log_lambda0 = std::log10(da_med / q0);  // q_k ~ q0 on a typical step
    const double q_min = q0 * opt.q_floor_fraction;
    std::vector<double> t_half[2], y_half[2];
    for (std::size_t k = 0; k < n; ++k) {
      t_half[k % 2].push_back(t[k]);
      y_half[k % 2].push_back(y[k]);
    }
    double best_cv = std::numeric_limits<double>::infinity();
    double best_log_lambda = log_lambda0;
    std::vector<double> q_try;
    if (t_half[1].size() >= 3) {
      for (double ll = log_lambda0 - opt.lambda_decades_below; ll <= log_lambda0 + opt.lambda_decades_above + 1e-9;
           ll += opt.lambda_step_decades) {
        double cv = 0.0;
        for (int fold = 0; fold < 2; ++fold) {
          const auto& tf = t_half[fold];
          const Pass pf = l1_fit(tf, y_half[fold], r, q0, q_min, std::pow(10.0, ll), opt.irls_iterations, q_try);
          const auto& tp = t_half[1 - fold];
          const auto& yp = y_half[1 - fold];
          for (std::size_t i = 0; i < tp.size(); ++i) {
            auto it = std::lower_bound(tf.begin(), tf.end(), tp[i]);
            std::size_t j = static_cast<std::size_t>(it - tf.begin());
            if (j == tf.size() || (j > 0 && tp[i] - tf[j - 1] < tf[j] - tp[i])) j = j == 0 ? 0 : j - 1;
            const double h = tp[i] - tf[j];
            const double pred = (transition(h) * pf.x[j])(0);
            cv += (yp[i] - pred) * (yp[i] - pred);
          }
        }
        if (cv < best_cv) {
          best_cv = cv;
          best_log_lambda = ll;
        }
      }
      p = l1_fit(t, y, r, q0, q_min, std::pow(10.0, best_log_lambda), opt.irls_iterations, q);
    }
  }
  out.values.resize(n);
  out.rates.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    out.values[k] = p.x[k](0);
    out.rates[k] = p.x[k](1);
  }
  out.jerk_psd = n > 1 ? *std::max_element(q.begin() + 1, q.end()) : q0;
  out.residual_rms = std::sqrt(rss(y, p.x) / static_cast<double>(n));
  return out;
}

}  // namespace deckhand::workbench
