#pragma once
// Paper-style figures for every run: a small description of what to draw (no plotting library in
// this header), and write_figure(), which renders it with PLplot (pngcairo, svg, pdfcairo devices).
//
// What one call writes, for a stem "out/tf_forces":
//   out/tf_forces.png  raster for quick viewing (1200 x 900 px unless FigureOptions says otherwise)
//   out/tf_forces.svg  vector for papers (and/or .pdf; FigureOptions::formats)
//   out/tf_forces.csv  the exact numbers plotted, so a figure can be checked or replotted:
//                      line figures:  panel,series,x,y            (one row per plotted point; a
//                                     band's rows are "LABEL (low)" and "LABEL (high)"; reference
//                                     lines and shaded spans are '#' comment lines)
//                      box figures:   group,quantity,value        (n, min, q1, median, q3, max,
//                                     whisker_low, whisker_high, mean, then every value)
//                      tornado:       input,low,high              (bars from top to bottom)
// Every file is rendered to "<file>.partial" first and renamed into place only when all of them
// were written, so a failed call never leaves a half-written figure set behind.
//
// Text markup (titles, labels, legends, captions): "F_{TF-1}" subscripts, "m^{2}" superscripts;
// UTF-8 (deg sign, Greek) is drawn as is. The .csv and report.md get the plain form "F_TF-1".
//
// Typical use (the inverse command's Figure 3.4):
//   LineFigure fig;
//   fig.title = "Tibiofemoral contact forces";
//   fig.caption = "+F_{TF-1}: posterior force on the femur; +F_{TF-3}: medial force on the femur.";
//   Panel& p = fig.add_panel("Flexion angle (deg)", "Force (BW)");
//   p.add_series("F_{TF-1} (AP)", flexion_deg, f_ap_bw);
//   p.add_series("F_{TF-2} (axial)", flexion_deg, f_axial_bw);
//   p.zero_line = true;
//   const WrittenFigure written = write_figure(fig, out / "tf_forces_vs_flexion");
//
// Plotting is serialized behind one process-wide mutex (PLplot keeps global state), so callers may
// call write_figure() from several threads; the calls simply take turns.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace jointload::plot {

enum class ImageFormat { png, svg, pdf };

struct AxisRange {
  double min = 0.0;
  double max = 1.0;
};

// How a series is drawn. Series without an explicit style take the n-th entry of the built-in
// cycle (colour-blind-safe Okabe-Ito colours, each with its own dash pattern and, where markers
// are on, its own symbol), so curves stay distinct in greyscale print too.
struct SeriesStyle {
  bool line = true;      // connect the points
  bool markers = false;  // draw a symbol at every point
  int style_index = -1;  // -1: position of the series in its panel
};

struct LineSeries {
  std::string label;         // legend entry (empty: not in the legend)
  std::vector<double> x, y;  // same length; a non-finite x or y breaks the line there
  SeriesStyle style;
};

// A filled region between two curves on the same x values: a mean +- SD band, or the area of a
// supra-threshold cluster between the threshold and an SPM curve. Drawn behind the series, in a
// light tint of the colour of series style `style_index` (-1: neutral grey); not in the legend
// (name it beside its series or in the caption). A non-finite value breaks the band there.
struct Band {
  std::string label;                 // names the band's rows in the .csv
  std::vector<double> x, low, high;  // same length
  int style_index = -1;
};

// A dashed horizontal reference line across the panel (a critical threshold), its label written
// at the right end just above it; the y range includes it.
struct HorizontalLine {
  double y = 0;
  std::string label;
};

// A light grey full-height span between two x values, behind everything else.
struct ShadedInterval {
  double x0 = 0;
  double x1 = 0;
};

