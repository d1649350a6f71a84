// The look of Deckhand's SVG plots: palette, fonts, sizes and spacing (px at the figure's
// font size), and the tolerances of tick placement. Internal to deckhand::report.
#pragma once

#include <array>
#include <cstddef>

#include "deckhand/report/svg_plot.hpp"

namespace deckhand::report::detail {

// Okabe & Ito (2008) colour-blind-safe palette, reordered so the first colours have the
// best contrast on white (yellow last).
inline constexpr std::array<const char*, kPaletteSize> kPalette = {
    "#0072B2", "#D55E00", "#009E73", "#E69F00", "#56B4E9", "#CC79A7", "#000000", "#F0E442"};

inline constexpr const char* kFontFamily = "Helvetica, Arial, 'DejaVu Sans', sans-serif";
inline constexpr const char* kGridColour = "#E5E5E5";
inline constexpr const char* kFrameColour = "#8C8C8C";
inline constexpr const char* kTextColour = "#222222";
inline constexpr const char* kTickTextColour = "#444444";

// Layout metrics in pixels (or fractions of the font size where noted).
inline constexpr double kCharWidthEm = 0.58;        // mean sans-serif glyph advance / font size
inline constexpr double kTickLength_px = 4.0;
inline constexpr double kGap_px = 6.0;              // generic small gap
inline constexpr double kRightMargin_px = 18.0;
inline constexpr double kFigureTitleHeight_px = 30.0;
inline constexpr double kLegendSwatch_px = 22.0;    // legend line sample length
inline constexpr double kLegendRowGapEm = 0.45;     // extra space between legend rows
inline constexpr double kLegendInset_px = 8.0;      // legend box distance from the frame
inline constexpr double kLegendOpacity = 0.88;      // legend background (data stays faintly visible)
inline constexpr double kBarGroupFraction = 0.72;   // share of a category slot filled by bars
inline constexpr double kBarLabelRotation_deg = 30.0;
inline constexpr double kValueLabelHeadroom = 0.10; // extra y padding (of span) for value labels
inline constexpr double kTitleSizeFactor = 1.08;    // panel title relative to the font size
inline constexpr double kFigureTitleSizeFactor = 1.3;
inline constexpr double kSmallTextFactor = 0.9;     // reference-line and band labels
inline constexpr double kPixelClamp_px = 1.0e6;     // keeps wild values from producing huge text
inline constexpr double kDecimateFactor = 4.0;      // decimate when points > factor * pixel columns
inline constexpr double kTickEps = 1e-9;            // relative tolerance at the tick range ends
// White outline behind labels drawn over data, so they stay readable.
inline constexpr const char* kHalo =
    "paint-order=\"stroke\" stroke=\"#FFFFFF\" stroke-width=\"3\" stroke-linejoin=\"round\"";

}  // namespace deckhand::report::detail
