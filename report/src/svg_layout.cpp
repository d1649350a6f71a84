#include "svg_layout.hpp"

#include <variant>

#include "svg_text.hpp"
#include "deckhand/numeric/constants.hpp"

namespace deckhand::report {
namespace detail {

Range finish_range(Extent e, const Axis& axis, bool include_zero, double extra_headroom) {
  if (include_zero || axis.include_zero) e.add(0.0);
  if (axis.min) e.add(*axis.min);
  if (axis.max) e.add(*axis.max);
  Range r;
  if (e.empty()) {
    r = {0.0, 1.0};
  } else {
    r = {e.lo, e.hi};
  }
  double span = r.hi - r.lo;
  if (!(span > 0.0)) {
    // Degenerate (constant data): open a window of 10 % of the value, or +-1 at zero.
    constexpr double kFlatFraction = 0.1;
    const double half = r.lo != 0.0 ? std::fabs(r.lo) * kFlatFraction : 1.0;
    r = {r.lo - half, r.hi + half};
    span = r.hi - r.lo;
  }
  const double pad = std::max(0.0, axis.padding_fraction) * span;
  const double head = extra_headroom * span;
  // Padding is not applied across zero when zero is a data boundary (bars start at 0).
  const bool zero_floor = (include_zero || axis.include_zero) && r.lo == 0.0;
  const bool zero_ceiling = (include_zero || axis.include_zero) && r.hi == 0.0;
  if (!zero_floor) r.lo -= pad + head;
  if (!zero_ceiling) r.hi += pad + head;
  if (axis.min) r.lo = *axis.min;
  if (axis.max) r.hi = *axis.max;
  if (!(r.hi > r.lo)) r.hi = r.lo + 1.0;
  return r;
}

bool segment_hits_rect(Pt a, Pt b, const Rect& r) {
  double t0 = 0.0;
  double t1 = 1.0;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const std::array<double, 4> p = {-dx, dx, -dy, dy};
  const std::array<double, 4> q = {a.x - r.x0, r.x1 - a.x, a.y - r.y0, r.y1 - a.y};
  for (std::size_t i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
      if (t0 > t1) return false;
    }
  }
  return true;
}

std::vector<std::vector<Pt>> series_runs(const Series& s, const Mapper& m, bool decimate) {
  std::vector<std::vector<Pt>> runs;
  const std::size_t n = std::min(s.x.size(), s.y.size());
  std::vector<Pt> cur;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
      if (!cur.empty()) runs.push_back(std::move(cur));
      cur.clear();
      continue;
    }
    cur.push_back({m.x(s.x[i]), m.y(s.y[i])});
  }
  if (!cur.empty()) runs.push_back(std::move(cur));
  if (!decimate) return runs;

  const double columns = std::max(1.0, m.width);
  for (auto& run : runs) {
    if (static_cast<double>(run.size()) <= kDecimateFactor * columns) continue;
    // Per pixel column keep first, min, max, last (in original order): same picture.
    std::vector<Pt> out;
    std::size_t i = 0;
    while (i < run.size()) {
      const double col = std::floor(run[i].x);
      std::size_t j = i;
      std::size_t imin = i;
      std::size_t imax = i;
      while (j < run.size() && std::floor(run[j].x) == col) {
        if (run[j].y < run[imin].y) imin = j;
        if (run[j].y > run[imax].y) imax = j;
        ++j;
      }
      std::array<std::size_t, 4> keep = {i, imin, imax, j - 1};
      std::sort(keep.begin(), keep.end());
      for (std::size_t k = 0; k < keep.size(); ++k) {
        if (k == 0 || keep[k] != keep[k - 1]) out.push_back(run[keep[k]]);
      }
      i = j;
    }
    run = std::move(out);
  }
  return runs;
}

std::string series_colour(const std::optional<std::size_t>& index, std::size_t position) {
  return palette_colour(index ? *index : position);
}

const std::string& panel_title(const Panel& p) {
  return std::visit([](const auto& q) -> const std::string& { return q.title; }, p);
}

