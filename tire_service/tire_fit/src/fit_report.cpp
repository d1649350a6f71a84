// format_fit_report (mf_fit.hpp): the fit report as text.
#include <cstdio>
#include <sstream>

#include "deckhand/tire_fit/mf_fit.hpp"

namespace deckhand::tire_fit {

namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

}  // namespace

std::string format_fit_report(const FitReport& r) {
  std::ostringstream o;
  o << "Magic Formula fit to " << r.source << "\n";
  o << "  residuals " << r.residual_count << ", parameters " << r.parameters.size() << ", iterations " << r.iterations
    << ", termination " << r.termination << "\n";
  o << "  cost (1/2 sum of weighted squares): initial " << fmt("%.6g", r.initial_cost) << ", final "
    << fmt("%.6g", r.final_cost) << ", reduced chi^2 " << fmt("%.4g", r.reduced_chi2) << "\n";
  o << "  standard errors " << (r.noise_given ? "from the given noise sigma" : "scaled by the residual variance") << "\n\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-8s %15s %13s %15s  %-6s %s\n", "param", "value", "std error", "start", "unit",
                "description");
  o << line;
  for (const FittedParameter& p : r.parameters) {
    std::snprintf(line, sizeof line, "  %-8s %15.7g %13.4g %15.7g  %-6s %s%s%s\n", p.name.c_str(), p.value, p.std_error,
                  p.start, p.unit.c_str(), p.description.c_str(), p.at_bound ? " [at bound]" : "",
                  p.poorly_determined ? " [poorly determined]" : "");
    o << line;
  }
  o << "\n";
  std::snprintf(line, sizeof line, "  %-8s %8s %13s %13s\n", "channel", "points", "rms resid", "sigma");
  o << line;
  for (const ChannelResidual& c : r.channels) {
    std::snprintf(line, sizeof line, "  %-8s %8d %13.5g %13.5g %s\n", c.channel.c_str(), c.count, c.rms, c.sigma,
                  c.sigma == 0.0 ? "(not fitted)" : c.sigma_given ? "(given)" : "(estimated)");
    o << line;
  }
  const StiffnessCurveFit& s = r.stiffness;
  if (!s.loads.empty()) {
    o << "\n  cornering stiffness per load (pure-slip curve fit at gamma = kappa = 0) and the fitted MF's\n";
    std::snprintf(line, sizeof line, "  %10s %14s %12s %14s %10s %6s\n", "fz_N", "C_Fa N/rad", "std error",
                  "MF C_Fa N/rad", "peak_N", "points");
    o << line;
    for (const StiffnessAtLoad& l : s.loads) {
      std::snprintf(line, sizeof line, "  %10.1f %14.6g %12.4g %14.6g %10.5g %6d\n", l.fz_N, l.cornering_stiffness_N_per_rad,
                    l.std_error_N_per_rad, l.mf_cornering_stiffness_N_per_rad, l.peak_fy_N, l.count);
      o << line;
    }
    if (s.fitted) {
      o << "  similarity curve C_Fa(Fz) = c1 sin(2 atan(Fz / c2)): c1 = " << fmt("%.6g", s.c1_N_per_rad) << " +- "
        << fmt("%.3g", s.c1_std_error) << " N/rad, c2 = " << fmt("%.6g", s.c2_N) << " +- " << fmt("%.3g", s.c2_std_error)
        << " N, reduced chi^2 " << fmt("%.3g", s.reduced_chi2) << " (" << s.termination << ")\n";
    }
  }
  for (const std::string& n : r.notes) o << "  note: " << n << "\n";
  for (const std::string& p : r.problems) o << "  PROBLEM: " << p << "\n";
  if (!r.problems.empty()) o << "  the fitted coefficients are not usable\n";
  return o.str();
}

}  // namespace deckhand::tire_fit
