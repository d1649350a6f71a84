# deckhand::report: SVG plots and self-contained HTML reports (no physics).
deckhand_add_library(report
  SOURCES
    src/svg_text.cpp
    src/svg_layout.cpp
    src/svg_draw.cpp
    src/svg_plot.cpp
    src/html_report.cpp
  PRIVATE_DEPS deckhand::numeric
)