std::vector<LegendEntry> legend_entries(const Panel& p) {
  std::vector<LegendEntry> out;
  if (const auto* lp = std::get_if<LinePanel>(&p)) {
    for (std::size_t i = 0; i < lp->series.size(); ++i) {
      const Series& s = lp->series[i];
      if (s.name.empty()) continue;
      out.push_back({s.name, series_colour(s.colour_index, i), s.line, s.marker, false});
    }
  } else if (const auto* bp = std::get_if<BarPanel>(&p)) {
    for (std::size_t i = 0; i < bp->series.size(); ++i) {
      const BarSeries& s = bp->series[i];
      if (s.name.empty()) continue;
      out.push_back({s.name, series_colour(s.colour_index, i), LineStyle::Solid,
                     MarkerShape::None, true});
    }
  }
  return out;
}

double legend_entry_width(const LegendEntry& e, double fs) {
  return kLegendSwatch_px + kGap_px + text_width(e.name, fs);
}

double legend_row_height(double fs) { return fs * (1.0 + kLegendRowGapEm); }

void line_extents(const LinePanel& p, Extent& ex, Extent& ey) {
  for (const Series& s : p.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        ex.add(s.x[i]);
        ey.add(s.y[i]);
      }
    }
  }
  for (const auto& r : p.horizontal_lines) ey.add(r.value);
  for (const auto& r : p.vertical_lines) ex.add(r.value);
  for (const auto& b : p.shaded) {
    ex.add(b.x0);
    ex.add(b.x1);
  }
}

std::vector<WaterfallBar> waterfall_bars(const WaterfallPanel& p) {
  std::vector<WaterfallBar> out;
  double total = 0.0;
  for (const auto& s : p.steps) {
    switch (s.kind) {
      case WaterfallKind::Absolute:
        total = s.value;
        out.push_back({0.0, s.value, total});
        break;
      case WaterfallKind::Delta:
        out.push_back({total, total + s.value, total + s.value});
        total += s.value;
        break;
      case WaterfallKind::Total:
        out.push_back({0.0, total, total});
        break;
    }
  }
  return out;
}

