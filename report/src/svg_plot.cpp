// deckhand::report — SVG plot rendering. See svg_plot.hpp for the conventions. Its pieces:
// svg_style (look), svg_text (numbers, ticks), svg_writer, svg_layout (geometry), svg_draw.
#include "deckhand/report/svg_plot.hpp"

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <system_error>
#include <type_traits>
#include <variant>

#include "svg_draw.hpp"
#include "svg_layout.hpp"
#include "svg_style.hpp"
#include "svg_writer.hpp"

namespace deckhand::report {

using namespace detail;

std::string palette_colour(std::size_t index) { return kPalette[index % kPaletteSize]; }

std::string render_svg(const Figure& figure) {
  const FigureGeom g = compute_layout(figure);
  const double fs = figure.font_size_px;
  Svg svg;
  std::string& o = svg.out();
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(g.width) + "\" height=\"" +
       px(g.height) + "\" viewBox=\"0 0 " + px(g.width) + " " + px(g.height) +
       "\" font-family=\"" + kFontFamily + "\" font-size=\"" + px(fs) + "\">\n";
  svg.rect(0.0, 0.0, g.width, g.height, "#FFFFFF");
  if (!figure.title.empty()) {
    svg.text(g.width * 0.5, kFigureTitleHeight_px * 0.5 + fs * 0.5, figure.title, "middle",
             fs * kFigureTitleSizeFactor, kTextColour, "font-weight=\"bold\"");
  }
  const std::size_t cols = static_cast<std::size_t>(std::max(1, figure.columns));
  const double col_w = figure.width_px / static_cast<double>(cols);
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    const double cell_left = static_cast<double>(i % cols) * col_w;
    o += "<g class=\"panel\">\n";
    std::visit(
        [&](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, LinePanel>) {
            draw_line_panel(svg, p, g.panels[i], cell_left, fs);
          } else if constexpr (std::is_same_v<T, BarPanel>) {
            draw_bar_panel(svg, p, g.panels[i], cell_left, fs);
          } else {
            draw_waterfall_panel(svg, p, g.panels[i], cell_left, fs);
          }
        },
        figure.panels[i]);
    o += "</g>\n";
  }
  o += "</svg>\n";
  return o;
}

// ---------------------------------------------------------------- I/O


FileWriteError::FileWriteError(const std::filesystem::path& path, const std::string& reason)
    : std::runtime_error("cannot write report file '" + path.string() + "': " + reason),
      path_(path) {}

void write_text_file(const std::filesystem::path& path, std::string_view content) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  if (!f) throw FileWriteError(path, std::error_code(errno, std::generic_category()).message());
  f.write(content.data(), static_cast<std::streamsize>(content.size()));
  f.close();
  if (!f) throw FileWriteError(path, "write failed");
}

void write_svg(const Figure& figure, const std::filesystem::path& path) {
  write_text_file(path, render_svg(figure));
}

}  // namespace deckhand::report
