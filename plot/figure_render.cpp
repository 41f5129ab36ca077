#include "plot/figure_render.hpp"

#include <plstream.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

namespace jointload::plot::detail {

namespace {

// cmap0 slots.
constexpr int kWhite = 0;
constexpr int kBlack = 1;
constexpr int kGridGrey = 2;
constexpr int kFirstSeriesColour = 3;
constexpr int kSeriesColours = 8;
constexpr int kFirstTint = kFirstSeriesColour + kSeriesColours;
constexpr int kShade = kFirstTint + kSeriesColours;  // shaded intervals
constexpr int kFirstBand = kShade + 1;               // translucent band fills
constexpr int kColourSlots = kFirstBand + kSeriesColours;
constexpr double kBandOpacity = 0.25;

struct Rgb {
  int r, g, b;
};
// Okabe & Ito (2008) colour-blind-safe palette, black first; yellow replaced by grey (too pale
// on white).
constexpr std::array<Rgb, kSeriesColours> kPalette = {{{0, 0, 0},
                                                       {0, 114, 178},
                                                       {213, 94, 0},
                                                       {0, 158, 115},
                                                       {204, 121, 167},
                                                       {230, 159, 0},
                                                       {86, 180, 233},
                                                       {110, 110, 110}}};
// PLplot's built-in dash patterns (1 = solid); the legend can only show these.
constexpr std::array<int, kSeriesColours> kLineStyles = {1, 2, 3, 4, 5, 6, 7, 8};
constexpr std::array<const char*, kSeriesColours> kSymbols = {"●", "■", "▲", "◆",
                                                              "▼", "○", "□", "△"};

constexpr double kSeriesWidth = 2.5;
constexpr double kMarkerScale = 0.75;  // symbol size relative to the text
constexpr double kAxisWidth = 1.2;
constexpr double kLegendTextScale = 0.85;
constexpr double kLegendSpacing = 2.0;      // character heights per legend row
constexpr double kLegendGap = 0.4;          // character heights between ticks and legend
constexpr double kMajorTickPerChar = 0.75;  // tick lengths, in default character heights
constexpr double kMinorTickPerChar = 0.375;
constexpr double kLegendLineLength = 0.07;    // normalized viewport units
constexpr double kCharWidthPerHeight = 0.68;  // average sans glyph advance / character height

const char* device(ImageFormat format) {
  switch (format) {
    case ImageFormat::png:
      return "pngcairo";
    case ImageFormat::svg:
      return "svg";  // PLplot's own: text as <text> elements (svgcairo draws glyph outlines)
    case ImageFormat::pdf:
      return "pdfcairo";
  }
  return "pngcairo";
}

std::size_t code_points(const std::string& text) {
  std::size_t n = 0;
  for (const unsigned char c : text)
    if ((c & 0xC0) != 0x80) ++n;
  return n;
}

// Characters of a marked-up string that take width on the page (markup and escapes dropped).
std::size_t visible_chars(const std::string& marked_up) {
  std::string plain;
  for (std::size_t i = 0; i < marked_up.size(); ++i) {
    const char c = marked_up[i];
    if ((c == '_' || c == '^') && i + 1 < marked_up.size() && marked_up[i + 1] == '{') {
      ++i;
      continue;
    }
    if (c == '}') continue;
    plain += c;
  }
  return code_points(plain);
}

// A page opened on one device, with the project's colours and fonts.
class Page {
 public:
  Page(const std::filesystem::path& file, ImageFormat format, PageSize size) {
    pls_.sdev(device(format));
    pls_.sfnam(file.string().c_str());
    pls_.spage(0, 0, size.width_units, size.height_units, 0, 0);
    pls_.scmap0n(kColourSlots);
    pls_.scol0(kWhite, 255, 255, 255);
    pls_.scol0(kBlack, 0, 0, 0);
    pls_.scol0(kGridGrey, 222, 222, 222);
    for (int i = 0; i < kSeriesColours; ++i) {
      const Rgb c = kPalette[static_cast<std::size_t>(i)];
      pls_.scol0(kFirstSeriesColour + i, c.r, c.g, c.b);
      // 30 % of the colour on white: box fills.
      pls_.scol0(kFirstTint + i, 255 - (255 - c.r) * 3 / 10, 255 - (255 - c.g) * 3 / 10,
                 255 - (255 - c.b) * 3 / 10);
    }
    pls_.scol0(kShade, 238, 238, 238);
    for (int i = 0; i < kSeriesColours; ++i) {  // translucent, so overlapping bands stay visible
      const Rgb c = kPalette[static_cast<std::size_t>(i)];
      pls_.scol0a(kFirstBand + i, c.r, c.g, c.b, kBandOpacity);
    }
    pls_.scolbg(255, 255, 255);
    pls_.init();
    pls_.adv(0);
    pls_.sfont(PL_FCI_SANS, PL_FCI_UPRIGHT, PL_FCI_MEDIUM);
    if (size.char_mm > 0.0) pls_.schr(size.char_mm, 1.0);
    PLFLT default_mm = 0, scaled_mm = 0;
    pls_.gchr(default_mm, scaled_mm);
    char_mm_ = default_mm;
    // Tick lengths in proportion to the text (the legend keeps clear of them).
    pls_.smaj(kMajorTickPerChar * char_mm_, 1.0);
    pls_.smin(kMinorTickPerChar * char_mm_, 1.0);
    PLFLT x0 = 0, x1 = 0, y0 = 0, y1 = 0;
    pls_.gspa(x0, x1, y0, y1);
    width_mm_ = x1 - x0;
    height_mm_ = y1 - y0;
  }
  // The plstream destructor ends the page and closes the file.

  plstream& pls() { return pls_; }
  double char_mm() const { return char_mm_; }  // at character scale 1
  double width_mm() const { return width_mm_; }
  double height_mm() const { return height_mm_; }

  void set_char_scale(double scale) { pls_.schr(0.0, scale); }

  // Text in page coordinates (0..1 both ways).
  void page_text(double x, double y, double justification, const std::string& marked_up) {
    pls_.vpor(0.0, 1.0, 0.0, 1.0);
    pls_.wind(0.0, 1.0, 0.0, 1.0);
    pls_.col0(kBlack);
    pls_.ptex(x, y, 1.0, 0.0, justification, plplot_text(marked_up).c_str());
  }

