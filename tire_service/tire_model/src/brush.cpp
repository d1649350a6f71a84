// Brush / TreadSim steady-state model: see brush.hpp for the equations, frames and sources.
#include "deckhand/tire_model/brush.hpp"
#include "deckhand/numeric/require.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace deckhand::tire_model {
namespace {

// Locked wheel: the belt speed is floored at this fraction of the largest base sliding speed,
// so the theoretical slips stay finite (<= 1e9) and the whole patch slides.
constexpr double kBeltSpeedFloorRatio = 1e-9;
// Effective rolling radius: vertical deflection limited to this fraction of R0.
constexpr double kMaxDeflectionFraction = 0.5;
// re = R0 - delta * kRollingRadiusDeflectionShare (Pacejka ch. 9: about one third).
constexpr double kRollingRadiusDeflectionShare = 1.0 / 3.0;
// Sliding projection: Newton iterations on the friction-limit condition and relative tolerance.
constexpr int kProjectionMaxIterations = 40;
constexpr double kProjectionRelTolerance = 1e-12;
// Brush theory: contact-length exponent a ~ Fz^kContactLengthExponent.
constexpr double kContactLengthExponent = 0.5;
// Analytic brush peak slip sigma = 1/theta is capped below 1 for the peak-kappa conversion.
constexpr double kMaxPeakSigmaX = 0.999;

void require_positive(double value, const char* field) { numeric::require_positive(value, "brush model", field); }

// Load-dependent brush parameters at one normal load.
struct PatchAtLoad {
  double half_length_m;     // a
  double stiffness_x_N_per_m2;  // c_px, whole tread, per unit length
  double stiffness_y_N_per_m2;  // c_py
  double rolling_radius_m;  // re
};

class BrushModel final : public SteadyStateModel {
 public:
  BrushModel(const TireData& data, const BrushParameters& params)
      : p_(data.properties), params_(params) {
    require_positive(p_.contact_half_length_m, "contact_half_length_m");
    require_positive(p_.width_m, "width_m");
    require_positive(p_.nominal_load_N, "nominal_load_N");
    require_positive(p_.unloaded_radius_m, "unloaded_radius_m");
    require_positive(p_.lateral.cornering_stiffness_N_per_rad, "lateral.cornering_stiffness_N_per_rad");
    require_positive(p_.longitudinal.slip_stiffness_N, "longitudinal.slip_stiffness_N");
    if (params_.rows < 1) {
      throw std::invalid_argument("brush model: rows must be >= 1, got " + std::to_string(params_.rows));
    }
    if (params_.elements_per_row < 2) {
      throw std::invalid_argument("brush model: elements_per_row must be >= 2, got " +
                                  std::to_string(params_.elements_per_row));
    }
    if (!(params_.edge_pressure_ratio >= 0.0) || !std::isfinite(params_.edge_pressure_ratio)) {
      throw std::invalid_argument("brush model: edge_pressure_ratio must be finite and >= 0, got " +
                                  std::to_string(params_.edge_pressure_ratio));
    }
    if (p_.lateral.camber_stiffness_N_per_rad < 0.0 || p_.load_sensitivity.c2_N < 0.0 ||
        p_.vertical_stiffness_N_per_m < 0.0) {
      throw std::invalid_argument(
          "brush model: camber_stiffness_N_per_rad, load_sensitivity.c2_N and vertical_stiffness_N_per_m must be >= 0");
    }

    // Element centres along a row (midpoints of equal segments), as x / a, and load shares
    // proportional to the parabola, normalised to sum to 1.
    const int n = params_.elements_per_row;
    xi_.resize(static_cast<size_t>(n));
    load_share_.resize(static_cast<size_t>(n));
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double xi = 1.0 - (2.0 * i + 1.0) / n;  // from the leading edge (+1) to the rear
      xi_[static_cast<size_t>(i)] = xi;
      load_share_[static_cast<size_t>(i)] = 1.0 - xi * xi;
      sum += 1.0 - xi * xi;
    }
    for (double& s : load_share_) s /= sum;

