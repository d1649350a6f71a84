#include "svg_draw.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "svg_style.hpp"
#include "svg_text.hpp"

namespace deckhand::report::detail {
namespace {

void draw_marker(Svg& svg, MarkerShape shape, Pt p, double r, const std::string& colour) {
  std::string& o = svg.out();
  switch (shape) {
    case MarkerShape::Circle:
      o += "<circle cx=\"" + px(p.x) + "\" cy=\"" + px(p.y) + "\" r=\"" + px(r) + "\"/>\n";
      break;
    case MarkerShape::Square:
      o += "<rect x=\"" + px(p.x - r) + "\" y=\"" + px(p.y - r) + "\" width=\"" + px(2 * r) +
           "\" height=\"" + px(2 * r) + "\"/>\n";
      break;
    case MarkerShape::Triangle: {
      constexpr double kTriangleScale = 1.2;  // equal visual weight to the circle
      const double a = r * kTriangleScale;
      o += "<polygon points=\"" + px(p.x) + "," + px(p.y - a) + " " + px(p.x + a) + "," +
           px(p.y + a * 0.8) + " " + px(p.x - a) + "," + px(p.y + a * 0.8) + "\"/>\n";
      break;
    }
    case MarkerShape::Cross:
      o += "<path d=\"M" + px(p.x - r) + " " + px(p.y - r) + "L" + px(p.x + r) + " " +
           px(p.y + r) + "M" + px(p.x - r) + " " + px(p.y + r) + "L" + px(p.x + r) + " " +
           px(p.y - r) + "\" stroke=\"" + colour + "\" stroke-width=\"1.5\" fill=\"none\"/>\n";
      break;
    case MarkerShape::None:
      break;
  }
}

void draw_frame_and_grid(Svg& svg, const PanelGeom& pg, const Mapper& m, bool vertical_grid) {
  const auto& L = pg.pub;
  svg.rect(L.left_px, L.top_px, L.width_px, L.height_px, "#FFFFFF");
  svg.out() += "<g stroke=\"" + std::string(kGridColour) + "\" stroke-width=\"1\">\n";
  if (vertical_grid) {
    for (double t : pg.xticks) {
      const double x = m.x(t);
      svg.out() += "<line x1=\"" + px(x) + "\" y1=\"" + px(L.top_px) + "\" x2=\"" + px(x) +
                   "\" y2=\"" + px(L.top_px + L.height_px) + "\"/>\n";
    }
  }
  for (double t : pg.yticks) {
    const double y = m.y(t);
    svg.out() += "<line x1=\"" + px(L.left_px) + "\" y1=\"" + px(y) + "\" x2=\"" +
                 px(L.left_px + L.width_px) + "\" y2=\"" + px(y) + "\"/>\n";
  }
  svg.out() += "</g>\n";
}

void draw_frame_border(Svg& svg, const PanelGeom& pg) {
  const auto& L = pg.pub;
  svg.rect(L.left_px, L.top_px, L.width_px, L.height_px, "none",
           std::string("stroke=\"") + kFrameColour + "\" stroke-width=\"1\"");
}

void draw_y_axis(Svg& svg, const PanelGeom& pg, const Mapper& m, const Axis& axis,
                 double cell_left, double fs) {
  const auto& L = pg.pub;
  const TickText tt = tick_labels(pg.yticks);
  for (std::size_t i = 0; i < pg.yticks.size(); ++i) {
    const double y = m.y(pg.yticks[i]);
    svg.line(L.left_px - kTickLength_px, y, L.left_px, y, kFrameColour, 1.0);
    svg.text(L.left_px - kTickLength_px - kGap_px * 0.5, y + fs * 0.35, tt.labels[i], "end", fs,
             kTickTextColour);
  }
  const std::string title = axis_title(axis) + tt.multiplier;
  if (!title.empty()) {
    const double x = cell_left + fs + 2.0;
    const double y = L.top_px + L.height_px * 0.5;
    svg.text(x, y, title, "middle", fs, kTextColour,
             "transform=\"rotate(-90 " + px(x) + " " + px(y) + ")\"");
  }
}

void draw_x_axis_ticks(Svg& svg, const PanelGeom& pg, const Mapper& m, double fs) {
  const auto& L = pg.pub;
  const double y0 = L.top_px + L.height_px;
  const TickText tt = tick_labels(pg.xticks);
  for (std::size_t i = 0; i < pg.xticks.size(); ++i) {
    const double x = m.x(pg.xticks[i]);
    svg.line(x, y0, x, y0 + kTickLength_px, kFrameColour, 1.0);
    if (pg.show_x_ticks) {
      svg.text(x, y0 + kTickLength_px + fs, tt.labels[i], "middle", fs, kTickTextColour);
    }
  }
}

void draw_x_label(Svg& svg, const PanelGeom& pg, const std::string& label, double fs) {
  if (!pg.show_x_label || label.empty()) return;
  const auto& L = pg.pub;
  svg.text(L.left_px + L.width_px * 0.5, L.top_px + L.height_px + pg.bottom_margin - kGap_px,
           label, "middle", fs, kTextColour);
}

void draw_title(Svg& svg, const PanelGeom& pg, const std::string& title, double fs) {
  if (title.empty()) return;
  const auto& L = pg.pub;
  svg.text(L.left_px + L.width_px * 0.5, L.top_px - pg.top_margin + kGap_px + fs, title,
           "middle", fs * kTitleSizeFactor, kTextColour, "font-weight=\"bold\"");
}

void draw_legend_swatch(Svg& svg, const LegendEntry& e, double x, double y_mid) {
  if (e.bar) {
    constexpr double kBarSwatch_px = 10.0;
    svg.rect(x + (kLegendSwatch_px - kBarSwatch_px) * 0.5, y_mid - kBarSwatch_px * 0.5,
             kBarSwatch_px, kBarSwatch_px, e.colour);
    return;
  }
  if (e.line != LineStyle::None) {
    constexpr double kLegendLineWidth_px = 2.0;
    svg.line(x, y_mid, x + kLegendSwatch_px, y_mid, e.colour, kLegendLineWidth_px,
             dash_array(e.line));
  }
  if (e.marker != MarkerShape::None) {
    svg.out() += "<g fill=\"" + e.colour + "\">\n";
    constexpr double kLegendMarker_px = 3.0;
    draw_marker(svg, e.marker, {x + kLegendSwatch_px * 0.5, y_mid}, kLegendMarker_px, e.colour);
    svg.out() += "</g>\n";
  }
}

void draw_legend(Svg& svg, const PanelGeom& pg, double fs) {
  const auto& L = pg.pub;
  const double rh = legend_row_height(fs);
  if (pg.pub.legend == LegendPosition::Hidden || pg.legend.empty()) return;
  svg.out() += "<g class=\"legend\">\n";
  if (pg.pub.legend == LegendPosition::Above) {
    const int rows = pg.legend_rows.empty() ? 1 : pg.legend_rows.back() + 1;
    const double y_top = L.top_px - kGap_px * 0.5 - static_cast<double>(rows) * rh;
    double x = L.left_px;
    int row = 0;
    for (std::size_t i = 0; i < pg.legend.size(); ++i) {
      if (pg.legend_rows[i] != row) {
        row = pg.legend_rows[i];
        x = L.left_px;
      }
      const double y_mid = y_top + (static_cast<double>(row) + 0.5) * rh;
      draw_legend_swatch(svg, pg.legend[i], x, y_mid);
      svg.text(x + kLegendSwatch_px + kGap_px, y_mid + fs * 0.35, pg.legend[i].name, "start",
               fs);
      x += legend_entry_width(pg.legend[i], fs) + 2.0 * kGap_px;
    }
  } else {
    const double bw = pg.legend_box_w;
    const double bh = pg.legend_box_h;
    const double in = kLegendInset_px;
    double bx = L.left_px + in;
    double by = L.top_px + in;
    if (L.legend == LegendPosition::TopRight || L.legend == LegendPosition::BottomRight) {
      bx = L.left_px + L.width_px - in - bw;
    }
    if (L.legend == LegendPosition::BottomLeft || L.legend == LegendPosition::BottomRight) {
      by = L.top_px + L.height_px - in - bh;
    }
    svg.rect(bx, by, bw, bh, "#FFFFFF",
             "fill-opacity=\"" + px(kLegendOpacity) + "\" stroke=\"#CCCCCC\" stroke-width=\"1\"");
    for (std::size_t i = 0; i < pg.legend.size(); ++i) {
      const double y_mid = by + kGap_px * 0.5 + (static_cast<double>(i) + 0.5) * rh;
      draw_legend_swatch(svg, pg.legend[i], bx + kGap_px, y_mid);
      svg.text(bx + kGap_px + kLegendSwatch_px + kGap_px, y_mid + fs * 0.35, pg.legend[i].name,
               "start", fs);
    }
  }
  svg.out() += "</g>\n";
}

// Opens a nested <svg> whose viewport is the plot area: it clips its content, and its
// viewBox equals its placement so coordinates stay figure coordinates.
void open_clip(Svg& svg, const PanelLayout& L) {
  const std::string r =
      px(L.left_px) + "\" y=\"" + px(L.top_px) + "\" width=\"" + px(L.width_px) +
      "\" height=\"" + px(L.height_px);
  svg.out() += "<svg x=\"" + r + "\" viewBox=\"" + px(L.left_px) + " " + px(L.top_px) + " " +
               px(L.width_px) + " " + px(L.height_px) + "\" overflow=\"hidden\">\n";
}

void draw_category_labels(Svg& svg, const PanelGeom& pg, const Mapper& m,
                          const std::vector<std::string>& labels, double fs) {
  const auto& L = pg.pub;
  const double y0 = L.top_px + L.height_px;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double x = m.x(static_cast<double>(i) + 0.5);
    svg.line(x, y0, x, y0 + kTickLength_px, kFrameColour, 1.0);
    const double ty = y0 + kTickLength_px + fs;
    if (pg.rotate_categories) {
      svg.text(x, ty, labels[i], "end", fs, kTickTextColour,
               "transform=\"rotate(-" + px(kBarLabelRotation_deg) + " " + px(x) + " " + px(ty) +
                   ")\"");
    } else {
      svg.text(x, ty, labels[i], "middle", fs, kTickTextColour);
    }
  }
}

void draw_value_label(Svg& svg, double x, double y_end, double value, bool up, double fs,
                      bool signed_text) {
  std::string t = format_number(value, 3);
  if (signed_text && value > 0.0) t = "+" + t;
  const double small = fs * kSmallTextFactor;
  svg.text(x, up ? y_end - 3.0 : y_end + small + 1.0, t, "middle", small, kTickTextColour);
}

// Left edge of bar s of category c in a grouped bar panel (slot_px per category, bar_w per bar).
double bar_left(const Mapper& m, std::size_t c, std::size_t s, double slot_px, double bar_w) {
  return m.x(static_cast<double>(c)) + slot_px * (1.0 - kBarGroupFraction) * 0.5 + bar_w * static_cast<double>(s);
}

// Frame, grid and clip of a panel; the mapper from data to pixels.
Mapper open_panel(Svg& svg, const PanelGeom& pg, bool vertical_grid) {
  const auto& L = pg.pub;
  const Mapper m{L.left_px, L.top_px, L.width_px, L.height_px, pg.xr, pg.yr};
  draw_frame_and_grid(svg, pg, m, vertical_grid);
  open_clip(svg, L);
  return m;
}

// Horizontal reference lines across the plot area (inside the clip).
void draw_horizontal_lines(Svg& svg, const std::vector<ReferenceLine>& lines, const Mapper& m, const PanelLayout& L) {
  for (const auto& r : lines) {
    const double y = m.y(r.value);
    svg.line(L.left_px, y, L.left_px + L.width_px, y, r.colour, 1.2, dash_array(r.style));
  }
}

// Labels of horizontal reference lines at the right end (outside the clip so they are never cut;
// a line outside the plot area gets none).
void draw_horizontal_line_labels(Svg& svg, const std::vector<ReferenceLine>& lines, const Mapper& m,
                                 const PanelLayout& L, double fs) {
  for (const auto& r : lines) {
    if (r.label.empty()) continue;
    const double y = m.y(r.value);
    if (y < L.top_px || y > L.top_px + L.height_px) continue;
    svg.text(L.left_px + L.width_px - 3.0, y - 3.0, r.label, "end", fs * kSmallTextFactor, r.colour.c_str(),
             kHalo);
  }
}

}  // namespace