// One set of axes. A figure with one panel is an ordinary plot.
struct Panel {
  std::string title;    // drawn above the panel (may be empty for a single-panel figure)
  std::string x_label;  // with units: "Flexion angle (deg)"
  std::string y_label;  // with units: "Force (BW)"
  std::vector<LineSeries> series;
  std::vector<Band> bands;
  std::vector<HorizontalLine> horizontal_lines;
  std::vector<ShadedInterval> shaded_intervals;
  bool zero_line = false;  // thin dotted y = 0 line (sign changes are the thesis's talking points)
  bool legend = true;
  std::optional<AxisRange> x_range;  // default: the data's range
  std::optional<AxisRange> y_range;  // default: the data's range plus a small margin
  // The default y range is at least this wide (data units), centred on the data: a result that
  // does not change (a null result, a load that stays put) is drawn flat on a sensible scale, not
  // stretched over the whole height to show its rounding noise. 0: no minimum.
  double min_y_span = 0.0;

  LineSeries& add_series(std::string label, std::vector<double> x, std::vector<double> y,
                         SeriesStyle style = {});
  Band& add_band(std::string label, std::vector<double> x, std::vector<double> low,
                 std::vector<double> high, int style_index = -1);
  void add_horizontal_line(double y, std::string label = "");
  void add_shaded_interval(double x0, double x1);
};

struct LineFigure {
  std::string title;          // figure title, top of the page
  std::string caption;        // sign conventions and definitions, bottom of the page (wrapped)
  std::vector<Panel> panels;  // drawn in rows of `panel_columns` (2x2, 3x1 ...)
  int panel_columns = 1;
  // Panels with the same y label (one quantity, one unit) and no y_range of their own share one y
  // range (the union of theirs), so two views of the same numbers read alike.
  bool share_y_by_label = true;

  Panel& add_panel(std::string x_label, std::string y_label, std::string panel_title = "");
};

struct BoxGroup {
  std::string label;
  std::vector<double> values;
};

// Box-and-whisker plot (Outten Fig 3.13): box from the first to the third quartile with the
// median line, whiskers to the most extreme values within 1.5 IQR of the box (Tukey), points
// beyond drawn as outliers, the mean as a cross, and every value as a small dot beside the box.
struct BoxFigure {
  std::string title;
  std::string caption;
  std::string y_label;  // with units
  std::vector<BoxGroup> groups;
  std::optional<AxisRange> y_range;
  bool show_values = true;
};

// Horizontal bars of input influence (a tornado plot): one bar per input from `low` to `high` on
// the x axis (a standardised regression coefficient from 0, or the output range when the input
// goes from its low to its high value), inputs named on the left, the widest bar on top unless
// `sort` is false (then in the order given), the part of a bar left of `baseline` in one colour
// and the part right of it in another, a thin vertical line at the baseline.
struct TornadoBar {
  std::string label;
  double low = 0;
  double high = 0;
};

struct TornadoFigure {
  std::string title;
  std::string caption;
  std::string x_label;  // with units
  std::vector<TornadoBar> bars;
  double baseline = 0;
  bool sort = true;
  std::optional<AxisRange> x_range;  // default: the bars and the baseline plus a margin
};

// Quartiles by stats::quantile_of_sorted (type 7, stats/descriptive.hpp). Throws
// std::invalid_argument for an empty or non-finite sample.
struct BoxStatistics {
  std::size_t n = 0;
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0, mean = 0;
  double whisker_low = 0, whisker_high = 0;  // most extreme values within 1.5 IQR of the box
  std::vector<double> outliers;              // values beyond the whiskers, ascending
};
BoxStatistics box_statistics(std::vector<double> values);

