// Layout of Deckhand's SVG figures: data extents and displayed ranges, the pixel mapping,
// polyline runs (clipped, decimated), legends, waterfall bars and the figure geometry (panel
// frames, margins from the tick text). Internal to deckhand::report.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "deckhand/report/svg_plot.hpp"
#include "svg_style.hpp"

namespace deckhand::report::detail {

struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void add(const Extent& e) {
    add(e.lo);
    add(e.hi);
  }
  bool empty() const { return !(lo <= hi); }
};

struct Range {
  double lo = 0.0;
  double hi = 1.0;
};

struct Pt {
  double x;
  double y;
};

struct Rect {
  double x0, y0, x1, y1;
  bool contains(Pt p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

struct Mapper {
  double left, top, width, height;
  Range xr, yr;
  double x(double v) const { return left + (v - xr.lo) / (xr.hi - xr.lo) * width; }
  double y(double v) const { return top + height - (v - yr.lo) / (yr.hi - yr.lo) * height; }
};

struct LegendEntry {
  std::string name;
  std::string colour;
  LineStyle line = LineStyle::Solid;
  MarkerShape marker = MarkerShape::None;
  bool bar = false;
};

struct PanelGeom {
  PanelLayout pub;
  Range xr, yr;
  std::vector<double> xticks, yticks;
  bool show_x_ticks = true;
  bool show_x_label = true;
  bool rotate_categories = false;
  double top_margin = 0.0;
  double bottom_margin = 0.0;
  std::vector<LegendEntry> legend;
  std::vector<int> legend_rows;  // Above: row index of each entry
  double legend_box_w = 0.0;
  double legend_box_h = 0.0;
};

struct WaterfallBar {
  double base;
  double top;
  double running_after;
};

struct FigureGeom {
  std::vector<PanelGeom> panels;
  double width = 0.0;
  double height = 0.0;
  double title_h = 0.0;
};

// Data extent + axis settings -> displayed range.
Range finish_range(Extent e, const Axis& axis, bool include_zero, double extra_headroom = 0.0);

// Liang–Barsky: does segment a-b touch rectangle r?
bool segment_hits_rect(Pt a, Pt b, const Rect& r);

// Pixel polylines of a series: one vector per unbroken run (NaN splits runs).
std::vector<std::vector<Pt>> series_runs(const Series& s, const Mapper& m, bool decimate);

std::string series_colour(const std::optional<std::size_t>& index, std::size_t position);

const std::string& panel_title(const Panel& p);

std::vector<LegendEntry> legend_entries(const Panel& p);

double legend_entry_width(const LegendEntry& e, double fs);

double legend_row_height(double fs);

// Data extents of a line panel (x and y), reference lines and bands included.
void line_extents(const LinePanel& p, Extent& ex, Extent& ey);

std::vector<WaterfallBar> waterfall_bars(const WaterfallPanel& p);

FigureGeom compute_layout(const Figure& f);

}  // namespace deckhand::report::detail