void draw_line_panel(Svg& svg, const LinePanel& p, const PanelGeom& pg, double cell_left,
                     double fs) {
  const auto& L = pg.pub;
  const Mapper m = open_panel(svg, pg, true);
  for (const auto& b : p.shaded) {
    const double x0 = m.x(std::min(b.x0, b.x1));
    const double x1 = m.x(std::max(b.x0, b.x1));
    svg.rect(x0, L.top_px, x1 - x0, L.height_px, b.colour,
             "fill-opacity=\"" + px(b.opacity) + "\"");
  }
  draw_horizontal_lines(svg, p.horizontal_lines, m, L);
  for (const auto& r : p.vertical_lines) {
    const double x = m.x(r.value);
    svg.line(x, L.top_px, x, L.top_px + L.height_px, r.colour, 1.2, dash_array(r.style));
  }
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    const std::string colour = series_colour(s.colour_index, i);
    std::string& o = svg.out();
    o += "<g data-series=\"" + escape_xml(s.name) + "\">\n";
    if (s.line != LineStyle::None) {
      const auto runs = series_runs(s, m, p.decimate);
      for (const auto& run : runs) {
        if (run.size() == 1) {
          if (s.marker == MarkerShape::None) {  // isolated sample: show it as a dot
            o += "<circle cx=\"" + px(run[0].x) + "\" cy=\"" + px(run[0].y) + "\" r=\"" +
                 px(s.line_width_px) + "\" fill=\"" + colour + "\"/>\n";
          }
          continue;
        }
        o += "<polyline fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"" +
             px(s.line_width_px) + "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"";
        if (const char* d = dash_array(s.line)) o += std::string(" stroke-dasharray=\"") + d + "\"";
        o += " points=\"";
        for (std::size_t k = 0; k < run.size(); ++k) {
          if (k > 0) o += ' ';
          o += px(run[k].x) + "," + px(run[k].y);
        }
        o += "\"/>\n";
      }
    }
    if (s.marker != MarkerShape::None) {
      o += "<g fill=\"" + colour + "\" stroke=\"#FFFFFF\" stroke-width=\"0.6\">\n";
      const std::size_t n = std::min(s.x.size(), s.y.size());
      for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) continue;
        draw_marker(svg, s.marker, {m.x(s.x[k]), m.y(s.y[k])}, s.marker_size_px, colour);
      }
      o += "</g>\n";
    }
    o += "</g>\n";
  }
  svg.out() += "</svg>\n";

  // Labels of bands and reference lines (outside the clip so they are never cut).
  const double small = fs * kSmallTextFactor;
  for (const auto& b : p.shaded) {
    if (b.label.empty()) continue;
    const double x0 = std::clamp(m.x(std::min(b.x0, b.x1)), L.left_px, L.left_px + L.width_px);
    svg.text(x0 + 3.0, L.top_px + small + 2.0, b.label, "start", small, kTextColour, kHalo);
  }
  draw_horizontal_line_labels(svg, p.horizontal_lines, m, L, fs);
  for (const auto& r : p.vertical_lines) {
    if (r.label.empty()) continue;
    const double x = m.x(r.value);
    if (x < L.left_px || x > L.left_px + L.width_px) continue;
    const double ly = L.top_px + L.height_px - 4.0;
    svg.text(x - 3.0, ly, r.label, "start", small, r.colour.c_str(),
             std::string(kHalo) + " transform=\"rotate(-90 " + px(x - 3.0) + " " + px(ly) + ")\"");
  }

  draw_frame_border(svg, pg);
  draw_y_axis(svg, pg, m, p.y_axis, cell_left, fs);
  draw_x_axis_ticks(svg, pg, m, fs);
  draw_x_label(svg, pg, axis_title(p.x_axis) + tick_labels(pg.xticks).multiplier, fs);
  draw_title(svg, pg, p.title, fs);
  draw_legend(svg, pg, fs);
}

