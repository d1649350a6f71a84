#include "cli/tire_plot.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cli/cli_errors.hpp"
#include "deckhand/report/svg_plot.hpp"
#include "deckhand/tire_model/curve_analysis.hpp"
#include "deckhand/tire_model/model_registry.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::cli {
namespace {
constexpr double kDeg = numeric::kRadPerDeg;
constexpr double kPlotAlphaMaxDeg = 30.0;   // slip-angle range of the plot
constexpr int kPlotPoints = 241;
}  // namespace

std::string print_characteristic_table(const tire_model::TireData& data, const std::string& model_name,
                                       const std::vector<double>& load_factors) {
  const auto model = tire_model::make_steady_state_model(model_name, data);
  const auto& p = data.properties;
  const double mu = p.reference_mu;
  tire_model::SteadyStateOptions opt;
  std::ostringstream os;
  char line[256];
  os << "tire " << p.name << " (model " << model_name << ", mu " << mu << ", Fz0 " << p.nominal_load_N
     << " N, C_Fy " << p.lateral.carcass_stiffness_N_per_m << " N/m)\n";
  std::snprintf(line, sizeof line, "%10s %14s %12s %10s %10s %10s %12s %10s\n", "Fz [N]", "C_Fa [N/rad]",
                "C_Fa/Fz", "Fy_peak", "mu_peak", "a_peak", "sigma_a0 [m]", "t0 [m]");
  os << line;
  std::snprintf(line, sizeof line, "%10s %14s %12s %10s %10s %10s %12s %10s\n", "", "", "[1/rad]", "[N]",
                "[-]", "[deg]", "", "");
  os << line;
  for (double f : load_factors) {
    const double fz = f * p.nominal_load_N;
    const auto c = model->characteristics(fz, mu, opt);
    const double trail = tire_model::pneumatic_trail_at_zero_slip_m(*model, fz, mu, opt);
    const double sigma = c.cornering_stiffness_N_per_rad / p.lateral.carcass_stiffness_N_per_m;
    for (double v : {c.cornering_stiffness_N_per_rad, c.peak_fy_N, c.peak_alpha_rad, sigma, trail}) {
      if (!std::isfinite(v)) {
        throw NotTrustworthy("tire table: the " + model_name + " model of " + p.source +
                             " gives a non-finite characteristic at Fz = " + std::to_string(fz) + " N");
      }
    }
    std::snprintf(line, sizeof line, "%10.0f %14.0f %12.2f %10.0f %10.3f %10.2f %12.3f %10.4f\n", fz,
                  c.cornering_stiffness_N_per_rad, c.cornering_stiffness_N_per_rad / fz, c.peak_fy_N,
                  c.peak_fy_N / fz, c.peak_alpha_rad / kDeg, sigma, trail);
    os << line;
  }
  return os.str();
}

void write_tire_curve_plot(const std::vector<tire_model::TireData>& tires, const std::string& model_name,
                           const std::vector<double>& load_factors, double phi_per_m,
                           const std::string& path) {
  report::Figure fig;
  fig.title = "Steady-state lateral force and aligning torque (model " + model_name + "; dashed: turn slip " +
              report::format_number(phi_per_m) + " 1/m)";
  fig.columns = static_cast<int>(tires.size());
  fig.share_x = true;
  std::vector<report::LinePanel> fy_row, mz_row;
  for (const auto& data : tires) {
    const auto model = tire_model::make_steady_state_model(model_name, data);
    report::LinePanel fy, mz;
    fy.title = data.properties.name + ": lateral force";
    fy.x_axis = {"slip angle", "deg"};
    fy.y_axis = {"Fy", "N"};
    mz.title = data.properties.name + ": aligning torque";
    mz.x_axis = {"slip angle", "deg"};
    mz.y_axis = {"Mz", "Nm"};
    std::size_t colour = 0;
    for (double f : load_factors) {
      const double fz = f * data.properties.nominal_load_N;
      for (int with_turn_slip = 0; with_turn_slip < 2; ++with_turn_slip) {
        tire_model::SteadyStateOptions opt;
        opt.turn_slip = with_turn_slip == 1;
        tire_model::SlipInputs in;
        in.fz_N = fz;
        in.mu = data.properties.reference_mu;
        in.phi_per_m = opt.turn_slip ? phi_per_m : 0.0;
        report::Series sfy, smz;
        const std::string name = "Fz " + report::format_number(fz) + " N" + (opt.turn_slip ? ", turn slip" : "");
        sfy.name = smz.name = name;
        sfy.colour_index = smz.colour_index = colour;
        sfy.line = smz.line = opt.turn_slip ? report::LineStyle::Dashed : report::LineStyle::Solid;
        for (int i = 0; i < kPlotPoints; ++i) {
          const double a_deg = -kPlotAlphaMaxDeg + 2.0 * kPlotAlphaMaxDeg * i / (kPlotPoints - 1);
          in.alpha_rad = a_deg * kDeg;
          const auto fm = model->evaluate(in, opt);
          if (!std::isfinite(fm.fy_N) || !std::isfinite(fm.mz_Nm)) {
            throw NotTrustworthy("tire plot: the " + model_name + " model of " + data.properties.source +
                                 " gives a non-finite force at alpha = " + std::to_string(a_deg) + " deg, Fz = " +
                                 std::to_string(fz) + " N");
          }
          sfy.x.push_back(a_deg);
          sfy.y.push_back(fm.fy_N);
          smz.x.push_back(a_deg);
          smz.y.push_back(fm.mz_Nm);
        }
        fy.series.push_back(std::move(sfy));
        mz.series.push_back(std::move(smz));
      }
      ++colour;
    }
    fy.legend = report::LegendPosition::TopLeft;
    mz.legend = report::LegendPosition::Hidden;
    fy_row.push_back(std::move(fy));
    mz_row.push_back(std::move(mz));
  }
  for (auto& p : fy_row) fig.panels.emplace_back(std::move(p));
  for (auto& p : mz_row) fig.panels.emplace_back(std::move(p));
  report::write_svg(fig, path);
}

}  // namespace deckhand::cli