// Print size and resolution. PNG: width_mm and height_mm at `dpi` (a 90 mm figure at 300 dpi is
// 1063 px wide); SVG and PDF: the same size in points (1/72 in), the text kept as text (SVG <text>
// elements by PLplot's own svg device, PDF fonts by the cairo pdf device), so a journal's editor
// can search and restyle it. The default, 203.2 x 152.4 mm (8 x 6 in) at 150 dpi, is a
// 1200 x 900 px PNG.
struct FigureOptions {
  std::vector<ImageFormat> formats = {ImageFormat::png, ImageFormat::svg};
  double width_mm = 203.2;
  double height_mm = 152.4;
  int dpi = 150;  // PNG pixels per inch (SVG/PDF are vector: only their size counts)
  // Base text size in print (tick labels; titles are 1.15x, legends and captions smaller). 0: in
  // proportion to the page (PLplot's own default, about 1 % of width + height), as for the
  // default size; the journal sizes use 8 pt.
  double font_pt = 0.0;
  bool write_numbers = true;  // the .csv beside the images
  // A line series longer than this is drawn (and listed in the .csv) decimated: per bucket of
  // consecutive points, the lowest and the highest in their order, the first and last points, and
  // every break; peaks and the curve's envelope stay as they are, so a 100,000-frame run draws
  // as fast as a short one (its every number is in the result tables). 0: never decimate.
  std::size_t max_points_per_series = 4000;

  int width_px() const;  // PNG size: round(mm / 25.4 * dpi)
  int height_px() const;
  // A quick preview of w x h pixels at the current dpi (sets width_mm and height_mm).
  void set_pixel_size(int width, int height);
};

// Journal figure widths (Elsevier, Springer and most biomechanics journals): a single column is
// 90 mm wide, a double (full page) column 190 mm.
constexpr double kSingleColumnWidthMm = 90.0;
constexpr double kDoubleColumnWidthMm = 190.0;

struct FigureSize {
  double width_mm = 0.0;
  double height_mm = 0.0;
};
// "single" (90 x 70 mm), "double" (190 x 120 mm) or "WxH" in millimetres ("120x80", 20..1000 mm
// each way). Throws InputError naming `option` and what was given.
FigureSize parse_figure_size(const std::string& text, const std::string& option = "--figure-size");
// "png,svg,pdf" (any of them, comma-separated, no repeats). Throws InputError naming `option`.
std::vector<ImageFormat> parse_image_formats(const std::string& text,
                                             const std::string& option = "--figure-formats");

// What was written, for RunReport::add_figure and for logs.
struct WrittenFigure {
  std::string title;    // marked up (plain_text() / markdown_text() to print)
  std::string caption;  // marked up; box figures include the drawing conventions
  std::vector<std::filesystem::path> images;  // in FigureOptions::formats order
  std::optional<std::filesystem::path> numbers_csv;

  // The first PNG image when there is one, else the first image.
  const std::filesystem::path& preview() const;
};

// Write the figure's images (+ numbers) at `stem` + extension; the folder must exist or be
// creatable. Throws std::invalid_argument for a malformed figure (no panels, x/y of different
// lengths, no finite point, min >= max in a range), InputError when a file cannot be written.
WrittenFigure write_figure(const LineFigure& figure, const std::filesystem::path& stem,
                           const FigureOptions& options = {});
WrittenFigure write_figure(const BoxFigure& figure, const std::filesystem::path& stem,
                           const FigureOptions& options = {});
// Also std::invalid_argument for no bars, a non-finite bound or low > high.
WrittenFigure write_figure(const TornadoFigure& figure, const std::filesystem::path& stem,
                           const FigureOptions& options = {});

// The points `write_figure` draws for one series (FigureOptions::max_points_per_series): all of
// them when there are at most `max_points` (or max_points is 0, or the series has no line),
// else the decimation described there.
LineSeries decimated(const LineSeries& series, std::size_t max_points);

// Text markup helpers (see the top of this file).
std::string plain_text(const std::string& marked_up);  // "F_{TF-1}" -> "F_TF-1"
// "F_{TF-1}" -> "F<sub>TF-1</sub>"; Markdown's special characters and <, >, & are escaped.
std::string markdown_text(const std::string& marked_up);

const char* extension(ImageFormat format);  // "png", "svg", "pdf"

}  // namespace jointload::plot
