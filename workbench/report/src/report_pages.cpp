#include "deckhand/workbench/report_pages.hpp"

#include <cmath>
#include <limits>

namespace deckhand::workbench {

namespace {
using report::TableCell;
using report::number_cell;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kDigits = 4;  // significant digits in tables

// A metric that is undefined (NaN: fit % and NRMSE of a constant measured channel, Theil
// shares of a perfect match) reads "n/a", never "NaN".
TableCell metric_cell(double v, int digits) { return std::isnan(v) ? TableCell("n/a") : number_cell(v, digits); }

TableCell opt_cell(const std::optional<double>& v) { return v ? number_cell(*v, kDigits) : TableCell("-"); }
TableCell percent_cell(double fraction, report::CellStyle style = report::CellStyle::Plain) {
  return TableCell(report::format_number(100.0 * fraction, 3) + "%", style);
}

const ChannelComparison* find(const CompareResult& r, const std::string& column) {
  for (const auto& c : r.channels) {
    if (c.column == column) return &c;
  }
  return nullptr;
}

double scale_of(const ChannelComparison& c, const CompareResult& base) {
  if (c.metrics.noise_sigma) return *c.metrics.noise_sigma;
  const ChannelComparison* b = find(base, c.column);
  return b ? b->metrics.rms : c.metrics.rms;
}

double mean_normalised_rms(const CompareResult& r, const CompareResult& base) {
  double sum = 0.0;
  int n = 0;
  for (const auto& c : r.channels) {
    const double s = scale_of(c, base);
    if (s > 0.0 && std::isfinite(c.metrics.rms)) {
      sum += c.metrics.rms / s;
      ++n;
    }
  }
  return n ? sum / n : kNaN;
}
}  // namespace

report::Table metrics_table(const CompareResult& r) {
  report::Table t;
  t.caption = "Per-channel error (error = model - measured; NRMSE normalised by the measured range; n/a: undefined, "
              "e.g. fit % and NRMSE of a constant measured channel)";
  t.header = {"channel", "unit", "n", "RMS", "NRMSE", "fit %", "max |e|", "bias", "Theil U", "U bias", "U var", "U cov", "RMS/noise"};
  for (const auto& c : r.channels) {
    const auto& m = c.metrics;
    const auto ratio_style = m.rms_over_noise && *m.rms_over_noise > 1.5 ? report::CellStyle::Bad : report::CellStyle::Plain;
    t.rows.push_back({c.column, c.unit, std::to_string(m.samples), number_cell(m.rms, kDigits), metric_cell(m.nrmse, 3),
                      metric_cell(m.fit_percent, 3), number_cell(m.max_abs_error, kDigits), number_cell(m.bias, kDigits),
                      metric_cell(m.theil_u, 3), metric_cell(m.theil_bias_share, 2), metric_cell(m.theil_variance_share, 2),
                      metric_cell(m.theil_covariance_share, 2),
                      m.rms_over_noise ? number_cell(*m.rms_over_noise, 3, ratio_style) : TableCell("-")});
  }
  return t;
}

report::Table windows_table(const CompareResult& r) {
  report::Table t;
  t.caption = "Where the model fails: windows with the largest residual energy";
  t.header = {"from s", "to s", "share of error", "phase"};
  for (const auto& w : r.windows) {
    t.rows.push_back({number_cell(w.start_s, 4), number_cell(w.end_s, 4), percent_cell(w.share), phase_name(w.phase)});
  }
  return t;
}

report::Table before_after_table(const CompareResult& before, const CompareResult& after) {
  report::Table t;
  t.caption = "RMS error before and after";
  t.header = {"channel", "unit", "RMS before", "RMS after", "reduction", "after/noise"};
  for (const auto& a : after.channels) {
    const ChannelComparison* b = find(before, a.column);
    if (b == nullptr) continue;
    const double red = b->metrics.rms > 0.0 ? 1.0 - a.metrics.rms / b->metrics.rms : kNaN;
    t.rows.push_back({a.column, a.unit, number_cell(b->metrics.rms, kDigits),
                      number_cell(a.metrics.rms, kDigits, report::improvement_style(b->metrics.rms, a.metrics.rms)),
                      percent_cell(red), opt_cell(a.metrics.rms_over_noise)});
  }
  return t;
}

report::Table diagnose_table(const DiagnoseResult& d) {
  report::Table t;
  t.caption = "Candidates, ranked by BIC change (verdict: " + d.verdict + ")";
  t.header = {"rank", "candidate", "fitted", "error reduction", "dBIC", "p (Holm)", "signature match", "P(best)", "confounded with"};
  for (const auto& c : d.candidates) {
    std::string fitted;
    for (std::size_t j = 0; j < c.parameters.size(); ++j) {
      fitted += (j ? ", " : "") + c.parameters[j].name + "=" + report::format_number(c.fitted[j], 4);
    }
    std::string conf;
    for (const auto& o : c.confounded_with) conf += (conf.empty() ? "" : ", ") + o;
    if (!c.signature_present) conf = "no own signature (" + report::format_number(100.0 * c.local_explained, 3) + " % of its channel)" + (conf.empty() ? "" : "; " + conf);
    const auto style = c.name == d.verdict ? report::CellStyle::Emphasis : report::CellStyle::Plain;
    t.rows.push_back({std::to_string(c.rank), TableCell(c.name, style), fitted, percent_cell(c.error_reduction),
                      number_cell(c.delta_bic, kDigits), number_cell(c.p_adjusted, 3), number_cell(c.signature_match, 3),
                      number_cell(c.posterior, 3), conf.empty() ? TableCell("-") : TableCell(conf, report::CellStyle::Warn)});
  }
  return t;
}

void add_compare_section(report::HtmlReport& page, const CompareResult& r, const std::string& title) {
  page.heading(title);
  std::string effects;
  for (const auto& e : r.effects) effects += (effects.empty() ? "" : ", ") + e;
  page.paragraph("Measurement: " + r.measurement + ". Effects in the model: " + (effects.empty() ? "(none listed)" : effects) + ".");
  page.table(metrics_table(r));
  page.table(windows_table(r));
  for (const auto& c : r.channels) {
    report::Figure fig;
    fig.title = c.column;
    fig.share_x = true;
    report::LinePanel values;
    values.title = "model vs measured";
    values.x_axis = {"time", "s"};
    values.y_axis = {c.column, c.unit};
    // Only the samples where the channel was measured: a file with input-only rows
    // would otherwise break every line into dots.
    std::vector<double> tm, ym, te, ye;
    for (std::size_t i = 0; i < r.time_s.size(); ++i) {
      if (std::isfinite(c.measured[i])) {
        tm.push_back(r.time_s[i]);
        ym.push_back(c.measured[i]);
      }
      if (std::isfinite(c.error[i])) {
        te.push_back(r.time_s[i]);
        ye.push_back(c.error[i]);
      }
    }
    report::Series meas("measured", tm, ym);
    meas.line = report::LineStyle::None;
    meas.marker = report::MarkerShape::Circle;
    meas.marker_size_px = 1.5;
    values.series.push_back(meas);
    values.series.push_back(report::Series("model", r.time_s, c.model));
    report::LinePanel resid;
    resid.title = "residual (model - measured)";
    resid.x_axis = {"time", "s"};
    resid.y_axis = {"error", c.unit};
    resid.series.push_back(report::Series("residual", te, ye));
    resid.horizontal_lines.push_back(report::ReferenceLine(0.0, "", report::LineStyle::Dotted, "#555555"));
    if (c.metrics.noise_sigma) {
      resid.horizontal_lines.push_back(report::ReferenceLine(*c.metrics.noise_sigma, "+noise"));
      resid.horizontal_lines.push_back(report::ReferenceLine(-*c.metrics.noise_sigma, "-noise"));
    }
    for (const auto& w : r.windows) {
      report::ShadedInterval s;
      s.x0 = w.start_s;
      s.x1 = w.end_s;
      s.label = phase_name(w.phase);
      values.shaded.push_back(s);
      resid.shaded.push_back(s);
    }
    fig.panels = {values, resid};
    page.figure(fig);
  }
}

void add_before_after_section(report::HtmlReport& page, const CompareResult& before, const CompareResult& after,
                              const std::string& title) {
  page.heading(title);
  report::BarPanel bars;
  bars.title = "RMS error / noise (or / RMS before when the noise is unknown)";
  bars.y_axis = {"normalised RMS", ""};
  report::BarSeries b("before", {}), a("after", {});
  for (const auto& ca : after.channels) {
    const ChannelComparison* cb = find(before, ca.column);
    if (cb == nullptr) continue;
    const double s = scale_of(*cb, before);
    bars.categories.push_back(ca.column);
    b.values.push_back(cb->metrics.rms / s);
    a.values.push_back(ca.metrics.rms / s);
  }
  bars.series = {b, a};
  bars.horizontal_lines.push_back(report::ReferenceLine(1.0, "noise level"));
  report::Figure fig;
  fig.panels = {bars};
  page.figure(fig);
  page.table(before_after_table(before, after));
}

void add_waterfall_section(report::HtmlReport& page, const std::vector<std::pair<std::string, CompareResult>>& steps,
                           const std::string& title) {
  if (steps.empty()) return;
  page.heading(title);
  report::WaterfallPanel w;
  w.title = "mean normalised RMS error as effects are added";
  w.y_axis = {"mean RMS / noise", ""};
  const CompareResult& base = steps.front().second;
  double previous = mean_normalised_rms(base, base);
  w.steps.push_back({steps.front().first, previous, report::WaterfallKind::Absolute});
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const double v = mean_normalised_rms(steps[i].second, base);
    w.steps.push_back({"+" + steps[i].first, v - previous, report::WaterfallKind::Delta});
    previous = v;
  }
  w.steps.push_back({"final", 0.0, report::WaterfallKind::Total});
  report::Figure fig;
  fig.panels = {w};
  page.figure(fig);
}