 private:
  plstream pls_;
  double char_mm_ = 4.0;
  double width_mm_ = 300.0;
  double height_mm_ = 200.0;
};

// Text (and symbol) size times `factor` for the lifetime of the object.
class ScaledText {
 public:
  ScaledText(plstream& pls, double factor) : pls_(pls) {
    pls_.gchr(default_mm_, current_mm_);
    pls_.schr(0.0, factor * current_mm_ / default_mm_);
  }
  ~ScaledText() { pls_.schr(0.0, current_mm_ / default_mm_); }
  ScaledText(const ScaledText&) = delete;
  ScaledText& operator=(const ScaledText&) = delete;

 private:
  plstream& pls_;
  PLFLT default_mm_ = 1.0, current_mm_ = 1.0;
};

struct Viewport {
  double x0, x1, y0, y1;  // page coordinates
  double cell_x0 = 0.0;   // left edge of the grid cell (the y tick labels and label go between)
};

struct Window {
  double x0, x1, y0, y1;  // data coordinates
};

// Title band on top, caption band at the bottom, the rest for panels. Returns the band heights.
struct PageBands {
  double top = 0.02;
  double bottom = 0.02;
  std::vector<std::string> title_lines;  // a title wider than the page is wrapped, never clipped
  std::vector<std::string> caption_lines;
  double caption_scale = 0.8;
};

constexpr double kTitleScale = 1.15;
// Title lines, in title character heights: first line centre below the page top, spacing, and
// room below the last centre.
constexpr double kTitleFirstLine = 1.7;
constexpr double kTitleLineStep = 1.8;
constexpr double kTitleBelowLast = 1.1;
// Caption lines, in caption character heights: first line centre below the band top, spacing,
// and room below the last centre for descenders and subscripts.
constexpr double kCaptionFirstLine = 0.9;
constexpr double kCaptionLineStep = 1.9;
constexpr double kCaptionBelowLast = 1.4;
constexpr double kTextWidthFraction = 0.94;  // of the page: room for title and caption lines

// Characters of text at `scale` that fit in the usable page width (kCharWidthPerHeight errs on
// the wide side, so a line that fits by this count fits on the page).
std::size_t line_columns(const Page& page, double scale) {
  const double usable_mm = kTextWidthFraction * page.width_mm();
  return static_cast<std::size_t>(
      std::max(10.0, usable_mm / (kCharWidthPerHeight * scale * page.char_mm())));
}

PageBands page_bands(const Page& page, const std::string& title, const std::string& caption) {
  PageBands bands;
  const double ch = page.char_mm();
  if (!title.empty()) {
    bands.title_lines = wrap_words(title, line_columns(page, kTitleScale));
    bands.top =
        (kTitleFirstLine + kTitleLineStep * static_cast<double>(bands.title_lines.size() - 1) +
         kTitleBelowLast) *
        kTitleScale * ch / page.height_mm();
  }
  if (!caption.empty()) {
    bands.caption_lines = wrap_words(caption, line_columns(page, bands.caption_scale));
    bands.bottom = (kCaptionFirstLine +
                    kCaptionLineStep * static_cast<double>(bands.caption_lines.size() - 1) +
                    kCaptionBelowLast) *
                   bands.caption_scale * ch / page.height_mm();
  }
  return bands;
}

void draw_bands(Page& page, const PageBands& bands) {
  const double ch = page.char_mm();
  page.set_char_scale(kTitleScale);
  const double title_unit = kTitleScale * ch / page.height_mm();
  for (std::size_t i = 0; i < bands.title_lines.size(); ++i) {
    const double y = 1.0 - (kTitleFirstLine + kTitleLineStep * static_cast<double>(i)) * title_unit;
    page.page_text(0.5, y, 0.5, bands.title_lines[i]);
  }
  page.set_char_scale(bands.caption_scale);
  const double unit = bands.caption_scale * ch / page.height_mm();
  for (std::size_t i = 0; i < bands.caption_lines.size(); ++i) {
    const double y =
        bands.bottom - (kCaptionFirstLine + kCaptionLineStep * static_cast<double>(i)) * unit;
    page.page_text(0.5 * (1.0 - kTextWidthFraction), y, 0.0, bands.caption_lines[i]);
  }
  page.set_char_scale(1.0);
}

// Axes inside a grid cell, leaving room for tick labels, axis labels and a panel title.
Viewport panel_viewport(const Page& page, const PageBands& bands, std::size_t index,
                        std::size_t count, int columns, bool has_title, double char_scale) {
  const auto cols = static_cast<std::size_t>(std::max(1, columns));
  const std::size_t rows = (count + cols - 1) / cols;
  const std::size_t row = index / cols;
  const std::size_t col = index % cols;
  const double area_top = 1.0 - bands.top;
  const double area_bottom = bands.bottom;
  const double cell_w = 1.0 / static_cast<double>(cols);
  const double cell_h = (area_top - area_bottom) / static_cast<double>(rows);
  const double ch_x = char_scale * page.char_mm() / page.width_mm();
  const double ch_y = char_scale * page.char_mm() / page.height_mm();
  Viewport v;
  v.cell_x0 = static_cast<double>(col) * cell_w;
  v.x0 = v.cell_x0 + 6.5 * ch_x;
  v.x1 = static_cast<double>(col + 1) * cell_w - 2.5 * ch_x;
  v.y1 = area_top - static_cast<double>(row) * cell_h - (has_title ? 2.7 : 1.0) * ch_y;
  v.y0 = area_top - static_cast<double>(row + 1) * cell_h + 4.6 * ch_y;
  return v;
}

double panel_char_scale(std::size_t count, int columns) {
  const auto cols = static_cast<std::size_t>(std::max(1, columns));
  const std::size_t rows = (count + cols - 1) / cols;
  const std::size_t crowding = std::max(rows, cols);
  if (crowding <= 1) return 1.0;
  if (crowding == 2) return 0.9;
  return 0.8;
}

// Tick marks at 1, 2, 2.5 or 5 times a power of ten, labelled with just enough decimals.
struct Ticks {
  double step = 1.0;
  int minor = 5;  // subintervals between major ticks
  int decimals = 0;
  bool general = false;  // "%.3g" for very large or very small numbers
};

Ticks nice_ticks(double low, double high, double target_count) {
  Ticks t;
  const double raw = (high - low) / std::max(2.0, target_count);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double nice = f < 1.5 ? 1.0 : f < 2.25 ? 2.0 : f < 3.5 ? 2.5 : f < 7.5 ? 5.0 : 10.0;
  t.step = nice * magnitude;
  t.minor = nice == 2.0 ? 4 : 5;
  while (t.decimals < 9) {
    const double scaled = t.step * std::pow(10.0, t.decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
    ++t.decimals;
  }
  t.general = std::max(std::abs(low), std::abs(high)) >= 1e6 || t.step < 1e-4;
  return t;
}

std::string tick_label(double value, const Ticks& t) {
  if (std::abs(value) < 1e-9 * t.step) value = 0.0;  // no "-0.0"
  char buffer[64];
  if (t.general)
    std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  else
    std::snprintf(buffer, sizeof(buffer), "%.*f", t.decimals, value);
  return buffer;
}

std::size_t widest_tick_label(double low, double high, const Ticks& t) {
  std::size_t widest = 1;
  const double first = std::ceil(low / t.step - 1e-9) * t.step;
  for (double v = first; v <= high + 1e-9 * t.step; v += t.step)
    widest = std::max(widest, tick_label(v, t).size());
  return widest;
}

struct AxisTicks {
  Ticks x, y;
};

void label_ticks(PLINT axis, PLFLT value, char* label, PLINT length, PLPointer data) {
  const auto* ticks = static_cast<const AxisTicks*>(data);
  const Ticks& t = axis == PL_Y_AXIS ? ticks->y : ticks->x;
  std::snprintf(label, static_cast<std::size_t>(length), "%s", tick_label(value, t).c_str());
}

// Major tick counts that leave room for the labels: x labels side by side, y labels stacked.
double x_tick_target(const Viewport& vp, const Page& page, double char_scale) {
  const double length_ch = (vp.x1 - vp.x0) * page.width_mm() / (char_scale * page.char_mm());
  return std::clamp(length_ch / 8.0, 3.0, 10.0);
}
double y_tick_target(const Viewport& vp, const Page& page, double char_scale) {
  const double length_ch = (vp.y1 - vp.y0) * page.height_mm() / (char_scale * page.char_mm());
  return std::clamp(length_ch / 5.0, 3.0, 7.0);
}

// Room left of the axes: tick labels, a gap, the rotated y label.
constexpr double kYLabelGap = 1.6;  // character heights between tick labels and the y label
double y_label_displacement(std::size_t tick_chars) {
  return 0.8 + kCharWidthPerHeight * static_cast<double>(tick_chars) + kYLabelGap;
}
void fit_left_margin(Viewport& vp, const Page& page, double char_scale, std::size_t tick_chars) {
  const double ch_x = char_scale * page.char_mm() / page.width_mm();
  vp.x0 = vp.cell_x0 + (y_label_displacement(tick_chars) + 1.2) * ch_x;
}

bool finite_point(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

Window data_window(const Panel& panel) {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : panel.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!finite_point(s.x[i], s.y[i])) continue;
      x0 = std::min(x0, s.x[i]);
      x1 = std::max(x1, s.x[i]);
      y0 = std::min(y0, s.y[i]);
      y1 = std::max(y1, s.y[i]);
    }
  for (const auto& b : panel.bands)
    for (std::size_t i = 0; i < b.x.size(); ++i) {
      if (!(std::isfinite(b.x[i]) && std::isfinite(b.low[i]) && std::isfinite(b.high[i]))) continue;
      x0 = std::min(x0, b.x[i]);
      x1 = std::max(x1, b.x[i]);
      y0 = std::min({y0, b.low[i], b.high[i]});
      y1 = std::max({y1, b.low[i], b.high[i]});
    }
  for (const auto& h : panel.horizontal_lines) {
    y0 = std::min(y0, h.y);
    y1 = std::max(y1, h.y);
  }
  if (x1 <= x0) {
    const double pad = x0 == 0.0 ? 1.0 : 0.1 * std::abs(x0);
    x0 -= pad;
    x1 += pad;
  }
  if (y1 <= y0) {
    const double pad = y0 == 0.0 ? 1.0 : 0.1 * std::abs(y0);
    y0 -= pad;
    y1 += pad;
  } else {
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad;
    y1 += pad;
  }
  bool markers = false;
  for (const auto& s : panel.series) markers = markers || s.style.markers;
  if (markers) {  // keep symbols at the ends inside the axes
    const double pad = 0.03 * (x1 - x0);
    x0 -= pad;
    x1 += pad;
  }
  if (y1 - y0 < panel.min_y_span) {  // a (nearly) constant result is not zoomed into its noise
    const double centre = 0.5 * (y0 + y1);
    y0 = centre - 0.5 * panel.min_y_span;
    y1 = centre + 0.5 * panel.min_y_span;
  }
  Window w{x0, x1, y0, y1};
  if (panel.x_range) w.x0 = panel.x_range->min, w.x1 = panel.x_range->max;
  if (panel.y_range) w.y0 = panel.y_range->min, w.y1 = panel.y_range->max;
  return w;
}

int series_style_index(const LineSeries& series, std::size_t position) {
  const int index =
      series.style.style_index >= 0 ? series.style.style_index : static_cast<int>(position);
  return index % kSeriesColours;
}

// Points along every drawn segment (and the markers), in normalized viewport coordinates.
template <typename Visit>
void visit_drawn_points(const Panel& panel, const Window& w, Visit&& visit) {
  constexpr int kSamplesPerSegment = 12;
  for (const auto& s : panel.series) {
    bool has_previous = false;
    double previous_u = 0.0, previous_v = 0.0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!finite_point(s.x[i], s.y[i])) {
        has_previous = false;
        continue;
      }
      const double u = (s.x[i] - w.x0) / (w.x1 - w.x0);
      const double v = (s.y[i] - w.y0) / (w.y1 - w.y0);
      visit(u, v);
      if (s.style.line && has_previous)
        for (int k = 1; k < kSamplesPerSegment; ++k) {
          const double t = static_cast<double>(k) / kSamplesPerSegment;
          visit(previous_u + t * (u - previous_u), previous_v + t * (v - previous_v));
        }
      has_previous = true;
      previous_u = u;
      previous_v = v;
    }
  }
  // Band edges and reference lines take room too.
  for (const auto& b : panel.bands)
    for (std::size_t i = 0; i < b.x.size(); ++i)
      for (const double y : {b.low[i], b.high[i]})
        if (finite_point(b.x[i], y))
          visit((b.x[i] - w.x0) / (w.x1 - w.x0), (y - w.y0) / (w.y1 - w.y0));
  for (const auto& h : panel.horizontal_lines)
    for (int k = 0; k <= 4 * kSamplesPerSegment; ++k)
      visit(static_cast<double>(k) / (4 * kSamplesPerSegment), (h.y - w.y0) / (w.y1 - w.y0));
}

