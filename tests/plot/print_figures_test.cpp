// Figures fit for a paper (issue 16): text kept as text in SVG, PDF, print sizes and dpi, titles
// never clipped, a near-constant result not zoomed into its noise, and panels of one quantity on
// one y range. Each test renders real files and inspects them (tests/image_checks.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/table.hpp"
#include "plot/figure_render.hpp"
#include "plot/figures.hpp"
#include "tests/image_checks.hpp"

namespace jointload::plot {
namespace {

namespace fs = std::filesystem;
using namespace jointload::testing;

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

LineFigure one_panel_figure(const std::string& title) {
  LineFigure fig;
  fig.title = title;
  fig.caption = "Maximum over the whole deep knee bend.";
  Panel& p = fig.add_panel("Overall contact AP translation (mm, + anterior)", "Force (BW)");
  const std::vector<double> x = linspace(-6.0, 6.0, 7);
  std::vector<double> y;
  for (const double v : x) y.push_back(3.0 + 0.1 * v);
  p.add_series("jointload", x, y, SeriesStyle{true, true, -1});
  p.legend = false;
  return fig;
}

// Every <text> of the SVG that reads as a number.
std::vector<double> numeric_texts(const fs::path& svg) {
  std::vector<double> numbers;
  for (const SvgText& text : svg_texts(svg)) {
    double value = 0.0;
    if (parse_double(text.text, value)) numbers.push_back(value);
  }
  return numbers;
}

TEST(PrintFigures, SvgKeepsTheTextAsTextElements) {
  const fs::path folder = fresh_folder("print_svg_text");
  FigureOptions options;
  options.formats = {ImageFormat::svg};
  write_figure(one_panel_figure("Maximum axial TF contact force"), folder / "f", options);
  expect_valid_svg(folder / "f.svg");
  const std::vector<SvgText> texts = svg_texts(folder / "f.svg");
  // svgcairo drew every glyph as an outline (<path> in <symbol>s) and wrote no <text> at all.
  EXPECT_TRUE(
      std::any_of(texts.begin(), texts.end(),
                  [](const SvgText& t) { return t.text == "Maximum axial TF contact force"; }))
      << texts.size() << " text elements";
  EXPECT_FALSE(numeric_texts(folder / "f.svg").empty());  // tick labels too
}

TEST(PrintFigures, JournalSizesGivePngPixelsOfSizeTimesDpiAndPdf) {
  const FigureSize single = parse_figure_size("single");
  EXPECT_EQ(single.width_mm, kSingleColumnWidthMm);
  EXPECT_EQ(parse_figure_size("double").width_mm, kDoubleColumnWidthMm);
  const FigureSize custom = parse_figure_size("120x80mm");
  EXPECT_EQ(custom.width_mm, 120.0);
  EXPECT_EQ(custom.height_mm, 80.0);
  EXPECT_THROW(parse_figure_size("wide"), InputError);
  EXPECT_THROW(parse_figure_size("0x80"), InputError);
  EXPECT_THROW(parse_figure_size("120x"), InputError);
  EXPECT_EQ(parse_image_formats("png,pdf"),
            (std::vector<ImageFormat>{ImageFormat::png, ImageFormat::pdf}));
  EXPECT_THROW(parse_image_formats("png,eps"), InputError);
  EXPECT_THROW(parse_image_formats("png,png"), InputError);

  const fs::path folder = fresh_folder("print_sizes");
  FigureOptions options;
  options.formats = {ImageFormat::png, ImageFormat::svg, ImageFormat::pdf};
  options.width_mm = single.width_mm;
  options.height_mm = single.height_mm;
  options.dpi = 300;
  options.font_pt = 8.0;
  write_figure(one_panel_figure("Maximum axial TF contact force"), folder / "f", options);
  const PngSize png = png_size(folder / "f.png");
  ASSERT_TRUE(png.valid);
  EXPECT_EQ(png.width, static_cast<std::uint32_t>(std::lround(90.0 / 25.4 * 300)));   // 1063
  EXPECT_EQ(png.height, static_cast<std::uint32_t>(std::lround(70.0 / 25.4 * 300)));  // 827
  expect_valid_pdf(folder / "f.pdf");
  // The SVG's page is the print size in points.
  const std::string svg = file_bytes(folder / "f.svg");
  EXPECT_NE(svg.find("width=\"255pt\""), std::string::npos);  // 90 mm = 255.1 pt
  expect_no_partial_files(folder);

  options.dpi = 600;
  write_figure(one_panel_figure("Maximum axial TF contact force"), folder / "g", options);
  EXPECT_EQ(png_size(folder / "g.png").width,
            static_cast<std::uint32_t>(std::lround(90 / 25.4 * 600)));
}

// Outten Fig 3.15's title ran off both edges of the page: it is wrapped, and no ink touches the
// left or right edge of the page.
TEST(PrintFigures, ALongTitleIsWrappedInsideThePage) {
  const fs::path folder = fresh_folder("print_title");
  for (const auto& [name, width_mm, height_mm, font_pt] :
       {std::tuple{"default", 203.2, 152.4, 0.0}, std::tuple{"single", 90.0, 70.0, 8.0}}) {
    FigureOptions options;
    options.formats = {ImageFormat::png};
    options.width_mm = width_mm;
    options.height_mm = height_mm;
    options.font_pt = font_pt;
    const fs::path stem = folder / name;
    write_figure(one_panel_figure(
                     "Maximum axial TF contact force versus contact translation (Outten Fig 3.15)"),
                 stem, options);
    const GreyImage image = read_grey_png(stem.string() + ".png");
    ASSERT_GT(image.width, 0u);
    const std::uint32_t margin = image.width / 100;  // 1 % of the width either side
    const InkBox top = ink_box(image, 0, image.height / 6);
    ASSERT_TRUE(top.any) << name;
    EXPECT_GE(top.x0, margin) << name << ": title touches the left edge";
    EXPECT_LE(top.x1, image.width - 1 - margin) << name << ": title touches the right edge";
  }
}

// A result that does not change (the femur-shift figure's knee loads) is drawn flat on a scale of
// the quantity, not stretched over the panel to show differences of 1e-9.
TEST(PrintFigures, MinimumYSpanKeepsANullResultFlat) {
  const fs::path folder = fresh_folder("print_null");
  LineFigure fig;
  Panel& p = fig.add_panel("Posterior femur shift (mm)", "Maximum force (BW)");
  p.add_series("", {-3.0, 0.0, 3.0}, {3.0, 3.0 + 2e-9, 3.0 - 1e-9}, SeriesStyle{true, true, -1});
  p.min_y_span = 0.75;
  FigureOptions options;
  options.formats = {ImageFormat::svg};
  write_figure(fig, folder / "f", options);
  std::vector<double> ticks;
  for (const double v : numeric_texts(folder / "f.svg"))
    if (v > 1.0) ticks.push_back(v);  // the y tick labels (x runs -3..3)
  ASSERT_GE(ticks.size(), 2u);
  const auto [lo, hi] = std::minmax_element(ticks.begin(), ticks.end());
  EXPECT_GE(*hi - *lo, 0.5);
  EXPECT_LE(*lo, 3.0);
  EXPECT_GE(*hi, 3.0);
  LineFigure bad = fig;
  bad.panels[0].min_y_span = -1.0;
  EXPECT_THROW(write_figure(bad, folder / "g", options), std::invalid_argument);
}

// Two panels of one quantity (the same y label) get the same y range, though one of them makes
// head room for its legend and their data differ.
TEST(PrintFigures, PanelsOfOneQuantityShareTheYRange) {
  const fs::path folder = fresh_folder("print_shared");
  LineFigure fig;
  fig.panel_columns = 2;
  const std::vector<double> x = linspace(0.0, 1.0, 30);
  std::vector<double> high, low;
  for (const double v : x) {
    high.push_back(1000.0 + 1000.0 * v);
    low.push_back(1000.0 + 500.0 * v * v);
  }
  Panel& left = fig.add_panel("Flexion angle (deg)", "Force (N)", "versus flexion");
  left.add_series("first", x, high);
  left.add_series("second", x, low);
  Panel& right = fig.add_panel("Normalised time t (0 to 1)", "Force (N)", "versus time");
  right.add_series("second", x, low);
  right.legend = false;
  FigureOptions options;
  options.formats = {ImageFormat::svg};
  write_figure(fig, folder / "f", options);
  std::map<double, int> y_ticks;  // y tick label -> how often it is written
  for (const double v : numeric_texts(folder / "f.svg"))
    if (v >= 900.0) ++y_ticks[v];
  ASSERT_GE(y_ticks.size(), 3u);
  for (const auto& [value, count] : y_ticks) EXPECT_EQ(count, 2) << value;

  fig.share_y_by_label = false;  // the other choice: each panel its own range
  write_figure(fig, folder / "g", options);
  std::map<double, int> own;
  for (const double v : numeric_texts(folder / "g.svg"))
    if (v >= 900.0) ++own[v];
  bool differ = false;
  for (const auto& [value, count] : own) differ = differ || count != 2;
  EXPECT_TRUE(differ);
}

// The rollback load curves' legend (seven translations) was wider than its panel: it covered the
// y tick labels, the inward ticks and the panel title. A legend inside the axes now keeps clear of
// the major ticks on every side (its box as PLplot drew it), in two columns only when they fit.
TEST(PrintFigures, ALegendStaysInsideTheAxesClearOfTheTicks) {
  const fs::path folder = fresh_folder("print_legend");
  LineFigure fig;
  fig.title = "Load curves per contact translation";
  fig.panel_columns = 2;
  fig.add_panel("Flexion angle (deg)", "Axial TF contact force (BW)", "F_{TF-2}");
  fig.add_panel("Flexion angle (deg)", "Quadriceps force (BW)", "F_{Q}");
  const std::vector<double> flexion = linspace(0.0, 100.0, 101);
  double low = INFINITY, high = -INFINITY;
  for (const char* label : {"+6", "+4", "+2", "0", "-1.85 in vivo", "-4", "-6"}) {
    const double shift = std::atof(label);
    std::vector<double> tf, q;
    for (const double f : flexion) {
      tf.push_back(0.7 + 0.01 * f + (0.9 + 0.08 * shift) * std::pow(f / 100.0, 6.0));
      q.push_back(0.3 + 0.005 * f + (3.0 + 0.2 * shift) * std::pow(f / 100.0, 6.0));
      low = std::min(low, tf.back());
      high = std::max(high, tf.back());
    }
    fig.panels[0].add_series(label, flexion, tf);
    fig.panels[1].add_series(label, flexion, q);
  }
  fig.panels[0].y_range = AxisRange{low - 0.05 * (high - low), high + 0.5 * (high - low)};
  fig.panels[1].legend = false;
  for (const auto& [name, size] :
       {std::pair{"default", detail::PageSize{1200, 900, 0.0}},
        std::pair{"single", detail::PageSize{1063, 827, 8.0 * 25.4 / 96.0 * 300.0 / 72.0}}}) {
    const std::vector<detail::RenderedPanel> panels = detail::render_line_figure(
        fig, folder / (std::string(name) + ".png"), ImageFormat::png, size);
    ASSERT_EQ(panels.size(), 2u);
    const detail::RenderedPanel& p = panels[0];
    ASSERT_TRUE(p.legend) << name;
    ASSERT_TRUE(p.legend_inside) << name;
    EXPECT_GE(p.legend->x0, p.major_tick_u) << name;
    EXPECT_LE(p.legend->x1, 1.0 - p.major_tick_u) << name;
    EXPECT_GE(p.legend->y0, p.major_tick_v) << name;
    EXPECT_LE(p.legend->y1, 1.0 - p.major_tick_v) << name;
    EXPECT_FALSE(panels[1].legend);
  }
}

// A 100,000-point series is drawn decimated (FigureOptions::max_points_per_series): the envelope
// and the peaks stay, a break stays a break, and the .csv lists the points drawn.
TEST(PrintFigures, LongSeriesAreDecimatedKeepingPeaksAndBreaks) {
  const std::size_t n = 100000;
  LineSeries s;
  s.label = "long";
  for (std::size_t i = 0; i < n; ++i) {
    s.x.push_back(static_cast<double>(i));
    s.y.push_back(std::sin(0.001 * static_cast<double>(i)));
  }
  s.y[31415] = 7.0;   // a one-frame spike
  s.y[77777] = -5.0;  // and a dip
  s.y[50000] = NAN;   // a break
  const LineSeries d = decimated(s, 4000);
  EXPECT_LE(d.x.size(), 4003u);
  EXPECT_GE(d.x.size(), 3900u);
  EXPECT_EQ(*std::max_element(
                d.y.begin(), d.y.end(),
                [](double a, double b) { return std::isnan(a) || (!std::isnan(b) && a < b); }),
            7.0);
  bool dip = false, gap = false;
  for (std::size_t i = 0; i < d.y.size(); ++i) {
    dip = dip || d.y[i] == -5.0;
    gap = gap || std::isnan(d.y[i]);
    if (i > 0 && !std::isnan(d.x[i]) && !std::isnan(d.x[i - 1])) {
      EXPECT_LT(d.x[i - 1], d.x[i]);
    }
  }
  EXPECT_TRUE(dip);
  EXPECT_TRUE(gap);
  EXPECT_EQ(d.x.front(), 0.0);
  EXPECT_EQ(d.x.back(), static_cast<double>(n - 1));
  // Short series, markers-only series and 0 (never) are left whole.
  EXPECT_EQ(decimated(s, 0).x.size(), n);
  LineSeries markers = s;
  markers.style.line = false;
  EXPECT_EQ(decimated(markers, 4000).x.size(), n);

  const fs::path folder = fresh_folder("print_decimated");
  LineFigure fig;
  fig.add_panel("Frame", "Value").series.push_back(s);
  FigureOptions options;
  options.formats = {ImageFormat::png};
  write_figure(fig, folder / "f", options);
  const Table numbers = read_csv((folder / "f.csv").string());
  EXPECT_LE(numbers.rows(), 4003u);
  const std::vector<double> y = numbers.numbers("y");
  EXPECT_EQ(*std::max_element(y.begin(), y.end()), 7.0);
}

}  // namespace
}  // namespace jointload::plot