void draw_bar_panel(Svg& svg, const BarPanel& p, const PanelGeom& pg, double cell_left,
                    double fs) {
  const auto& L = pg.pub;
  const Mapper m = open_panel(svg, pg, false);
  const std::size_t ns = std::max<std::size_t>(1, p.series.size());
  const double slot_px = m.x(1.0) - m.x(0.0);
  const double bar_w = slot_px * kBarGroupFraction / static_cast<double>(ns);
  const double y_zero = m.y(0.0);
  for (std::size_t s = 0; s < p.series.size(); ++s) {
    const BarSeries& bs = p.series[s];
    const std::string colour = series_colour(bs.colour_index, s);
    svg.out() += "<g data-series=\"" + escape_xml(bs.name) + "\">\n";
    for (std::size_t c = 0; c < p.categories.size() && c < bs.values.size(); ++c) {
      const double v = bs.values[c];
      if (!std::isfinite(v)) continue;
      const double x = bar_left(m, c, s, slot_px, bar_w);
      const double yv = m.y(v);
      svg.rect(x, std::min(yv, y_zero), bar_w, std::fabs(yv - y_zero), colour);
    }
    svg.out() += "</g>\n";
  }
  draw_horizontal_lines(svg, p.horizontal_lines, m, L);
  svg.line(L.left_px, y_zero, L.left_px + L.width_px, y_zero, "#333333", 1.0);
  svg.out() += "</svg>\n";
  if (p.show_values) {
    for (std::size_t s = 0; s < p.series.size(); ++s) {
      for (std::size_t c = 0; c < p.categories.size() && c < p.series[s].values.size(); ++c) {
        const double v = p.series[s].values[c];
        if (!std::isfinite(v)) continue;
        const double x = bar_left(m, c, s, slot_px, bar_w) + 0.5 * bar_w;
        draw_value_label(svg, x, m.y(v), v, v >= 0.0, fs, false);
      }
    }
  }
  draw_horizontal_line_labels(svg, p.horizontal_lines, m, L, fs);
  draw_frame_border(svg, pg);
  draw_y_axis(svg, pg, m, p.y_axis, cell_left, fs);
  draw_category_labels(svg, pg, m, p.categories, fs);
  draw_x_label(svg, pg, p.x_label, fs);
  draw_title(svg, pg, p.title, fs);
  draw_legend(svg, pg, fs);
}