struct LegendSize {
  double width = 0;  // normalized viewport units
  double height = 0;
  int columns = 1;
  double text_scale = kLegendTextScale;  // relative to the panel's text
  // Distance of an inside legend from the axes: clear of the inward tick marks.
  double offset_u = 0.02;
  double offset_v = 0.02;
};

// PLplot's own size is known only after drawing; this errs on the large side (measured against
// PLplot's legend boxes: 2-column legends came out 1.21 times the plain text estimate).
constexpr double kLegendWidthMargin = 1.25;

LegendSize estimate_legend(const std::vector<std::string>& labels, const Viewport& vp,
                           const Page& page, double char_scale, int columns, double text_scale) {
  LegendSize size;
  size.columns = columns;
  size.text_scale = text_scale;
  const auto rows = (labels.size() + static_cast<std::size_t>(size.columns) - 1) /
                    static_cast<std::size_t>(size.columns);
  std::size_t longest = 0;
  for (const auto& label : labels) longest = std::max(longest, visible_chars(label));
  const double ch = char_scale * text_scale * page.char_mm();
  const double vp_w_mm = (vp.x1 - vp.x0) * page.width_mm();
  const double vp_h_mm = (vp.y1 - vp.y0) * page.height_mm();
  const double column_mm =
      kLegendLineLength * vp_w_mm + (2.0 + kCharWidthPerHeight * static_cast<double>(longest)) * ch;
  size.width = kLegendWidthMargin * size.columns * column_mm / vp_w_mm;
  size.height = (kLegendSpacing * static_cast<double>(rows) + 1.2) * ch / vp_h_mm;
  const double clearance_mm = (kMajorTickPerChar + kLegendGap) * page.char_mm();
  size.offset_u = clearance_mm / vp_w_mm;
  size.offset_v = clearance_mm / vp_h_mm;
  return size;
}

