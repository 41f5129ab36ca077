#pragma once
// The figure options every command that draws figures takes, written once:
//   --figure-size single|double|WxH   print size: a journal's single column (90 x 70 mm), double
//                                     column (190 x 120 mm) or W x H mm; text at 8 pt in print
//                                     (default: 203.2 x 152.4 mm, text in proportion)
//   --dpi N                           PNG resolution (default 150; 300 or 600 for print)
//   --figure-formats LIST             png,svg,pdf in any combination (default png,svg)
// (plot/figures.hpp: FigureOptions, parse_figure_size, parse_image_formats.)
#include <CLI/CLI.hpp>
#include <string>

#include "plot/figures.hpp"

namespace jointload::app {

struct FigureCommandOptions {
  std::string size;  // empty: FigureOptions' default
  int dpi = 150;
  std::string formats = "png,svg";
};

void add_figure_options(CLI::App& command, FigureCommandOptions& options);

// Throws InputError naming the option for a malformed size or format list.
plot::FigureOptions figure_options(const FigureCommandOptions& options);

}  // namespace jointload::app
