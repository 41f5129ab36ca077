#include "report/forward_figures.hpp"
#include <gtest/gtest.h>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <thread>
#include "common/error.hpp"
#include "common/table.hpp"
#include "plot/figure_render.hpp"
#include "plot/figures.hpp"
#include "report/report.hpp"
#include "tests/image_checks.hpp"

namespace jointload::report {
namespace {

namespace fs = std::filesystem;

using namespace jointload::testing;

NumericTable synthetic_forward_results() {
  NumericTable table;
  table.columns = {"t_s",       "flexion_deg",       "xc_m",           "xpc_m",
                   "contact_N", "lig_MC_N",          "lig_LC_N",       "lig_AC_N",
                   "lig_PC_N",  "energy_internal_J", "work_external_J"};
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.002 * i;
    const double flexion = 54.79 - 50.0 * std::sin(15.0 * t);
    const double stretch = std::max(0.0, 54.79 - flexion - 5.0);
    table.add_row({t, flexion, -0.042 + 0.0002 * (54.79 - flexion),
                   0.025 - 0.0001 * (54.79 - flexion), 40.0 * std::sin(20.0 * t) - 2.0,
                   0.5 * stretch, 0.6 * stretch, 2.5 * stretch, 0.0, 0.02 * t * t,
                   0.02 * t * t + 1e-6 * i});
  }
  return table;
}

TEST(ForwardFigures, WritesTheStandardSetWithNumbersInDrawingUnits) {
  const fs::path folder = fresh_folder("forward");
  const NumericTable results = synthetic_forward_results();
  plot::FigureOptions options;
  options.set_pixel_size(600, 400);
  const std::vector<plot::WrittenFigure> figures = write_forward_figures(results, folder, options);
  ASSERT_EQ(figures.size(), 4u);
  for (const auto& stem : {"forward_ligament_forces", "forward_contact_force",
                           "forward_contact_points", "forward_energy"}) {
    const PngSize size = png_size(folder / (std::string(stem) + ".png"));
    EXPECT_TRUE(size.valid) << stem;
    EXPECT_EQ(size.width, 600u);
    EXPECT_EQ(size.height, 400u);
    expect_valid_svg(folder / (std::string(stem) + ".svg"));
  }
  // Contact points are drawn in mm: the numbers behind the figure are the table's metres x 1000.
  const Table points = read_csv((folder / "forward_contact_points.csv").string());
  const std::vector<double> xc = results.column("xc_m");
  const int series = points.require_column("series");
  const std::vector<double> y = points.numbers("y");
  std::size_t femur_rows = 0;
  for (std::size_t r = 0; r < points.rows(); ++r) {
    if (points.text(r, series) != "x_c (femur)") continue;
    EXPECT_DOUBLE_EQ(y[r], xc[femur_rows] * 1e3);
    ++femur_rows;
  }
  EXPECT_EQ(femur_rows, xc.size());
  // Ligament figure: 4 ligaments x 2 panels x every row.
  EXPECT_EQ(read_csv((folder / "forward_ligament_forces.csv").string()).rows(),
            8 * results.rows.size());

  RunReport report("forward");
  add_forward_key_numbers(report, results);
  const std::string md = report.markdown(folder);
  EXPECT_NE(md.find("| Minimum contact force | -2 | N |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Peak PC force | 0 | N |"), std::string::npos);

  NumericTable missing = results;
  missing.columns[4] = "contact";
  EXPECT_THROW(write_forward_figures(missing, folder), std::invalid_argument);
  EXPECT_THROW(write_forward_figures(NumericTable{results.columns, {}}, folder),
               std::invalid_argument);
}

}  // namespace
}  // namespace jointload::report