// Two columns for many entries when they fit across the axes, else one.
LegendSize estimate_legend(const std::vector<std::string>& labels, const Viewport& vp,
                           const Page& page, double char_scale, double text_scale) {
  if (labels.size() > 4) {
    const LegendSize two = estimate_legend(labels, vp, page, char_scale, 2, text_scale);
    if (two.width + 2.0 * two.offset_u <= 1.0) return two;
  }
  return estimate_legend(labels, vp, page, char_scale, 1, text_scale);
}

bool fits_inside(const LegendSize& size) {
  return size.width + 2.0 * size.offset_u <= 1.0 && size.height + 2.0 * size.offset_v <= 1.0;
}

enum class Corner { top_right, top_left, bottom_right, bottom_left, outside_right };

struct LegendPlacement {
  Corner corner = Corner::top_right;
  LegendSize size;
};

struct Box {
  double u0, u1, v0, v1;
  bool contains(double u, double v) const { return u >= u0 && u <= u1 && v >= v0 && v <= v1; }
};

Box corner_box(Corner corner, const LegendSize& size) {
  constexpr double pad = 0.025;  // clearance for line widths and marker symbols
  const bool left = corner == Corner::top_left || corner == Corner::bottom_left;
  const bool top = corner == Corner::top_left || corner == Corner::top_right;
  Box b;
  b.u0 = left ? 0.0 : 1.0 - size.offset_u - size.width - pad;
  b.u1 = left ? size.offset_u + size.width + pad : 1.0;
  b.v0 = top ? 1.0 - size.offset_v - size.height - pad : 0.0;
  b.v1 = top ? 1.0 : size.offset_v + size.height + pad;
  return b;
}

bool corner_free(const Panel& panel, const Window& window, const LegendPlacement& placement) {
  if (placement.corner == Corner::outside_right) return true;
  const Box box = corner_box(placement.corner, placement.size);
  bool free = true;
  visit_drawn_points(panel, window, [&](double u, double v) {
    if (box.contains(u, v)) free = false;
  });
  return free;
}

