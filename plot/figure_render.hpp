#pragma once
// Internal to studies/figures.cpp: draws a validated figure into one file with PLplot. Callers
// outside the figures files use studies/figures.hpp. Not thread-safe (PLplot keeps global state);
// figures.cpp holds the mutex around every call.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "plot/figures.hpp"

namespace jointload::plot::detail {

// "F_{TF-1}" -> "F#dTF-1#u", "m^{2}" -> "m#u2#d", '#' -> "##" (PLplot's escape character).
std::string plplot_text(const std::string& marked_up);

// Greedy word wrap to at most `columns` characters per line (UTF-8 aware: counts code points).
std::vector<std::string> wrap_words(const std::string& text, std::size_t columns);

// The device page: PNG pixels or SVG/PDF points, and PLplot's character height in mm at that
// scale (0: PLplot's default, in proportion to the page).
struct PageSize {
  int width_units = 0;
  int height_units = 0;
  double char_mm = 0.0;
};

// A box: page coordinates (0..1 both ways) for axes, normalized viewport coordinates of its axes
// (0..1 inside them) for a legend.
struct PageBox {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

// Where a panel was drawn (for tests of the layout): its axes, the length of its inward major
// ticks (normalized viewport units), and its legend's box as PLplot drew it.
struct RenderedPanel {
  PageBox axes;
  double major_tick_u = 0, major_tick_v = 0;
  std::optional<PageBox> legend;
  bool legend_inside = false;
};

std::vector<RenderedPanel> render_line_figure(const LineFigure& figure,
                                              const std::filesystem::path& file, ImageFormat format,
                                              PageSize page);

void render_box_figure(const BoxFigure& figure, const std::vector<BoxStatistics>& statistics,
                       const std::string& caption, const std::filesystem::path& file,
                       ImageFormat format, PageSize page);

// Bars already in drawing order (top first).
void render_tornado_figure(const TornadoFigure& figure, const std::filesystem::path& file,
                           ImageFormat format, PageSize page);

}  // namespace jointload::plot::detail