FigureGeom compute_layout(const Figure& f) {
  FigureGeom g;
  const double fs = f.font_size_px;
  const int cols = std::max(1, f.columns);
  const std::size_t ncols = static_cast<std::size_t>(cols);
  const std::size_t n = f.panels.size();
  const std::size_t nrows = (n + ncols - 1) / ncols;
  g.width = f.width_px;
  g.title_h = f.title.empty() ? 0.0 : kFigureTitleHeight_px;
  g.panels.resize(n);

  // 1. Raw extents.
  std::vector<Extent> ex(n), ey(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (const auto* lp = std::get_if<LinePanel>(&f.panels[i])) {
      line_extents(*lp, ex[i], ey[i]);
    } else if (const auto* bp = std::get_if<BarPanel>(&f.panels[i])) {
      for (const auto& s : bp->series) {
        for (std::size_t k = 0; k < s.values.size() && k < bp->categories.size(); ++k) {
          ey[i].add(s.values[k]);
        }
      }
      for (const auto& r : bp->horizontal_lines) ey[i].add(r.value);
    } else if (const auto* wp = std::get_if<WaterfallPanel>(&f.panels[i])) {
      for (const auto& b : waterfall_bars(*wp)) {
        ey[i].add(b.base);
        ey[i].add(b.top);
      }
    }
  }

  // 2. Shared x per grid column: union of extents, axis settings of the lowest panel.
  std::vector<const Axis*> x_axis(n, nullptr);
  for (std::size_t i = 0; i < n; ++i) {
    if (const auto* lp = std::get_if<LinePanel>(&f.panels[i])) x_axis[i] = &lp->x_axis;
  }
  std::vector<bool> lowest_in_column(n, true);
  if (f.share_x) {
    for (std::size_t c = 0; c < ncols; ++c) {
      Extent u;
      const Axis* lowest = nullptr;
      std::size_t lowest_idx = n;
      for (std::size_t i = c; i < n; i += ncols) {
        if (x_axis[i] == nullptr) continue;
        u.add(ex[i]);
        lowest = x_axis[i];
        lowest_idx = i;
      }
      for (std::size_t i = c; i < n; i += ncols) {
        if (x_axis[i] == nullptr) continue;
        ex[i] = u;
        x_axis[i] = lowest;
        lowest_in_column[i] = (i == lowest_idx);
      }
    }
  }

  // 3. Ranges and ticks.
  for (std::size_t i = 0; i < n; ++i) {
    PanelGeom& pg = g.panels[i];
    const Panel& p = f.panels[i];
    if (const auto* lp = std::get_if<LinePanel>(&p)) {
      pg.xr = finish_range(ex[i], *x_axis[i], false);
      pg.yr = finish_range(ey[i], lp->y_axis, false);
      pg.xticks = nice_ticks(pg.xr.lo, pg.xr.hi, x_axis[i]->target_ticks);
      pg.yticks = nice_ticks(pg.yr.lo, pg.yr.hi, lp->y_axis.target_ticks);
      pg.show_x_ticks = lowest_in_column[i];
      pg.show_x_label = lowest_in_column[i] && (!axis_title(*x_axis[i]).empty() ||
                                                !tick_labels(pg.xticks).multiplier.empty());
    } else if (const auto* bp = std::get_if<BarPanel>(&p)) {
      pg.xr = {0.0, static_cast<double>(std::max<std::size_t>(1, bp->categories.size()))};
      pg.yr = finish_range(ey[i], bp->y_axis, true, bp->show_values ? kValueLabelHeadroom : 0.0);
      pg.yticks = nice_ticks(pg.yr.lo, pg.yr.hi, bp->y_axis.target_ticks);
      pg.show_x_label = !bp->x_label.empty();
    } else if (const auto* wp = std::get_if<WaterfallPanel>(&p)) {
      pg.xr = {0.0, static_cast<double>(std::max<std::size_t>(1, wp->steps.size()))};
      pg.yr = finish_range(ey[i], wp->y_axis, true, wp->show_values ? kValueLabelHeadroom : 0.0);
      pg.yticks = nice_ticks(pg.yr.lo, pg.yr.hi, wp->y_axis.target_ticks);
      pg.show_x_label = !wp->x_label.empty();
    }
  }

  // 4. One left margin for all panels so plot areas line up.
  double left = 0.0;
  bool any_y_label = false;
  for (std::size_t i = 0; i < n; ++i) {
    double w = 0.0;
    const TickText tt = tick_labels(g.panels[i].yticks);
    for (const auto& s : tt.labels) w = std::max(w, text_width(s, fs));
    left = std::max(left, w);
    std::visit(
        [&](const auto& q) {
          any_y_label = any_y_label || !axis_title(q.y_axis).empty() || !tt.multiplier.empty();
        },
        f.panels[i]);
  }
  left += kGap_px + kTickLength_px + kGap_px + (any_y_label ? fs + kGap_px : 0.0);
  const double col_w = f.width_px / static_cast<double>(cols);
  const double plot_w = std::max(10.0, col_w - left - kRightMargin_px);
  const double plot_h = std::max(10.0, f.plot_height_px);

  // 5. Legends, margins.
  for (std::size_t i = 0; i < n; ++i) {
    PanelGeom& pg = g.panels[i];
    const Panel& p = f.panels[i];
    pg.legend = legend_entries(p);
    LegendPosition pos = LegendPosition::Hidden;
    if (const auto* lp = std::get_if<LinePanel>(&p)) {
      pos = lp->legend;
    } else if (const auto* bp = std::get_if<BarPanel>(&p)) {
      pos = bp->legend;
      if (pos == LegendPosition::Auto) {
        pos = bp->series.size() > 1 ? LegendPosition::Above : LegendPosition::Hidden;
      }
    }
    if (pg.legend.empty()) pos = LegendPosition::Hidden;

    double box_w = 0.0;
    for (const auto& e : pg.legend) box_w = std::max(box_w, legend_entry_width(e, fs));
    pg.legend_box_w = box_w + 2.0 * kGap_px;
    pg.legend_box_h =
        static_cast<double>(pg.legend.size()) * legend_row_height(fs) + kGap_px;

    if (pos == LegendPosition::Auto) {
      const auto& lp = std::get<LinePanel>(p);
      const Mapper m{0.0, 0.0, plot_w, plot_h, pg.xr, pg.yr};
      std::vector<std::vector<std::vector<Pt>>> runs;
      for (const auto& s : lp.series) runs.push_back(series_runs(s, m, lp.decimate));
      const double bw = pg.legend_box_w;
      const double bh = pg.legend_box_h;
      const double in = kLegendInset_px;
      const std::array<std::pair<LegendPosition, Rect>, 4> corners = {{
          {LegendPosition::TopRight, {plot_w - in - bw, in, plot_w - in, in + bh}},
          {LegendPosition::TopLeft, {in, in, in + bw, in + bh}},
          {LegendPosition::BottomRight,
           {plot_w - in - bw, plot_h - in - bh, plot_w - in, plot_h - in}},
          {LegendPosition::BottomLeft, {in, plot_h - in - bh, in + bw, plot_h - in}},
      }};
      pos = LegendPosition::Above;
      const bool fits = bw + 2.0 * in < plot_w && bh + 2.0 * in < plot_h;
      for (const auto& [cand, r] : corners) {
        if (!fits) break;
        bool hit = false;
        for (std::size_t s = 0; s < runs.size() && !hit; ++s) {
          for (const auto& run : runs[s]) {
            if (run.size() == 1 && r.contains(run[0])) hit = true;
            for (std::size_t k = 1; k < run.size() && !hit; ++k) {
              hit = segment_hits_rect(run[k - 1], run[k], r);
            }
            if (hit) break;
          }
        }
        if (!hit) {
          pos = cand;
          break;
        }
      }
    }
    pg.pub.legend = pos;

    // Top margin: title + legend above.
    double top = kGap_px;
    if (!panel_title(p).empty()) top += fs * kTitleSizeFactor + kGap_px;
    if (pos == LegendPosition::Above) {
      double x = 0.0;
      int row = 0;
      for (const auto& e : pg.legend) {
        const double w = legend_entry_width(e, fs) + 2.0 * kGap_px;
        if (x > 0.0 && x + w > plot_w) {
          ++row;
          x = 0.0;
        }
        pg.legend_rows.push_back(row);
        x += w;
      }
      top += static_cast<double>(row + 1) * legend_row_height(fs) + kGap_px * 0.5;
    }
    pg.top_margin = top;

    // Bottom margin: tick labels / categories + x label.
    double bottom = kGap_px;
    if (std::holds_alternative<LinePanel>(p)) {
      if (pg.show_x_ticks) bottom += kTickLength_px + fs + kGap_px * 0.5;
    } else {
      std::vector<std::string> labels;
      if (const auto* bp = std::get_if<BarPanel>(&p)) labels = bp->categories;
      if (const auto* wp = std::get_if<WaterfallPanel>(&p)) {
        for (const auto& s : wp->steps) labels.push_back(s.label);
      }
      double max_w = 0.0;
      for (const auto& l : labels) max_w = std::max(max_w, text_width(l, fs));
      const double slot = plot_w / std::max(1.0, static_cast<double>(labels.size()));
      pg.rotate_categories = max_w > slot - kGap_px;
      constexpr double kDegToRad = numeric::kRadPerDeg;
      bottom += kTickLength_px + fs +
                (pg.rotate_categories ? max_w * std::sin(kBarLabelRotation_deg * kDegToRad) : 0.0);
    }
    if (pg.show_x_label) bottom += fs + kGap_px;
    pg.bottom_margin = bottom;
  }

  // 6. Rows: common top and bottom margins per row so plot areas align.
  double y = g.title_h;
  for (std::size_t r = 0; r < nrows; ++r) {
    double top = 0.0;
    double bottom = 0.0;
    for (std::size_t c = 0; c < ncols && r * ncols + c < n; ++c) {
      top = std::max(top, g.panels[r * ncols + c].top_margin);
      bottom = std::max(bottom, g.panels[r * ncols + c].bottom_margin);
    }
    for (std::size_t c = 0; c < ncols && r * ncols + c < n; ++c) {
      PanelGeom& pg = g.panels[r * ncols + c];
      pg.pub.left_px = static_cast<double>(c) * col_w + left;
      pg.pub.top_px = y + top;
      pg.pub.width_px = plot_w;
      pg.pub.height_px = plot_h;
      pg.pub.x_min = pg.xr.lo;
      pg.pub.x_max = pg.xr.hi;
      pg.pub.y_min = pg.yr.lo;
      pg.pub.y_max = pg.yr.hi;
    }
    y += top + plot_h + bottom;
  }
  g.height = std::max(y + kGap_px, g.title_h + kGap_px);
  return g;
}

}  // namespace detail

using namespace detail;

Size figure_size(const Figure& figure) {
  const FigureGeom g = compute_layout(figure);
  return {g.width, g.height};
}

std::vector<PanelLayout> layout_figure(const Figure& figure) {
  const FigureGeom g = compute_layout(figure);
  std::vector<PanelLayout> out;
  for (const auto& p : g.panels) out.push_back(p.pub);
  return out;
}

}  // namespace deckhand::report