// Inside corner free of data; else raise the top of the y range (when the caller did not fix it)
// so a top corner is free; else outside, right of the axes (the viewport gives up the width) when
// that leaves the axes at least half their width. A legend too big for the axes (a small print
// size) is tried with smaller text first; the last resort is the top right corner inside, over the
// data but never over ticks, tick labels or the panel title.
LegendPlacement place_legend(const Panel& panel, Window& window, Viewport& vp, const Page& page,
                             double char_scale, const std::vector<std::string>& labels) {
  constexpr double kTextScales[] = {kLegendTextScale, 0.7, 0.6};
  std::optional<LegendSize> smallest_inside;
  for (const double text_scale : kTextScales) {
    LegendPlacement placement;
    placement.size = estimate_legend(labels, vp, page, char_scale, text_scale);
    if (!fits_inside(placement.size)) continue;
    if (!smallest_inside) smallest_inside = placement.size;
    for (const Corner corner :
         {Corner::top_right, Corner::top_left, Corner::bottom_right, Corner::bottom_left}) {
      placement.corner = corner;
      if (corner_free(panel, window, placement)) return placement;
    }
    if (!panel.y_range) {
      constexpr double kMaxStretch = 1.4;
      double best_stretch = std::numeric_limits<double>::infinity();
      Corner best = Corner::top_right;
      for (const Corner corner : {Corner::top_right, Corner::top_left}) {
        const Box box = corner_box(corner, placement.size);
        double highest = 0.0;
        visit_drawn_points(panel, window, [&](double u, double v) {
          if (u >= box.u0 && u <= box.u1) highest = std::max(highest, v);
        });
        const double stretch = highest / std::max(1e-6, box.v0 - 0.01);
        if (stretch < best_stretch) best_stretch = stretch, best = corner;
      }
      if (best_stretch <= kMaxStretch) {
        window.y1 = window.y0 + best_stretch * (window.y1 - window.y0);
        placement.corner = best;
        return placement;
      }
    }
    break;  // it fits but the data fill every corner: outside, at the normal size
  }
  LegendPlacement outside;
  outside.size = estimate_legend(labels, vp, page, char_scale, 1, kLegendTextScale);
  outside.corner = Corner::outside_right;
  // The estimate is generous; outside, a tight fit looks better than a wide gap.
  const double width_page =
      (outside.size.width / kLegendWidthMargin * 1.1 + 1.5 * outside.size.offset_u) *
      (vp.x1 - vp.x0);
  if (width_page <= 0.5 * (vp.x1 - vp.x0)) {
    vp.x1 -= width_page;
    return outside;
  }
  LegendPlacement last;
  last.corner = Corner::top_right;
  last.size = smallest_inside ? *smallest_inside
                              : estimate_legend(labels, vp, page, char_scale, 1, kTextScales[2]);
  return last;
}

PLINT legend_position(Corner corner) {
  switch (corner) {
    case Corner::top_right:
      return PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT;
    case Corner::top_left:
      return PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_LEFT;
    case Corner::bottom_right:
      return PL_POSITION_INSIDE | PL_POSITION_BOTTOM | PL_POSITION_RIGHT;
    case Corner::bottom_left:
      return PL_POSITION_INSIDE | PL_POSITION_BOTTOM | PL_POSITION_LEFT;
    case Corner::outside_right:
      return PL_POSITION_OUTSIDE | PL_POSITION_RIGHT;  // right of the axes, centred
  }
  return PL_POSITION_INSIDE | PL_POSITION_TOP | PL_POSITION_RIGHT;
}

void draw_axes(plstream& pls, AxisTicks& ticks, bool x_numbers) {
  pls.slabelfunc(label_ticks, &ticks);
  pls.lsty(1);
  pls.width(0.8);
  pls.col0(kGridGrey);
  pls.box(x_numbers ? "g" : "", ticks.x.step, ticks.x.minor, "g", ticks.y.step, ticks.y.minor);
  pls.width(kAxisWidth);
  pls.col0(kBlack);
  pls.box(x_numbers ? "bcnsto" : "bc", ticks.x.step, x_numbers ? ticks.x.minor : 0, "bcnstvo",
          ticks.y.step, ticks.y.minor);
  pls.slabelfunc(nullptr, nullptr);
}

void draw_zero_line(plstream& pls, const Window& w) {
  if (w.y0 >= 0.0 || w.y1 <= 0.0) return;
  pls.col0(kBlack);
  pls.width(1.0);
  pls.lsty(2);
  pls.join(w.x0, 0.0, w.x1, 0.0);
  pls.lsty(1);
}

void draw_series(plstream& pls, const LineSeries& series, int style) {
  pls.col0(kFirstSeriesColour + style);
  pls.width(kSeriesWidth);
  pls.lsty(kLineStyles[static_cast<std::size_t>(style)]);
  std::vector<PLFLT> x, y;
  x.reserve(series.x.size());
  y.reserve(series.y.size());
  const auto flush = [&] {
    if (series.style.line && x.size() >= 2)
      pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
    if (series.style.markers && !x.empty()) {
      const ScaledText markers(pls, kMarkerScale);
      pls.string(static_cast<PLINT>(x.size()), x.data(), y.data(),
                 kSymbols[static_cast<std::size_t>(style)]);
    }
    x.clear();
    y.clear();
  };
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    if (!finite_point(series.x[i], series.y[i])) {
      flush();
      continue;
    }
    x.push_back(series.x[i]);
    y.push_back(series.y[i]);
  }
  flush();
  pls.lsty(1);
}

void draw_shaded_intervals(plstream& pls, const Panel& panel, const Window& w) {
  pls.col0(kShade);
  for (const auto& i : panel.shaded_intervals) {
    PLFLT x[4] = {i.x0, i.x1, i.x1, i.x0};
    PLFLT y[4] = {w.y0, w.y0, w.y1, w.y1};
    pls.fill(4, x, y);
  }
}

// Each unbroken run of finite points as one polygon: along `high`, back along `low`.
void draw_panel_bands(plstream& pls, const Panel& panel) {
  for (const auto& b : panel.bands) {
    pls.col0(b.style_index < 0 ? kFirstBand + kSeriesColours - 1
                               : kFirstBand + b.style_index % kSeriesColours);
    const auto finite = [&](std::size_t i) {
      return std::isfinite(b.x[i]) && std::isfinite(b.low[i]) && std::isfinite(b.high[i]);
    };
    std::size_t i = 0;
    while (i < b.x.size()) {
      if (!finite(i)) {
        ++i;
        continue;
      }
      const std::size_t first = i;
      while (i < b.x.size() && finite(i)) ++i;
      std::vector<PLFLT> x, y;
      for (std::size_t k = first; k < i; ++k) {
        x.push_back(b.x[k]);
        y.push_back(b.high[k]);
      }
      for (std::size_t k = i; k-- > first;) {
        x.push_back(b.x[k]);
        y.push_back(b.low[k]);
      }
      if (x.size() >= 4) pls.fill(static_cast<PLINT>(x.size()), x.data(), y.data());
    }
  }
}

// Long dashes (mark, space in micrometres), unlike the dotted zero line.
void draw_horizontal_lines(plstream& pls, const Panel& panel, const Window& w) {
  for (const auto& h : panel.horizontal_lines) {
    if (h.y < w.y0 || h.y > w.y1) continue;
    pls.col0(kBlack);
    pls.width(1.6);
    PLINT mark = 4000, space = 2500;
    pls.styl(1, &mark, &space);
    pls.join(w.x0, h.y, w.x1, h.y);
    pls.lsty(1);
    if (!h.label.empty()) {
      // Above the line, or below it when the line runs near the top of the axes.
      const bool below = (h.y - w.y0) / (w.y1 - w.y0) > 0.85;
      const ScaledText small(pls, 0.8);
      pls.ptex(w.x1 - 0.01 * (w.x1 - w.x0), h.y + (below ? -0.06 : 0.02) * (w.y1 - w.y0), 1.0, 0.0,
               1.0, plplot_text(h.label).c_str());
    }
  }
}