    // Rows: centres across the width (as y / b, b = width/2) and load shares of the lateral profile.
    const int m = params_.rows;
    eta_.resize(static_cast<size_t>(m));
    row_share_.resize(static_cast<size_t>(m));
    sum = 0.0;
    for (int j = 0; j < m; ++j) {
      const double eta = -1.0 + (2.0 * j + 1.0) / m;
      const double w = 1.0 - (1.0 - params_.edge_pressure_ratio) * eta * eta;
      eta_[static_cast<size_t>(j)] = eta;
      row_share_[static_cast<size_t>(j)] = w;
      sum += w;
    }
    if (!(sum > 0.0)) throw std::invalid_argument("brush model: lateral pressure profile sums to zero");
    for (double& s : row_share_) s /= sum;

    // Camber reduction factor from the data's camber stiffness at Fz0 (brush.hpp).
    const PatchAtLoad p0 = patch_at(p_.nominal_load_N);
    const double rigid_camber_stiffness =
        p_.lateral.cornering_stiffness_N_per_rad * p0.half_length_m / (3.0 * p0.rolling_radius_m);
    camber_factor_ = p_.lateral.camber_stiffness_N_per_rad > 0.0
                         ? p_.lateral.camber_stiffness_N_per_rad / rigid_camber_stiffness
                         : 1.0;
  }

  std::string_view name() const override { return "brush"; }

  double nominal_load_N() const override { return p_.nominal_load_N; }

  double effective_rolling_radius_m(double fz_N) const override {
    const double r0 = p_.unloaded_radius_m;
    if (!(p_.vertical_stiffness_N_per_m > 0.0) || !(fz_N > 0.0)) return r0;
    const double deflection = std::min(fz_N / p_.vertical_stiffness_N_per_m, kMaxDeflectionFraction * r0);
    return r0 - kRollingRadiusDeflectionShare * deflection;
  }

  ForceMoment evaluate(const SlipInputs& in, const SteadyStateOptions& opt) const override {
    ForceMoment out;
    if (!(in.fz_N > 0.0) || !(in.mu > 0.0)) return out;
    const double fz0 = p_.nominal_load_N;
    const double fz = opt.load_sensitivity ? in.fz_N : fz0;
    const double load_scale = opt.load_sensitivity ? 1.0 : in.fz_N / fz0;
    const PatchAtLoad patch = patch_at(fz);
    const double a = patch.half_length_m;
    const double b = 0.5 * p_.width_m;

    // Velocities over |Vc| (brush.hpp).
    const double cos_a = std::cos(in.alpha_rad);
    const double sin_a = std::sin(in.alpha_rad);
    const double dir = in.vcx_mps < 0.0 ? -1.0 : 1.0;
    double vs_x = -in.kappa * cos_a;
    double vs_y = -sin_a;
    double rho = (dir + in.kappa) * cos_a;
    const double omega_camber = -(rho / patch.rolling_radius_m) * std::sin(in.gamma_rad);
    const double omega_z = -in.phi_per_m * dir * cos_a;
    const double omega_turn = opt.turn_slip ? omega_z - omega_camber : 0.0;
    const double omega = omega_turn + camber_factor_ * omega_camber;

    // Rolling backward: half turn about z (brush.hpp).
    const bool reversed = rho < 0.0;
    if (reversed) {
      vs_x = -vs_x;
      vs_y = -vs_y;
      rho = -rho;
    }
    const double max_base_speed = std::hypot(vs_x, vs_y) + std::abs(omega) * std::hypot(a, b);
    rho = std::max(rho, kBeltSpeedFloorRatio * max_base_speed);
    if (!(rho > 0.0)) return out;  // nothing moves: no slip, no force

    // Sticking deflection rates per unit belt travel: du/ds = (sx + w y, sy - w x).
    const double sx = -vs_x / rho;
    const double sy = -vs_y / rho;
    const double w = omega / rho;

    const int n = params_.elements_per_row;
    const int m = params_.rows;
    const double dx = 2.0 * a / n;
    // Element spring stiffness (N/m) of one element of one row.
    const double kx = patch.stiffness_x_N_per_m2 * dx / m;
    const double ky = patch.stiffness_y_N_per_m2 * dx / m;
    const double inv_kx = 1.0 / kx, inv_ky = 1.0 / ky;
    const double mu_fz = in.mu * fz;

    double fx = 0.0, fy = 0.0, mz = 0.0;
    for (int j = 0; j < m; ++j) {
      const double y = eta_[static_cast<size_t>(j)] * b;
      const double row_limit = mu_fz * row_share_[static_cast<size_t>(j)];
      const double rate_x = sx + w * y;
      double ux = 0.0, uy = 0.0;
      double x_prev = a;  // the element enters at the leading edge undeflected
      for (int i = 0; i < n; ++i) {
        const double x = xi_[static_cast<size_t>(i)] * a;
        const double step = x_prev - x;
        const double x_mid = 0.5 * (x + x_prev);  // rates are linear in x: midpoint is exact
        const double ux_prev = ux, uy_prev = uy;
        ux += rate_x * step;
        uy += (sy - w * x_mid) * step;
        const double limit = row_limit * load_share_[static_cast<size_t>(i)];
        double ex = kx * ux, ey = ky * uy;
        if (ex * ex + ey * ey > limit * limit) {
          // Sliding: the slip direction is taken from the base velocity at the element
          // itself, not averaged over the step behind it (that would lag the sliding
          // direction by half an element where it turns along the row, e.g. in spin).
          ux = ux_prev + rate_x * step;
          uy = uy_prev + (sy - w * x) * step;
          project_to_friction_limit(ux, uy, inv_kx, inv_ky, limit);
          ex = kx * ux;
          ey = ky * uy;
        }
        fx += ex;
        fy += ey;
        mz += (x + ux) * ey - (y + uy) * ex;  // the force acts at the tread tip
        x_prev = x;
      }
    }
    if (reversed) {
      fx = -fx;
      fy = -fy;
    }
    out.fx_N = load_scale * fx;
    out.fy_N = load_scale * fy;
    out.mz_Nm = load_scale * mz;
    return out;
  }