void add_diagnose_section(report::HtmlReport& page, const DiagnoseResult& d, const ResidualLayout& layout,
                          const CompareResult& baseline, const Eigen::VectorXd& r0, std::size_t max_candidates) {
  page.heading("Diagnose");
  std::string verdict = d.verdict == "none" ? "Nothing is missing: " + d.reason
                                            : "Missing: " + d.verdict + " (" + d.reason + ")";
  verdict += ". Confidence " + report::format_number(100.0 * d.confidence, 3) + "% (BIC weights";
  if (d.model_error_tempering < 1.0) {
    verdict += ", widened by the unexplained model error: eta " + report::format_number(d.model_error_tempering, 3);
  }
  verdict += ").";
  if (d.noise_p_value) verdict += " Noise test p = " + report::format_number(*d.noise_p_value, 3) + ".";
  page.paragraph(verdict);
  page.table(diagnose_table(d));
  for (const auto& p : d.confounded) {
    page.paragraph("Confounded: " + p.a + " and " + p.b + " (|cos| = " + report::format_number(p.cosine, 3) +
                   "); a manoeuvre with more " + (p.distinguishing_phase ? phase_name(*p.distinguishing_phase) : std::string("variety")) +
                   " would tell them apart.");
  }
  // Residual vs signature, per channel of the layout.
  const std::size_t shown = std::min(max_candidates, d.candidates.size());
  for (std::size_t ci = 0; ci < layout.columns.size(); ++ci) {
    report::Figure fig;
    fig.title = "weighted residual of " + layout.columns[ci] + " vs candidate signatures";
    fig.share_x = true;
    for (std::size_t k = 0; k < shown; ++k) {
      const auto& cand = d.candidates[k];
      report::LinePanel p;
      p.title = std::to_string(cand.rank) + ". " + cand.name;
      p.x_axis = {"time", "s"};
      p.y_axis = {"residual / sigma", ""};
      report::Series res("baseline residual", {}, {}), sig("explained by " + cand.name, {}, {});
      for (std::size_t e = 0; e < layout.entries.size(); ++e) {
        if (layout.entries[e].channel != ci) continue;
        const double t = baseline.time_s[layout.entries[e].sample];
        res.x.push_back(t);
        res.y.push_back(r0(static_cast<Eigen::Index>(e)));
        sig.x.push_back(t);
        sig.y.push_back(e < cand.signature.size() ? -cand.signature[e] : kNaN);
      }
      p.series = {res, sig};
      fig.panels.push_back(p);
    }
    if (!fig.panels.empty()) page.figure(fig);
  }
}

}  // namespace deckhand::workbench
