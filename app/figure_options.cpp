#include "app/figure_options.hpp"

#include <string>

#include "common/error.hpp"

namespace jointload::app {

namespace {
constexpr double kJournalFontPt = 8.0;  // most journals ask for 6-8 pt text in the printed figure
}

void add_figure_options(CLI::App& command, FigureCommandOptions& options) {
  command.add_option("--figure-size", options.size,
                     "figure print size: single (90 x 70 mm, a journal's single column), double "
                     "(190 x 120 mm) or WxH in mm, e.g. 120x80; text 8 pt in print (default "
                     "203.2x152.4, text in proportion)");
  command
      .add_option("--dpi", options.dpi,
                  "PNG resolution, pixels per inch (default 150; PNG pixels = size x dpi; SVG and "
                  "PDF are vector)")
      ->check(CLI::Range(36, 2400));
  command.add_option("--figure-formats", options.formats,
                     "figure files: any of png,svg,pdf, comma-separated (default png,svg; SVG and "
                     "PDF keep the text as text)");
}

plot::FigureOptions figure_options(const FigureCommandOptions& options) {
  plot::FigureOptions figure;
  figure.dpi = options.dpi;
  figure.formats = plot::parse_image_formats(options.formats, "--figure-formats");
  if (!options.size.empty()) {
    const plot::FigureSize size = plot::parse_figure_size(options.size, "--figure-size");
    figure.width_mm = size.width_mm;
    figure.height_mm = size.height_mm;
    figure.font_pt = kJournalFontPt;
  }
  constexpr int kMaxPixels = 20000;
  if (figure.width_px() > kMaxPixels || figure.height_px() > kMaxPixels)
    throw InputError("--dpi " + std::to_string(options.dpi) + ": a " +
                     std::to_string(figure.width_px()) + " x " +
                     std::to_string(figure.height_px()) +
                     " px PNG is over 20000 px; choose a smaller --dpi or --figure-size");
  return figure;
}

}  // namespace jointload::app