void draw_waterfall_panel(Svg& svg, const WaterfallPanel& p, const PanelGeom& pg,
                          double cell_left, double fs) {
  const auto& L = pg.pub;
  const Mapper m = open_panel(svg, pg, false);
  const auto bars = waterfall_bars(p);
  const double slot_px = m.x(1.0) - m.x(0.0);
  const double bar_w = slot_px * kBarGroupFraction;
  svg.out() += "<g class=\"bars\">\n";
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const auto& b = bars[i];
    const WaterfallStep& st = p.steps[i];
    std::string colour = p.total_colour;
    if (st.kind == WaterfallKind::Delta) {
      colour = st.value >= 0.0 ? p.increase_colour : p.decrease_colour;
    }
    const double x = m.x(static_cast<double>(i)) + (slot_px - bar_w) * 0.5;
    const double y0 = m.y(b.base);
    const double y1 = m.y(b.top);
    svg.rect(x, std::min(y0, y1), bar_w, std::fabs(y1 - y0), colour);
  }
  svg.out() += "</g>\n";
  for (std::size_t i = 0; i + 1 < bars.size(); ++i) {  // connectors at the running total
    const double x = m.x(static_cast<double>(i)) + (slot_px + bar_w) * 0.5;
    const double yc = m.y(bars[i].running_after);
    svg.line(x, yc, x + slot_px - bar_w, yc, "#777777", 1.0, "3 2");
  }
  svg.line(L.left_px, m.y(0.0), L.left_px + L.width_px, m.y(0.0), "#333333", 1.0);
  svg.out() += "</svg>\n";
  if (p.show_values) {
    for (std::size_t i = 0; i < bars.size(); ++i) {
      const auto& b = bars[i];
      const bool delta = p.steps[i].kind == WaterfallKind::Delta;
      const double v = delta ? p.steps[i].value : b.top;
      const bool up = b.top >= b.base;
      draw_value_label(svg, m.x(static_cast<double>(i) + 0.5), m.y(b.top), v, up, fs, delta);
    }
  }
  std::vector<std::string> labels;
  for (const auto& s : p.steps) labels.push_back(s.label);
  draw_frame_border(svg, pg);
  draw_y_axis(svg, pg, m, p.y_axis, cell_left, fs);
  draw_category_labels(svg, pg, m, labels, fs);
  draw_x_label(svg, pg, p.x_label, fs);
  draw_title(svg, pg, p.title, fs);
}

}  // namespace deckhand::report::detail