// Draws the legend; returns its box as PLplot drew it, in normalized viewport coordinates.
PageBox draw_legend(plstream& pls, const Panel& panel, const LegendPlacement& placement) {
  std::vector<std::string> texts;
  std::vector<PLINT> options, text_colours, line_colours, line_styles, symbol_colours,
      symbol_numbers;
  std::vector<PLFLT> line_widths, symbol_scales;
  std::vector<const char*> symbols;
  for (std::size_t i = 0; i < panel.series.size(); ++i) {
    const LineSeries& s = panel.series[i];
    if (s.label.empty()) continue;
    const int style = series_style_index(s, i);
    texts.push_back(plplot_text(s.label));
    options.push_back((s.style.line ? PL_LEGEND_LINE : 0) |
                      (s.style.markers ? PL_LEGEND_SYMBOL : 0));
    text_colours.push_back(kBlack);
    line_colours.push_back(kFirstSeriesColour + style);
    line_styles.push_back(kLineStyles[static_cast<std::size_t>(style)]);
    line_widths.push_back(kSeriesWidth);
    symbol_colours.push_back(kFirstSeriesColour + style);
    symbol_scales.push_back(kMarkerScale);
    symbol_numbers.push_back(s.style.line ? 2 : 1);
    symbols.push_back(kSymbols[static_cast<std::size_t>(style)]);
  }
  if (texts.empty()) return {};
  std::vector<const char*> text_pointers;
  for (const auto& t : texts) text_pointers.push_back(t.c_str());
  const auto n = static_cast<PLINT>(texts.size());
  const PLINT columns = placement.size.columns;
  const PLINT rows = (n + columns - 1) / columns;
  PLFLT width = 0, height = 0;
  pls.width(kAxisWidth);
  pls.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | PL_LEGEND_ROW_MAJOR,
             legend_position(placement.corner), placement.size.offset_u, placement.size.offset_v,
             kLegendLineLength, kWhite, kBlack, 1, rows, columns, n, options.data(), 1.0,
             placement.size.text_scale, kLegendSpacing, 0.0, text_colours.data(),
             text_pointers.data(), nullptr, nullptr, nullptr, nullptr, line_colours.data(),
             line_styles.data(), line_widths.data(), symbol_colours.data(), symbol_scales.data(),
             symbol_numbers.data(), symbols.data());
  const double du = placement.size.offset_u, dv = placement.size.offset_v;
  switch (placement.corner) {
    case Corner::top_right:
      return {1.0 - du - width, 1.0 - du, 1.0 - dv - height, 1.0 - dv};
    case Corner::top_left:
      return {du, du + width, 1.0 - dv - height, 1.0 - dv};
    case Corner::bottom_right:
      return {1.0 - du - width, 1.0 - du, dv, dv + height};
    case Corner::bottom_left:
      return {du, du + width, dv, dv + height};
    case Corner::outside_right:
      return {1.0 + du, 1.0 + du + width, 0.5 - 0.5 * height, 0.5 + 0.5 * height};
  }
  return {};
}

// One panel's axes as drawn: where (viewport), what range (window), and where its legend goes.
struct PanelLayout {
  Viewport viewport;
  Window window;
  std::optional<LegendPlacement> legend;
};

std::vector<std::string> legend_labels(const Panel& panel) {
  std::vector<std::string> labels;
  for (const auto& s : panel.series)
    if (!s.label.empty()) labels.push_back(s.label);
  return labels;
}

// Panels of one quantity (the same y label) without a fixed y_range get one y range: the union of
// theirs, so two views of the same numbers can be compared at a glance.
void share_y_ranges(const LineFigure& figure, std::vector<PanelLayout>& layouts) {
  if (!figure.share_y_by_label) return;
  for (std::size_t i = 0; i < figure.panels.size(); ++i) {
    if (figure.panels[i].y_range) continue;
    double y0 = layouts[i].window.y0, y1 = layouts[i].window.y1;
    for (std::size_t j = 0; j < figure.panels.size(); ++j)
      if (!figure.panels[j].y_range && figure.panels[j].y_label == figure.panels[i].y_label) {
        y0 = std::min(y0, layouts[j].window.y0);
        y1 = std::max(y1, layouts[j].window.y1);
      }
    layouts[i].window.y0 = y0;
    layouts[i].window.y1 = y1;
  }
}

// `column_tick_chars`: widest y tick label of the panels in this column, so their axes line up.
RenderedPanel draw_line_panel(Page& page, const Panel& panel, const PanelLayout& layout,
                              double char_scale, std::size_t column_tick_chars) {
  plstream& pls = page.pls();
  const Window& w = layout.window;
  const Viewport& vp = layout.viewport;
  AxisTicks ticks;
  ticks.x = nice_ticks(w.x0, w.x1, x_tick_target(vp, page, char_scale));
  ticks.y = nice_ticks(w.y0, w.y1, y_tick_target(vp, page, char_scale));
  const std::size_t y_tick_chars =
      std::max(column_tick_chars, widest_tick_label(w.y0, w.y1, ticks.y));

  page.set_char_scale(char_scale);
  pls.vpor(vp.x0, vp.x1, vp.y0, vp.y1);
  pls.wind(w.x0, w.x1, w.y0, w.y1);
  draw_shaded_intervals(pls, panel, w);
  draw_panel_bands(pls, panel);
  draw_axes(pls, ticks, true);
  if (panel.zero_line) draw_zero_line(pls, w);
  draw_horizontal_lines(pls, panel, w);
  for (std::size_t i = 0; i < panel.series.size(); ++i)
    draw_series(pls, panel.series[i], series_style_index(panel.series[i], i));
  pls.col0(kBlack);
  pls.mtex("b", 3.2, 0.5, 0.5, plplot_text(panel.x_label).c_str());
  pls.mtex("l", y_label_displacement(y_tick_chars), 0.5, 0.5, plplot_text(panel.y_label).c_str());
  // Far enough above the axes that a subscript clears the top tick marks.
  if (!panel.title.empty()) pls.mtex("t", 1.4, 0.5, 0.5, plplot_text(panel.title).c_str());
  RenderedPanel rendered;
  rendered.axes = {vp.x0, vp.x1, vp.y0, vp.y1};
  rendered.major_tick_u = kMajorTickPerChar * page.char_mm() / ((vp.x1 - vp.x0) * page.width_mm());
  rendered.major_tick_v = kMajorTickPerChar * page.char_mm() / ((vp.y1 - vp.y0) * page.height_mm());
  if (layout.legend) {
    rendered.legend = draw_legend(pls, panel, *layout.legend);
    rendered.legend_inside = layout.legend->corner != Corner::outside_right;
  }
  page.set_char_scale(1.0);
  return rendered;
}

}  // namespace

