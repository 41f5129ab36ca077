#include "plot/spm_figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "common/table.hpp"
#include "plot/figures.hpp"
#include "stats/permutation.hpp"
#include "stats/random_field.hpp"
#include "stats/spm.hpp"
#include "tests/image_checks.hpp"

namespace jointload::plot {
namespace {

namespace fs = std::filesystem;
using namespace jointload::testing;

std::vector<double> grid(int n, double from, double step) {
  std::vector<double> x;
  for (int i = 0; i < n; ++i) x.push_back(from + step * i);
  return x;
}

TEST(FigurePanels, BandsReferenceLinesAndShadedIntervalsAreDrawnAndListed) {
  const fs::path folder = fresh_folder("bands");
  LineFigure fig;
  fig.title = "Bands";
  Panel& p = fig.add_panel("x (deg)", "y (N)");
  p.add_series("mean", {0.0, 1.0, 2.0}, {1.0, 2.0, 1.5});
  p.add_band("mean ± SD", {0.0, 1.0, 2.0}, {0.5, 1.5, 1.0}, {1.5, 2.5, 2.0}, 0);
  p.add_horizontal_line(3.0, "t* = 3");
  p.add_shaded_interval(0.5, 1.25);
  FigureOptions options;
  options.formats = {ImageFormat::png, ImageFormat::svg};
  options.set_pixel_size(500, 400);
  write_figure(fig, folder / "b", options);
  EXPECT_TRUE(png_size(folder / "b.png").valid);
  expect_valid_svg(folder / "b.svg");
  EXPECT_EQ(file_bytes(folder / "b.csv"),
            "# Bands\n"
            "# panel 1: x = x (deg); y = y (N)\n"
            "# panel 1 line: t* = 3, y = 3\n"
            "# panel 1 shaded: x = 0.5 to 1.25\n"
            "panel,series,x,y\n"
            "1,mean,0,1\n1,mean,1,2\n1,mean,2,1.5\n"
            "1,mean ± SD (low),0,0.5\n1,mean ± SD (low),1,1.5\n1,mean ± SD (low),2,1\n"
            "1,mean ± SD (high),0,1.5\n1,mean ± SD (high),1,2.5\n1,mean ± SD (high),2,2\n");
  // A panel may hold only a band.
  LineFigure band_only;
  band_only.add_panel("x", "y").add_band("b", {0.0, 1.0}, {0.0, 0.0}, {1.0, 2.0});
  EXPECT_NO_THROW(write_figure(band_only, folder / "only", options));
  expect_no_partial_files(folder);
}

TEST(FigurePanels, MalformedAdditionsThrow) {
  const fs::path folder = fresh_folder("bad_bands");
  LineFigure a;
  a.add_panel("x", "y").add_band("b", {0.0, 1.0}, {0.0}, {1.0, 2.0});
  EXPECT_THROW(write_figure(a, folder / "a"), std::invalid_argument);
  LineFigure b;
  Panel& pb = b.add_panel("x", "y");
  pb.add_series("s", {0.0, 1.0}, {0.0, 1.0});
  pb.add_horizontal_line(std::nan(""));
  EXPECT_THROW(write_figure(b, folder / "b"), std::invalid_argument);
  LineFigure c;
  Panel& pc = c.add_panel("x", "y");
  pc.add_series("s", {0.0, 1.0}, {0.0, 1.0});
  pc.add_shaded_interval(1.0, 0.5);
  EXPECT_THROW(write_figure(c, folder / "c"), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(Tornado, WritesImagesAndSortedNumbers) {
  const fs::path folder = fresh_folder("tornado");
  TornadoFigure fig;
  fig.title = "Influence on peak axial force";
  fig.x_label = "Standardised regression coefficient";
  fig.caption = "Bars: SRC of each input.";
  fig.bars = {{"ACL stiffness", 0.0, 0.12},
              {"MCL insertion x (mm)", -0.55, 0.0},
              {"Patellar tilt", 0.0, 0.31},
              {"Contact ML position", -0.2, 0.25}};
  FigureOptions options;
  options.formats = {ImageFormat::png, ImageFormat::pdf};
  options.set_pixel_size(900, 600);
  const WrittenFigure written = write_figure(fig, folder / "t", options);
  EXPECT_EQ(written.images.size(), 2u);
  const PngSize size = png_size(folder / "t.png");
  EXPECT_TRUE(size.valid);
  EXPECT_EQ(size.width, 900u);
  expect_valid_pdf(folder / "t.pdf");
  EXPECT_EQ(file_bytes(folder / "t.csv"),
            "# Influence on peak axial force\n"
            "# x = Standardised regression coefficient; baseline = 0\n"
            "input,low,high\n"
            "MCL insertion x (mm),-0.55,0\n"
            "Contact ML position,-0.2,0.25\n"
            "Patellar tilt,0,0.31\n"
            "ACL stiffness,0,0.12\n");
  fig.sort = false;
  write_figure(fig, folder / "u", options);
  EXPECT_EQ(read_csv((folder / "u.csv").string()).text(0, 0), "ACL stiffness");
  TornadoFigure bad = fig;
  bad.bars[0].low = 1.0;  // low > high
  EXPECT_THROW(write_figure(bad, folder / "bad", options), std::invalid_argument);
  bad.bars.clear();
  EXPECT_THROW(write_figure(bad, folder / "bad", options), std::invalid_argument);
  EXPECT_FALSE(fs::exists(folder / "bad.csv"));
  expect_no_partial_files(folder);
}

TEST(SpmFigure, GridPositionInterpolatesFractionalNodes) {
  const std::vector<double> x = {30.0, 31.0, 33.0};
  EXPECT_DOUBLE_EQ(grid_position(x, 0.5), 30.5);
  EXPECT_DOUBLE_EQ(grid_position(x, 1.25), 31.5);
  EXPECT_DOUBLE_EQ(grid_position(x, -1.0), 30.0);
  EXPECT_DOUBLE_EQ(grid_position(x, 7.0), 33.0);
}

struct Example {
  stats::Curves normal, tka;
  std::vector<double> x;
};

Example example() {
  const stats::Curves y = stats::gaussian_random_fields(24, 61, 12.0, 21);
  Example e;
  e.normal = (y.topRows(12).array() + 2.0).matrix();
  e.tka = (y.bottomRows(12).array() + 2.0).matrix();
  for (Eigen::Index q = 20; q <= 45; ++q)
    e.tka.col(q).array() += 2.0 * std::sin(M_PI * static_cast<double>(q - 20) / 25.0);
  e.x = grid(61, 30.0, 1.0);
  return e;
}

TEST(SpmFigure, ShowsMeansThresholdsAndShadedClusters) {
  const Example e = example();
  const stats::SpmResult result = stats::spm_inference(stats::spm_ttest2(e.normal, e.tka));
  ASSERT_FALSE(result.clusters.empty());
  const LineFigure fig = spm_figure(result, e.x, "Flexion angle (deg)", "Axial force (BW)",
                                    {{"Normal", e.normal}, {"TKA", e.tka}});
  ASSERT_EQ(fig.panels.size(), 2u);
  EXPECT_EQ(fig.panels[0].series.size(), 2u);
  EXPECT_EQ(fig.panels[0].bands.size(), 2u);
  const Panel& spm = fig.panels[1];
  ASSERT_EQ(spm.horizontal_lines.size(), 2u);  // +-t*
  EXPECT_DOUBLE_EQ(spm.horizontal_lines[0].y, result.threshold);
  EXPECT_DOUBLE_EQ(spm.horizontal_lines[1].y, -result.threshold);
  ASSERT_EQ(spm.bands.size(), result.clusters.size());
  const Band& shade = spm.bands[0];
  const stats::SpmCluster& c = result.clusters[0];
  EXPECT_NEAR(shade.x.front(), 30.0 + c.start, 1e-12);  // grid starts at 30, step 1
  EXPECT_NEAR(shade.x.back(), 30.0 + c.end, 1e-12);
  for (std::size_t i = 0; i < shade.x.size(); ++i) {  // between the curve and -t*
    EXPECT_LE(shade.low[i], -result.threshold + 1e-12);
    EXPECT_NEAR(shade.high[i], -result.threshold, 1e-12);
  }
  EXPECT_NE(fig.caption.find("random field theory"), std::string::npos);
  EXPECT_NE(fig.caption.find("Clusters:"), std::string::npos);
  const fs::path folder = fresh_folder("spm");
  FigureOptions options;
  options.formats = {ImageFormat::png};
  options.set_pixel_size(900, 1000);
  write_figure(fig, folder / "spm", options);
  EXPECT_TRUE(png_size(folder / "spm.png").valid);

  stats::PermutationOptions perm_options;
  perm_options.max_permutations = 2000;
  const stats::PermutationResult perm = stats::permutation_ttest2(e.normal, e.tka, perm_options);
  const LineFigure pf = spm_figure(perm, e.x, "Flexion angle (deg)", "Axial force (BW)",
                                   {{"Normal", e.normal}, {"TKA", e.tka}});
  EXPECT_NE(pf.caption.find("2000 random relabellings"), std::string::npos);
  EXPECT_EQ(pf.panels[1].bands.size(), perm.clusters.size());
  EXPECT_THROW(spm_figure(result, grid(60, 0, 1), "x", "y", {}), std::invalid_argument);
}

}  // namespace
}  // namespace jointload::plot