  // Continuous brush theory at the load (exact for the discretised stiffnesses, whose sticking
  // deflection is integrated exactly; the camber stiffness has an O(1/N^2) discretisation
  // difference). Peaks: the pure-slip brush curves rise to mu Fz at full sliding, sigma = 1/theta.
  SlipCharacteristics characteristics(double fz_N, double mu, const SteadyStateOptions& opt) const override {
    SlipCharacteristics c;
    if (!(fz_N > 0.0) || !(mu > 0.0)) return c;
    const double fz = opt.load_sensitivity ? fz_N : p_.nominal_load_N;
    const double scale = opt.load_sensitivity ? 1.0 : fz_N / p_.nominal_load_N;
    const PatchAtLoad patch = patch_at(fz);
    const double a2 = patch.half_length_m * patch.half_length_m;
    const double c_alpha = 2.0 * patch.stiffness_y_N_per_m2 * a2;
    const double c_kappa = 2.0 * patch.stiffness_x_N_per_m2 * a2;
    c.cornering_stiffness_N_per_rad = scale * c_alpha;
    c.slip_stiffness_N = scale * c_kappa;
    c.camber_stiffness_N_per_rad =
        scale * camber_factor_ * c_alpha * patch.half_length_m / (3.0 * patch.rolling_radius_m);
    c.peak_fy_N = mu * fz_N;
    c.peak_alpha_rad = std::atan(3.0 * mu * fz / c_alpha);
    c.peak_fx_N = mu * fz_N;
    const double sigma_x = std::min(3.0 * mu * fz / c_kappa, kMaxPeakSigmaX);
    c.peak_kappa = sigma_x / (1.0 - sigma_x);
    return c;
  }