std::string plplot_text(const std::string& marked_up) {
  std::string out;
  std::vector<char> open;  // '_' or '^' for every open group
  for (std::size_t i = 0; i < marked_up.size(); ++i) {
    const char c = marked_up[i];
    if ((c == '_' || c == '^') && i + 1 < marked_up.size() && marked_up[i + 1] == '{') {
      out += c == '_' ? "#d" : "#u";
      open.push_back(c);
      ++i;
    } else if (c == '}' && !open.empty()) {
      out += open.back() == '_' ? "#u" : "#d";
      open.pop_back();
    } else if (c == '#') {
      out += "##";
    } else {
      out += c;
    }
  }
  while (!open.empty()) {
    out += open.back() == '_' ? "#u" : "#d";
    open.pop_back();
  }
  return out;
}

std::vector<std::string> wrap_words(const std::string& text, std::size_t columns) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t line_chars = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    if (text[start] == '\n') {
      lines.push_back(line);
      line.clear();
      line_chars = 0;
      ++start;
      continue;
    }
    if (text[start] == ' ') {
      ++start;
      continue;
    }
    const std::size_t end = text.find_first_of(" \n", start);
    const std::string word =
        text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::size_t word_chars = visible_chars(word);
    if (line_chars > 0 && line_chars + 1 + word_chars > columns) {
      lines.push_back(line);
      line.clear();
      line_chars = 0;
    }
    if (line_chars > 0) {
      line += ' ';
      ++line_chars;
    }
    line += word;
    line_chars += word_chars;
    start = end == std::string::npos ? text.size() : end;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<RenderedPanel> render_line_figure(const LineFigure& figure,
                                              const std::filesystem::path& file, ImageFormat format,
                                              PageSize size) {
  Page page(file, format, size);
  const PageBands bands = page_bands(page, figure.title, figure.caption);
  draw_bands(page, bands);
  const double char_scale = panel_char_scale(figure.panels.size(), figure.panel_columns);
  const auto columns = static_cast<std::size_t>(figure.panel_columns);
  const std::size_t count = figure.panels.size();
  std::vector<PanelLayout> layouts(count);
  for (std::size_t i = 0; i < count; ++i) {
    layouts[i].viewport = panel_viewport(page, bands, i, count, figure.panel_columns,
                                         !figure.panels[i].title.empty(), char_scale);
    layouts[i].window = data_window(figure.panels[i]);
  }
  share_y_ranges(figure, layouts);
  std::vector<std::size_t> column_tick_chars(columns, 1);
  for (std::size_t i = 0; i < count; ++i) {
    const Window& w = layouts[i].window;
    const Ticks y = nice_ticks(w.y0, w.y1, y_tick_target(layouts[i].viewport, page, char_scale));
    column_tick_chars[i % columns] =
        std::max(column_tick_chars[i % columns], widest_tick_label(w.y0, w.y1, y));
  }
  for (std::size_t i = 0; i < count; ++i)
    fit_left_margin(layouts[i].viewport, page, char_scale, column_tick_chars[i % columns]);
  // Legends: a free corner, or head room above the data (which partners sharing the y range then
  // get too), or outside. A corner that the shared range filled is chosen again, once.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < count; ++i) {
      const Panel& panel = figure.panels[i];
      const std::vector<std::string> labels = legend_labels(panel);
      if (!panel.legend || labels.empty()) continue;
      PanelLayout& l = layouts[i];
      if (l.legend && corner_free(panel, l.window, *l.legend)) continue;
      if (l.legend && l.legend->corner == Corner::outside_right) continue;
      l.legend = place_legend(panel, l.window, l.viewport, page, char_scale, labels);
    }
    share_y_ranges(figure, layouts);
  }
  std::vector<RenderedPanel> rendered;
  for (std::size_t i = 0; i < count; ++i)
    rendered.push_back(draw_line_panel(page, figure.panels[i], layouts[i], char_scale,
                                       column_tick_chars[i % columns]));
  return rendered;
}

