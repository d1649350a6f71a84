// Svg: appends SVG elements (text, line, rect) to a string, coordinates written as px().
// Internal to deckhand::report.
#pragma once

#include <algorithm>
#include <cstring>
#include <string>
#include <string_view>

#include "svg_style.hpp"
#include "svg_text.hpp"

namespace deckhand::report::detail {

class Svg {
 public:
  std::string& out() { return s_; }

  void text(double x, double y, std::string_view str, const char* anchor, double size,
            const char* colour = kTextColour, std::string_view extra = {}) {
    s_ += "<text x=\"" + px(x) + "\" y=\"" + px(y) + "\"";
    if (std::strcmp(anchor, "start") != 0) s_ += std::string(" text-anchor=\"") + anchor + "\"";
    s_ += " font-size=\"" + px(size) + "\" fill=\"" + colour + "\"";
    if (!extra.empty()) {
      s_ += ' ';
      s_ += extra;
    }
    s_ += '>';
    s_ += escape_xml(str);
    s_ += "</text>\n";
  }

  void line(double x1, double y1, double x2, double y2, std::string_view colour, double width,
            const char* dash = nullptr) {
    s_ += "<line x1=\"" + px(x1) + "\" y1=\"" + px(y1) + "\" x2=\"" + px(x2) + "\" y2=\"" +
          px(y2) + "\" stroke=\"" + std::string(colour) + "\" stroke-width=\"" + px(width) + "\"";
    if (dash != nullptr) s_ += std::string(" stroke-dasharray=\"") + dash + "\"";
    s_ += "/>\n";
  }

  void rect(double x, double y, double w, double h, std::string_view fill,
            std::string_view extra = {}) {
    s_ += "<rect x=\"" + px(x) + "\" y=\"" + px(y) + "\" width=\"" + px(std::max(0.0, w)) +
          "\" height=\"" + px(std::max(0.0, h)) + "\" fill=\"" + std::string(fill) + "\"";
    if (!extra.empty()) {
      s_ += ' ';
      s_ += extra;
    }
    s_ += "/>\n";
  }

 private:
  std::string s_;
};

}  // namespace deckhand::report::detail