 private:
  PatchAtLoad patch_at(double fz_N) const {
    const double fz0 = p_.nominal_load_N;
    const double ratio = fz_N / fz0;
    const double a = p_.contact_half_length_m * std::pow(ratio, kContactLengthExponent);
    const double c2 = p_.load_sensitivity.c2_N;
    const double stiffness_ratio =
        c2 > 0.0 ? std::sin(2.0 * std::atan(fz_N / c2)) / std::sin(2.0 * std::atan(fz0 / c2)) : ratio;
    const double a2 = a * a;
    PatchAtLoad patch;
    patch.half_length_m = a;
    patch.stiffness_y_N_per_m2 = p_.lateral.cornering_stiffness_N_per_rad * stiffness_ratio / (2.0 * a2);
    patch.stiffness_x_N_per_m2 = p_.longitudinal.slip_stiffness_N * stiffness_ratio / (2.0 * a2);
    patch.rolling_radius_m = effective_rolling_radius_m(fz_N);
    return patch;
  }

  // Sliding element: find the deflection u on the friction limit |K u| = limit whose tip slip
  // over the step, u - u_cand, is opposite to the friction force K u (the tip slides along its
  // sliding velocity). With f = K u: u_cand = K^-1 f + lambda f, lambda > 0, so
  // f_i = u_cand_i / (1/k_i + lambda). Newton on psi(lambda) = 1/|f| - 1/limit (linear in
  // lambda for isotropic stiffness), kept inside the bracket of lambda; about 3 iterations
  // for the data's anisotropy. inv_k* = 1/k*. Precondition: u_cand is outside the limit.
  static void project_to_friction_limit(double& ux, double& uy, double inv_kx, double inv_ky, double limit) {
    const double u2 = ux * ux + uy * uy;
    if (!(limit > 0.0) || !(u2 > 0.0)) {
      ux = 0.0;
      uy = 0.0;
      return;
    }
    const double inv_limit = 1.0 / limit;
    const double u_norm = std::sqrt(u2);
    // Bracket from 1/k_max <= compliance <= 1/k_min; start at the compliance weighted by
    // the candidate direction (exact for isotropic stiffness or pure slip).
    const double lambda_lo = std::max(0.0, u_norm * inv_limit - std::max(inv_kx, inv_ky));
    const double lambda_hi = std::max(0.0, u_norm * inv_limit - std::min(inv_kx, inv_ky));
    double lambda =
        std::clamp(u_norm * inv_limit - (ux * ux * inv_kx + uy * uy * inv_ky) / u2, lambda_lo, lambda_hi);
    double fxv = 0.0, fyv = 0.0, f = 0.0;
    for (int it = 0; it < kProjectionMaxIterations; ++it) {
      const double dx = inv_kx + lambda, dy = inv_ky + lambda;
      const double r = 1.0 / (dx * dy);
      const double rx = dy * r, ry = dx * r;  // 1/dx, 1/dy with one division
      fxv = ux * rx;
      fyv = uy * ry;
      const double f2 = fxv * fxv + fyv * fyv;
      f = std::sqrt(f2);
      if (std::abs(f - limit) <= kProjectionRelTolerance * limit || !(f > 0.0)) break;
      // Newton step psi/psi' with psi = 1/f - 1/limit, psi' = S / f^3, S = sum f_i^2 r_i.
      const double slope_sum = fxv * fxv * rx + fyv * fyv * ry;
      lambda = std::clamp(lambda - f2 * (1.0 - f * inv_limit) / slope_sum, lambda_lo, lambda_hi);
    }
    // Put the force exactly on the limit (removes the last Newton residual).
    const double s = f > 0.0 ? limit / f : 0.0;
    ux = fxv * s * inv_kx;
    uy = fyv * s * inv_ky;
  }

  TireProperties p_;
  BrushParameters params_;
  std::vector<double> xi_;          // element centres x/a, leading edge first
  std::vector<double> load_share_;  // element share of the row load, sums to 1
  std::vector<double> eta_;         // row centres y/b
  std::vector<double> row_share_;   // row share of Fz, sums to 1
  double camber_factor_ = 1.0;      // eps_gamma
};

}  // namespace

std::unique_ptr<SteadyStateModel> make_brush_model(const TireData& data, const BrushParameters& params) {
  return std::make_unique<BrushModel>(data, params);
}

std::unique_ptr<SteadyStateModel> make_brush_model(const TireData& data) {
  return make_brush_model(data, BrushParameters{});
}

}  // namespace deckhand::tire_model