void render_box_figure(const BoxFigure& figure, const std::vector<BoxStatistics>& statistics,
                       const std::string& caption, const std::filesystem::path& file,
                       ImageFormat format, PageSize size) {
  Page page(file, format, size);
  plstream& pls = page.pls();
  const PageBands bands = page_bands(page, figure.title, caption);
  draw_bands(page, bands);
  Viewport vp = panel_viewport(page, bands, 0, 1, 1, false, 1.0);

  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& s : statistics) low = std::min(low, s.min), high = std::max(high, s.max);
  if (high <= low) high = low + 1.0;
  Window w{0.5, static_cast<double>(statistics.size()) + 0.5, low - 0.08 * (high - low),
           high + 0.08 * (high - low)};
  if (figure.y_range) w.y0 = figure.y_range->min, w.y1 = figure.y_range->max;
  AxisTicks ticks;
  ticks.x.step = 1.0;
  ticks.y = nice_ticks(w.y0, w.y1, y_tick_target(vp, page, 1.0));
  const std::size_t y_tick_chars = widest_tick_label(w.y0, w.y1, ticks.y);
  fit_left_margin(vp, page, 1.0, y_tick_chars);

  pls.vpor(vp.x0, vp.x1, vp.y0, vp.y1);
  pls.wind(w.x0, w.x1, w.y0, w.y1);
  draw_axes(pls, ticks, false);

  constexpr double kHalfWidth = 0.22;
  constexpr double kCapHalfWidth = 0.09;
  for (std::size_t g = 0; g < statistics.size(); ++g) {
    const BoxStatistics& s = statistics[g];
    const double x = static_cast<double>(g) + 1.0;
    const int colour = static_cast<int>((g + 1) % kSeriesColours);
    PLFLT bx[5] = {x - kHalfWidth, x + kHalfWidth, x + kHalfWidth, x - kHalfWidth, x - kHalfWidth};
    PLFLT by[5] = {s.q1, s.q1, s.q3, s.q3, s.q1};
    pls.col0(kFirstTint + colour);
    pls.fill(4, bx, by);
    pls.col0(kBlack);
    pls.width(kAxisWidth * 1.4);
    pls.line(5, bx, by);
    pls.width(kSeriesWidth * 1.4);
    pls.join(x - kHalfWidth, s.median, x + kHalfWidth, s.median);
    pls.width(kAxisWidth * 1.4);
    pls.join(x, s.q3, x, s.whisker_high);
    pls.join(x, s.q1, x, s.whisker_low);
    pls.join(x - kCapHalfWidth, s.whisker_high, x + kCapHalfWidth, s.whisker_high);
    pls.join(x - kCapHalfWidth, s.whisker_low, x + kCapHalfWidth, s.whisker_low);
    PLFLT mx = x, my = s.mean;
    {
      const ScaledText markers(pls, kMarkerScale);
      pls.string(1, &mx, &my, "×");
      for (const double outlier : s.outliers) {
        PLFLT ox = x, oy = outlier;
        pls.string(1, &ox, &oy, "○");
      }
    }
    if (figure.show_values) {
      const auto& values = figure.groups[g].values;
      std::vector<PLFLT> vx(values.size(), x + kHalfWidth + 0.12), vy(values.begin(), values.end());
      pls.col0(kFirstSeriesColour + colour);
      const ScaledText dots(pls, 0.6);
      pls.string(static_cast<PLINT>(vx.size()), vx.data(), vy.data(), "●");
    }
    pls.col0(kBlack);
    const double position = (x - w.x0) / (w.x1 - w.x0);
    const std::string label = figure.groups[g].label + " (n = " + std::to_string(s.n) + ")";
    pls.mtex("b", 1.6, position, 0.5, plplot_text(label).c_str());
  }
  pls.col0(kBlack);
  pls.mtex("l", y_label_displacement(y_tick_chars), 0.5, 0.5, plplot_text(figure.y_label).c_str());
}

void render_tornado_figure(const TornadoFigure& figure, const std::filesystem::path& file,
                           ImageFormat format, PageSize size) {
  Page page(file, format, size);
  plstream& pls = page.pls();
  const PageBands bands = page_bands(page, figure.title, figure.caption);
  draw_bands(page, bands);
  Viewport vp = panel_viewport(page, bands, 0, 1, 1, false, 1.0);
  // Room on the left for the longest input name.
  std::size_t longest = 1;
  for (const auto& b : figure.bars) longest = std::max(longest, visible_chars(b.label));
  const double ch_x = page.char_mm() / page.width_mm();
  vp.x0 = std::min(
      0.6, vp.cell_x0 + (2.5 + 1.05 * kCharWidthPerHeight * static_cast<double>(longest)) * ch_x);

  double low = figure.baseline, high = figure.baseline;
  for (const auto& b : figure.bars) low = std::min(low, b.low), high = std::max(high, b.high);
  if (high <= low) high = low + 1.0;
  const auto n = static_cast<double>(figure.bars.size());
  Window w{low - 0.06 * (high - low), high + 0.06 * (high - low), 0.4, n + 0.6};
  if (figure.x_range) w.x0 = figure.x_range->min, w.x1 = figure.x_range->max;
  AxisTicks ticks;
  ticks.x = nice_ticks(w.x0, w.x1, x_tick_target(vp, page, 1.0));
  ticks.y.step = 1.0;

  pls.vpor(vp.x0, vp.x1, vp.y0, vp.y1);
  pls.wind(w.x0, w.x1, w.y0, w.y1);
  pls.slabelfunc(label_ticks, &ticks);
  pls.lsty(1);
  pls.width(0.8);
  pls.col0(kGridGrey);
  pls.box("g", ticks.x.step, ticks.x.minor, "", 0.0, 0);
  constexpr double kHalfHeight = 0.3;
  constexpr int kBelow = 1, kAbove = 2;  // palette: blue left of the baseline, orange right
  for (std::size_t i = 0; i < figure.bars.size(); ++i) {
    const TornadoBar& b = figure.bars[i];
    const double y = n - static_cast<double>(i);
    const auto box = [&](double x0, double x1, int colour) {
      if (x1 <= x0) return;
      PLFLT bx[5] = {x0, x1, x1, x0, x0};
      PLFLT by[5] = {y - kHalfHeight, y - kHalfHeight, y + kHalfHeight, y + kHalfHeight,
                     y - kHalfHeight};
      pls.col0(kFirstTint + colour);
      pls.fill(4, bx, by);
      pls.col0(kFirstSeriesColour + colour);
      pls.width(kAxisWidth * 1.4);
      pls.line(5, bx, by);
    };
    box(b.low, std::min(b.high, figure.baseline), kBelow);
    box(std::max(b.low, figure.baseline), b.high, kAbove);
    pls.col0(kBlack);
    pls.mtex("lv", 0.8, (y - w.y0) / (w.y1 - w.y0), 1.0, plplot_text(b.label).c_str());
  }
  pls.col0(kBlack);
  pls.width(1.0);
  pls.join(figure.baseline, w.y0, figure.baseline, w.y1);
  pls.width(kAxisWidth);
  pls.box("bcnsto", ticks.x.step, ticks.x.minor, "bc", 0.0, 0);
  pls.slabelfunc(nullptr, nullptr);
  pls.mtex("b", 3.2, 0.5, 0.5, plplot_text(figure.x_label).c_str());
}

}  // namespace jointload::plot::detail
