#include "plot/figures.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"
#include "plot/figure_render.hpp"
#include "stats/descriptive.hpp"

namespace jointload::plot {

LineSeries& Panel::add_series(std::string label, std::vector<double> x, std::vector<double> y,
                              SeriesStyle style) {
  series.push_back(LineSeries{std::move(label), std::move(x), std::move(y), style});
  return series.back();
}

Band& Panel::add_band(std::string label, std::vector<double> x, std::vector<double> low,
                      std::vector<double> high, int style_index) {
  bands.push_back(
      Band{std::move(label), std::move(x), std::move(low), std::move(high), style_index});
  return bands.back();
}

void Panel::add_horizontal_line(double y, std::string label) {
  horizontal_lines.push_back(HorizontalLine{y, std::move(label)});
}

void Panel::add_shaded_interval(double x0, double x1) {
  shaded_intervals.push_back(ShadedInterval{x0, x1});
}

Panel& LineFigure::add_panel(std::string x_label, std::string y_label, std::string panel_title) {
  Panel panel;
  panel.title = std::move(panel_title);
  panel.x_label = std::move(x_label);
  panel.y_label = std::move(y_label);
  panels.push_back(std::move(panel));
  return panels.back();
}

const std::filesystem::path& WrittenFigure::preview() const {
  for (const auto& image : images)
    if (image.extension() == ".png") return image;
  if (images.empty()) throw std::logic_error("WrittenFigure '" + title + "' has no image");
  return images.front();
}

const char* extension(ImageFormat format) {
  switch (format) {
    case ImageFormat::png:
      return "png";
    case ImageFormat::svg:
      return "svg";
    case ImageFormat::pdf:
      return "pdf";
  }
  return "png";
}

int FigureOptions::width_px() const { return static_cast<int>(std::lround(width_mm / 25.4 * dpi)); }

int FigureOptions::height_px() const {
  return static_cast<int>(std::lround(height_mm / 25.4 * dpi));
}

void FigureOptions::set_pixel_size(int width, int height) {
  width_mm = width * 25.4 / dpi;
  height_mm = height * 25.4 / dpi;
}

namespace {

std::string trimmed_lower(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const std::size_t last = text.find_last_not_of(" \t");
  std::string out = text.substr(first, last - first + 1);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

FigureSize parse_figure_size(const std::string& text, const std::string& option) {
  const std::string t = trimmed_lower(text);
  if (t == "single") return {kSingleColumnWidthMm, 70.0};
  if (t == "double") return {kDoubleColumnWidthMm, 120.0};
  const auto bad = [&](const std::string& why) {
    return InputError(option + " '" + text + "': " + why +
                      " (expected single (90 x 70 mm), double (190 x 120 mm) or WxH in mm, e.g. "
                      "120x80)");
  };
  const std::size_t x = t.find('x');
  if (x == std::string::npos) throw bad("not a size");
  std::string w = t.substr(0, x), h = t.substr(x + 1);
  for (std::string* part : {&w, &h})
    if (part->size() > 2 && part->compare(part->size() - 2, 2, "mm") == 0)
      part->resize(part->size() - 2);
  FigureSize size;
  if (!parse_double(w, size.width_mm) || !parse_double(h, size.height_mm))
    throw bad("width and height must be numbers");
  if (!(size.width_mm >= 20.0 && size.width_mm <= 1000.0 && size.height_mm >= 20.0 &&
        size.height_mm <= 1000.0))
    throw bad("each side must be 20..1000 mm");
  return size;
}

std::vector<ImageFormat> parse_image_formats(const std::string& text, const std::string& option) {
  std::vector<ImageFormat> formats;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = trimmed_lower(text.substr(start, comma - start));
    ImageFormat format;
    if (item == "png")
      format = ImageFormat::png;
    else if (item == "svg")
      format = ImageFormat::svg;
    else if (item == "pdf")
      format = ImageFormat::pdf;
    else
      throw InputError(option + " '" + text + "': '" + item +
                       "' is not a format (expected a comma-separated list of png, svg, pdf)");
    if (std::find(formats.begin(), formats.end(), format) != formats.end())
      throw InputError(option + " '" + text + "': '" + item + "' is given twice");
    formats.push_back(format);
    start = comma + 1;
  }
  return formats;
}

BoxStatistics box_statistics(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("box plot group without values");
  for (const double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument("box plot value is not finite");
  std::sort(values.begin(), values.end());
  BoxStatistics s;
  s.n = values.size();
  s.min = values.front();
  s.max = values.back();
  s.q1 = stats::quantile_of_sorted(values, 0.25);
  s.median = stats::quantile_of_sorted(values, 0.5);
  s.q3 = stats::quantile_of_sorted(values, 0.75);
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(s.n);
  const double fence_low = s.q1 - 1.5 * (s.q3 - s.q1);
  const double fence_high = s.q3 + 1.5 * (s.q3 - s.q1);
  s.whisker_low = s.max;
  s.whisker_high = s.min;
  for (const double v : values) {
    if (v < fence_low || v > fence_high) {
      s.outliers.push_back(v);
      continue;
    }
    s.whisker_low = std::min(s.whisker_low, v);
    s.whisker_high = std::max(s.whisker_high, v);
  }
  return s;
}

namespace {

// Drops the markup; `sub_open`/`close` and `sup_open`/`close` replace the groups.
std::string rewrite_markup(const std::string& marked_up, const std::string& sub_open,
                           const std::string& sub_close, const std::string& sup_open,
                           const std::string& sup_close, bool escape_markdown) {
  std::string out;
  std::vector<char> open;
  for (std::size_t i = 0; i < marked_up.size(); ++i) {
    const char c = marked_up[i];
    if ((c == '_' || c == '^') && i + 1 < marked_up.size() && marked_up[i + 1] == '{') {
      out += c == '_' ? sub_open : sup_open;
      open.push_back(c);
      ++i;
    } else if (c == '}' && !open.empty()) {
      out += open.back() == '_' ? sub_close : sup_close;
      open.pop_back();
    } else if (escape_markdown && std::string_view("\\`*_[]#").find(c) != std::string_view::npos) {
      out += '\\';
      out += c;
    } else if (escape_markdown && c == '<') {
      out += "&lt;";
    } else if (escape_markdown && c == '>') {
      out += "&gt;";
    } else if (escape_markdown && c == '&') {
      out += "&amp;";
    } else {
      out += c;
    }
  }
  for (; !open.empty(); open.pop_back()) out += open.back() == '_' ? sub_close : sup_close;
  return out;
}

// A CSV cell without quoting (common/table.hpp reads no quotes): commas become semicolons.
std::string csv_cell(const std::string& marked_up) {
  std::string cell = plain_text(marked_up);
  for (char& c : cell) {
    if (c == ',') c = ';';
    if (c == '\n' || c == '\r') c = ' ';
  }
  return cell;
}

std::string comment_line(const std::string& marked_up) {
  std::string line = plain_text(marked_up);
  std::replace(line.begin(), line.end(), '\n', ' ');
  return line;
}

void check_range(const std::optional<AxisRange>& range, const char* what) {
  if (range && !(std::isfinite(range->min) && std::isfinite(range->max) && range->min < range->max))
    throw std::invalid_argument(std::string("figure ") + what + " range needs finite min < max");
}

void validate(const LineFigure& figure) {
  if (figure.panels.empty())
    throw std::invalid_argument("line figure '" + figure.title + "' has no panel");
  if (figure.panel_columns < 1) throw std::invalid_argument("line figure needs panel_columns >= 1");
  for (const Panel& panel : figure.panels) {
    check_range(panel.x_range, "x");
    check_range(panel.y_range, "y");
    if (!(std::isfinite(panel.min_y_span) && panel.min_y_span >= 0.0))
      throw std::invalid_argument("panel min_y_span must be finite and >= 0");
    bool any_point = false;
    for (const LineSeries& s : panel.series) {
      if (s.x.size() != s.y.size())
        throw std::invalid_argument("series '" + s.label + "': x has " +
                                    std::to_string(s.x.size()) + " values, y has " +
                                    std::to_string(s.y.size()));
      for (std::size_t i = 0; i < s.x.size() && !any_point; ++i)
        any_point = std::isfinite(s.x[i]) && std::isfinite(s.y[i]);
    }
    for (const Band& b : panel.bands) {
      if (b.x.size() != b.low.size() || b.x.size() != b.high.size())
        throw std::invalid_argument(
            "band '" + b.label + "': x, low and high have " + std::to_string(b.x.size()) + ", " +
            std::to_string(b.low.size()) + " and " + std::to_string(b.high.size()) + " values");
      for (std::size_t i = 0; i < b.x.size() && !any_point; ++i)
        any_point = std::isfinite(b.x[i]) && std::isfinite(b.low[i]) && std::isfinite(b.high[i]);
    }
    for (const HorizontalLine& h : panel.horizontal_lines)
      if (!std::isfinite(h.y))
        throw std::invalid_argument("horizontal line '" + h.label + "' is not at a finite y");
    for (const ShadedInterval& i : panel.shaded_intervals)
      if (!(std::isfinite(i.x0) && std::isfinite(i.x1) && i.x0 < i.x1))
        throw std::invalid_argument("shaded interval needs finite x0 < x1");
    if (!any_point)
      throw std::invalid_argument("panel '" + panel.title + "' of figure '" + figure.title +
                                  "' has no finite point to draw");
  }
}

void check_options(const FigureOptions& options) {
  constexpr double kMinMm = 20.0, kMaxMm = 1000.0;
  if (!(options.width_mm >= kMinMm && options.width_mm <= kMaxMm && options.height_mm >= kMinMm &&
        options.height_mm <= kMaxMm))
    throw std::invalid_argument("figure size must be 20..1000 mm each way");
  if (options.dpi < 36 || options.dpi > 2400)
    throw std::invalid_argument("figure dpi must be 36..2400");
  if (options.width_px() < 100 || options.height_px() < 100 || options.width_px() > 20000 ||
      options.height_px() > 20000)
    throw std::invalid_argument("figure PNG must be 100..20000 px each way (size x dpi)");
  if (!(options.font_pt >= 0.0 && options.font_pt <= 72.0))
    throw std::invalid_argument("figure font size must be 0 (automatic) or up to 72 pt");
  if (options.formats.empty()) throw std::invalid_argument("figure needs at least one format");
}

constexpr double kMmPerInch = 25.4;
constexpr double kPointsPerInch = 72.0;

// PLplot's page for one format. The cairo and svg devices take the page in points (72 per inch)
// and set the font in points from the character height in mm at that scale, so a PNG page is its
// pixel count "in points" and everything on it, text included, is dpi / 72 times its print size.
detail::PageSize page_size(const FigureOptions& options, ImageFormat format) {
  detail::PageSize page;
  double points_per_print_point = 1.0;
  if (format == ImageFormat::png) {
    page.width_units = options.width_px();
    page.height_units = options.height_px();
    points_per_print_point = options.dpi / kPointsPerInch;
  } else {
    page.width_units =
        static_cast<int>(std::lround(options.width_mm / kMmPerInch * kPointsPerInch));
    page.height_units =
        static_cast<int>(std::lround(options.height_mm / kMmPerInch * kPointsPerInch));
  }
  // The text comes out 96/72 of the font size PLplot asks for (pango lays text out at 96 dpi,
  // and the svg device scales its font-size alike; measured on both), so the height asked for is
  // 72/96 of the print size.
  constexpr double kRenderedPerNominal = 96.0 / 72.0;
  if (options.font_pt > 0.0)
    page.char_mm = options.font_pt / kRenderedPerNominal * kMmPerInch / kPointsPerInch *
                   points_per_print_point;
  return page;
}

std::filesystem::path with_extension(const std::filesystem::path& stem, const char* ext) {
  return std::filesystem::path(stem.string() + "." + ext);
}

// Image files rendered to "<file>.partial"; removed unless every file of the figure made it.
class PendingImages {
 public:
  ~PendingImages() {
    std::error_code ignored;
    for (const auto& file : partials_) std::filesystem::remove(partial(file), ignored);
  }
  static std::filesystem::path partial(const std::filesystem::path& file) {
    return std::filesystem::path(file.string() + ".partial");
  }
  // Checks that the file can be created (PLplot exits the process when it cannot open a file).
  std::filesystem::path begin(const std::filesystem::path& file) {
    const std::filesystem::path p = partial(file);
    {
      std::ofstream probe(p, std::ios::binary | std::ios::trunc);
      if (!probe) throw InputError(location(file.string()) + "cannot write figure file");
    }
    partials_.push_back(file);
    return p;
  }
  void check_written(const std::filesystem::path& file) const {
    std::error_code error;
    const auto size = std::filesystem::file_size(partial(file), error);
    if (error || size == 0) throw InputError(location(file.string()) + "figure was not rendered");
  }
  void commit() {
    for (const auto& file : partials_) std::filesystem::rename(partial(file), file);
    partials_.clear();
  }
  const std::vector<std::filesystem::path>& files() const { return partials_; }

 private:
  std::vector<std::filesystem::path> partials_;
};

std::mutex& plotting_mutex() {
  static std::mutex mutex;
  return mutex;
}

template <typename Render>
WrittenFigure write_images(const std::string& title, const std::string& caption,
                           const std::filesystem::path& stem, const FigureOptions& options,
                           Render&& render, AtomicFile* numbers) {
  if (stem.has_parent_path()) ensure_directory(stem.parent_path());
  WrittenFigure written;
  written.title = title;
  written.caption = caption;
  PendingImages pending;
  {
    const std::lock_guard<std::mutex> lock(plotting_mutex());
    for (const ImageFormat format : options.formats) {
      const auto file = with_extension(stem, extension(format));
      render(pending.begin(file), format, page_size(options, format));
      pending.check_written(file);
      written.images.push_back(file);
    }
  }
  pending.commit();
  if (numbers) {
    numbers->commit();
    written.numbers_csv = with_extension(stem, "csv");
  }
  return written;
}

}  // namespace

std::string plain_text(const std::string& marked_up) {
  return rewrite_markup(marked_up, "_", "", "^", "", false);
}

std::string markdown_text(const std::string& marked_up) {
  return rewrite_markup(marked_up, "<sub>", "</sub>", "<sup>", "</sup>", true);
}

LineSeries decimated(const LineSeries& series, std::size_t max_points) {
  const std::size_t n = series.x.size();
  if (max_points < 4 || n <= max_points || !series.style.line || series.y.size() != n)
    return series;
  LineSeries out;
  out.label = series.label;
  out.style = series.style;
  const auto keep = [&](std::size_t i) {
    out.x.push_back(series.x[i]);
    out.y.push_back(series.y[i]);
  };
  const std::size_t bucket = (n + max_points / 2 - 1) / (max_points / 2);  // two points each
  const auto finite = [&](std::size_t i) {
    return std::isfinite(series.x[i]) && std::isfinite(series.y[i]);
  };
  keep(0);
  for (std::size_t first = 1; first + 1 < n; first += bucket) {
    const std::size_t last = std::min(n - 1, first + bucket);  // [first, last)
    std::size_t low = last, high = last;
    bool broken = false;
    for (std::size_t i = first; i < last; ++i) {
      if (!finite(i)) {
        broken = true;
        continue;
      }
      if (low == last || series.y[i] < series.y[low]) low = i;
      if (high == last || series.y[i] > series.y[high]) high = i;
    }
    if (low != last) keep(std::min(low, high));
    if (broken) {  // the line breaks here, as in the full series
      out.x.push_back(std::numeric_limits<double>::quiet_NaN());
      out.y.push_back(std::numeric_limits<double>::quiet_NaN());
    }
    if (high != low && low != last) keep(std::max(low, high));
  }
  keep(n - 1);
  return out;
}

namespace {

// The figure as drawn: long line series decimated (FigureOptions::max_points_per_series).
LineFigure drawn_figure(const LineFigure& figure, std::size_t max_points) {
  LineFigure drawn = figure;
  for (Panel& panel : drawn.panels)
    for (LineSeries& s : panel.series) s = decimated(s, max_points);
  return drawn;
}

}  // namespace

WrittenFigure write_figure(const LineFigure& full_figure, const std::filesystem::path& stem,
                           const FigureOptions& options) {
  validate(full_figure);
  check_options(options);
  const LineFigure figure = drawn_figure(full_figure, options.max_points_per_series);
  std::optional<AtomicFile> numbers;
  if (options.write_numbers) {
    if (stem.has_parent_path()) ensure_directory(stem.parent_path());
    numbers.emplace(with_extension(stem, "csv"));
    auto& out = numbers->stream();
    out << "# " << comment_line(figure.title) << '\n';
    for (std::size_t p = 0; p < figure.panels.size(); ++p)
      out << "# panel " << p + 1 << ": " << comment_line(figure.panels[p].title)
          << (figure.panels[p].title.empty() ? "" : "; ")
          << "x = " << comment_line(figure.panels[p].x_label)
          << "; y = " << comment_line(figure.panels[p].y_label) << '\n';
    for (std::size_t p = 0; p < figure.panels.size(); ++p) {
      for (const HorizontalLine& h : figure.panels[p].horizontal_lines)
        out << "# panel " << p + 1 << " line: " << comment_line(h.label)
            << (h.label.empty() ? "" : ", ") << "y = " << format_number(h.y) << '\n';
      for (const ShadedInterval& i : figure.panels[p].shaded_intervals)
        out << "# panel " << p + 1 << " shaded: x = " << format_number(i.x0) << " to "
            << format_number(i.x1) << '\n';
    }
    out << "panel,series,x,y\n";
    for (std::size_t p = 0; p < figure.panels.size(); ++p)
      for (const LineSeries& s : figure.panels[p].series) {
        const std::string label = csv_cell(s.label);
        for (std::size_t i = 0; i < s.x.size(); ++i)
          if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
            out << p + 1 << ',' << label << ',' << format_number(s.x[i]) << ','
                << format_number(s.y[i]) << '\n';
      }
    for (std::size_t p = 0; p < figure.panels.size(); ++p)
      for (const Band& b : figure.panels[p].bands)
        for (const auto& [edge, values] :
             {std::pair{" (low)", &b.low}, std::pair{" (high)", &b.high}}) {
          const std::string label = csv_cell(b.label) + edge;
          for (std::size_t i = 0; i < b.x.size(); ++i)
            if (std::isfinite(b.x[i]) && std::isfinite((*values)[i]))
              out << p + 1 << ',' << label << ',' << format_number(b.x[i]) << ','
                  << format_number((*values)[i]) << '\n';
        }
  }
  return write_images(
      figure.title, figure.caption, stem, options,
      [&](const std::filesystem::path& file, ImageFormat format, detail::PageSize page) {
        detail::render_line_figure(figure, file, format, page);
      },
      numbers ? &*numbers : nullptr);
}

WrittenFigure write_figure(const BoxFigure& figure, const std::filesystem::path& stem,
                           const FigureOptions& options) {
  if (figure.groups.empty())
    throw std::invalid_argument("box figure '" + figure.title + "' has no group");
  check_range(figure.y_range, "y");
  check_options(options);
  std::vector<BoxStatistics> statistics;
  for (const BoxGroup& group : figure.groups) {
    try {
      statistics.push_back(box_statistics(group.values));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("box group '" + group.label + "': " + e.what());
    }
  }
  std::string caption = figure.caption;
  caption += std::string(caption.empty() ? "" : " ") +
             "Box: first to third quartile, line: median; whiskers: most extreme values within "
             "1.5 IQR of the box; ×: mean; ○: outliers" +
             (figure.show_values ? "; dots: individual values." : ".");

  std::optional<AtomicFile> numbers;
  if (options.write_numbers) {
    if (stem.has_parent_path()) ensure_directory(stem.parent_path());
    numbers.emplace(with_extension(stem, "csv"));
    auto& out = numbers->stream();
    out << "# " << comment_line(figure.title) << "\n# y = " << comment_line(figure.y_label)
        << "; quartiles by linear interpolation (type 7)\ngroup,quantity,value\n";
    for (std::size_t g = 0; g < statistics.size(); ++g) {
      const std::string label = csv_cell(figure.groups[g].label);
      const BoxStatistics& s = statistics[g];
      const std::pair<const char*, double> rows[] = {{"n", static_cast<double>(s.n)},
                                                     {"min", s.min},
                                                     {"q1", s.q1},
                                                     {"median", s.median},
                                                     {"q3", s.q3},
                                                     {"max", s.max},
                                                     {"whisker_low", s.whisker_low},
                                                     {"whisker_high", s.whisker_high},
                                                     {"mean", s.mean}};
      for (const auto& [name, value] : rows)
        out << label << ',' << name << ',' << format_number(value) << '\n';
      for (const double v : figure.groups[g].values)
        out << label << ",value," << format_number(v) << '\n';
    }
  }
  return write_images(
      figure.title, caption, stem, options,
      [&](const std::filesystem::path& file, ImageFormat format, detail::PageSize page) {
        detail::render_box_figure(figure, statistics, caption, file, format, page);
      },
      numbers ? &*numbers : nullptr);
}

WrittenFigure write_figure(const TornadoFigure& figure, const std::filesystem::path& stem,
                           const FigureOptions& options) {
  if (figure.bars.empty())
    throw std::invalid_argument("tornado figure '" + figure.title + "' has no bar");
  for (const TornadoBar& b : figure.bars)
    if (!(std::isfinite(b.low) && std::isfinite(b.high) && b.low <= b.high))
      throw std::invalid_argument("tornado bar '" + b.label + "' needs finite low <= high");
  if (!std::isfinite(figure.baseline))
    throw std::invalid_argument("tornado baseline is not finite");
  check_range(figure.x_range, "x");
  check_options(options);
  TornadoFigure ordered = figure;
  if (ordered.sort)
    std::stable_sort(
        ordered.bars.begin(), ordered.bars.end(),
        [](const TornadoBar& l, const TornadoBar& r) { return l.high - l.low > r.high - r.low; });
  std::optional<AtomicFile> numbers;
  if (options.write_numbers) {
    if (stem.has_parent_path()) ensure_directory(stem.parent_path());
    numbers.emplace(with_extension(stem, "csv"));
    auto& out = numbers->stream();
    out << "# " << comment_line(figure.title) << "\n# x = " << comment_line(figure.x_label)
        << "; baseline = " << format_number(figure.baseline) << "\ninput,low,high\n";
    for (const TornadoBar& b : ordered.bars)
      out << csv_cell(b.label) << ',' << format_number(b.low) << ',' << format_number(b.high)
          << '\n';
  }
  return write_images(
      figure.title, figure.caption, stem, options,
      [&](const std::filesystem::path& file, ImageFormat format, detail::PageSize page) {
        detail::render_tornado_figure(ordered, file, format, page);
      },
      numbers ? &*numbers : nullptr);
}

}  // namespace jointload::plot
