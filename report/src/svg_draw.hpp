// Drawing of the three panel kinds (line, bar, waterfall) with their frames, grids, axes,
// titles and legends into an Svg, at the geometry svg_layout computed (cell_left: the left
// edge of the panel's grid cell, fs: the font size, px). Internal to deckhand::report.
#pragma once

#include "deckhand/report/svg_plot.hpp"
#include "svg_layout.hpp"
#include "svg_writer.hpp"

namespace deckhand::report::detail {

void draw_line_panel(Svg& svg, const LinePanel& p, const PanelGeom& pg, double cell_left,
                     double fs);

void draw_bar_panel(Svg& svg, const BarPanel& p, const PanelGeom& pg, double cell_left,
                    double fs);

void draw_waterfall_panel(Svg& svg, const WaterfallPanel& p, const PanelGeom& pg,
                          double cell_left, double fs);

}  // namespace deckhand::report::detail
