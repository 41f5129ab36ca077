#include "plot/figures.hpp"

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

LineFigure sample_force_figure() {
  const std::vector<double> flexion = linspace(0.0, 120.0, 61);
  std::vector<double> ap, axial, ml;
  for (const double f : flexion) {
    const double r = f * M_PI / 180.0;
    ap.push_back(0.75 * std::sin(r - 0.38) / std::sin(2.094 - 0.38));
    axial.push_back(0.6 + 1.0 * f / 120.0);
    ml.push_back(0.1 * std::sin(r - 1.13));
  }
  LineFigure fig;
  fig.title = "Tibiofemoral contact forces";
  fig.caption =
      "A positive F_{TF-1} is a posteriorly directed force on the femur; a positive "
      "F_{TF-3} a medially directed one.";
  Panel& p = fig.add_panel("Flexion angle (°)", "Force (BW)");
  p.add_series("F_{TF-1} (AP)", flexion, ap);
  p.add_series("F_{TF-2} (axial)", flexion, axial);
  p.add_series("F_{TF-3} (ML)", flexion, ml);
  p.zero_line = true;
  return fig;
}

TEST(Figures, LineFigureWritesValidPngSvgPdfOfTheRequestedSize) {
  const fs::path folder = fresh_folder("line");
  FigureOptions options;
  options.formats = {ImageFormat::png, ImageFormat::svg, ImageFormat::pdf};
  options.set_pixel_size(800, 600);
  const WrittenFigure written = write_figure(sample_force_figure(), folder / "tf", options);
  ASSERT_EQ(written.images.size(), 3u);
  EXPECT_EQ(written.images[0], folder / "tf.png");
  EXPECT_EQ(written.preview(), folder / "tf.png");
  const PngSize size = png_size(folder / "tf.png");
  EXPECT_TRUE(size.valid);
  EXPECT_EQ(size.width, 800u);
  EXPECT_EQ(size.height, 600u);
  expect_valid_svg(folder / "tf.svg");
  expect_valid_pdf(folder / "tf.pdf");
  ASSERT_TRUE(written.numbers_csv);
  EXPECT_TRUE(fs::exists(*written.numbers_csv));
  EXPECT_EQ(written.title, "Tibiofemoral contact forces");
  EXPECT_NE(written.caption.find("F_{TF-1}"), std::string::npos);
  expect_no_partial_files(folder);
}

TEST(Figures, MultiPanelFigureAndMarkersOnlySeries) {
  const fs::path folder = fresh_folder("panels");
  LineFigure fig;
  fig.title = "Hip joint reaction forces";
  fig.caption = "+F_{H-1}: posterior; +F_{H-2}: downward; +F_{H-3}: medial, on the femur.";
  const std::vector<double> t = linspace(0.0, 1.0, 40);
  for (int k = 0; k < 3; ++k) {
    std::vector<double> y;
    for (const double ti : t) y.push_back(std::cos(3.0 * ti + k));
    Panel& p = fig.add_panel("Time (s)", "F_{H-" + std::to_string(k + 1) + "} (BW)",
                             "Component " + std::to_string(k + 1));
    p.add_series("model", t, y);
    p.add_series("samples", linspace(0.0, 1.0, 5), {0.1, 0.2, 0.3, 0.2, 0.1},
                 SeriesStyle{false, true, -1});
    p.zero_line = true;
  }
  FigureOptions options;
  options.set_pixel_size(1000, 1400);
  write_figure(fig, folder / "hip", options);
  const PngSize size = png_size(folder / "hip.png");
  EXPECT_TRUE(size.valid);
  EXPECT_EQ(size.width, 1000u);
  EXPECT_EQ(size.height, 1400u);
  expect_valid_svg(folder / "hip.svg");
}

TEST(Figures, BoxFigureWritesValidImages) {
  const fs::path folder = fresh_folder("box");
  BoxFigure fig;
  fig.title = "Maximum axial tibiofemoral contact force";
  fig.y_label = "Force (BW)";
  fig.groups = {{"Normal", {1.00, 1.20, 1.31, 1.35, 1.42, 1.47, 1.70}},
                {"TKA", {2.09, 2.30, 2.55, 2.80, 3.10, 3.53, 4.56}}};
  FigureOptions options;
  options.formats = {ImageFormat::png, ImageFormat::pdf};
  options.set_pixel_size(640, 720);
  const WrittenFigure written = write_figure(fig, folder / "box", options);
  const PngSize size = png_size(folder / "box.png");
  EXPECT_TRUE(size.valid);
  EXPECT_EQ(size.width, 640u);
  EXPECT_EQ(size.height, 720u);
  expect_valid_pdf(folder / "box.pdf");
  EXPECT_NE(written.caption.find("1.5 IQR"), std::string::npos);
  expect_no_partial_files(folder);
}

// Golden data: the numbers behind a line figure, byte for byte.
TEST(Figures, LineFigureNumbersAreTheGoldenCsv) {
  const fs::path folder = fresh_folder("line_golden");
  LineFigure fig;
  fig.title = "Ligament forces";
  Panel& p = fig.add_panel("Flexion angle (deg)", "Force (N)", "Cruciates");
  p.add_series("pACL, posterolateral", {0.0, 15.0, 30.0}, {12.9, 4.25, 0.0});
  p.add_series("pPCL", {0.0, 15.0, std::numeric_limits<double>::quiet_NaN(), 30.0},
               {22.7, 1.0 / 3.0, 5.0, -0.0});
  Panel& q = fig.add_panel("Flexion angle (deg)", "Force (N)");
  q.add_series("F_{LCL}", {0.0, 90.0}, {5.3, 1e-9});
  FigureOptions options;
  options.formats = {ImageFormat::png};
  options.set_pixel_size(400, 300);
  write_figure(fig, folder / "lig", options);
  const std::string expected =
      "# Ligament forces\n"
      "# panel 1: Cruciates; x = Flexion angle (deg); y = Force (N)\n"
      "# panel 2: x = Flexion angle (deg); y = Force (N)\n"
      "panel,series,x,y\n"
      "1,pACL; posterolateral,0,12.9\n"
      "1,pACL; posterolateral,15,4.25\n"
      "1,pACL; posterolateral,30,0\n"
      "1,pPCL,0,22.7\n"
      "1,pPCL,15,0.3333333333333333\n"
      "1,pPCL,30,0\n"
      "2,F_LCL,0,5.3\n"
      "2,F_LCL,90,1e-09\n";
  EXPECT_EQ(file_bytes(folder / "lig.csv"), expected);
  // And it reads back with the project's own CSV reader to exactly the plotted doubles.
  const Table table = read_csv((folder / "lig.csv").string());
  EXPECT_DOUBLE_EQ(table.numbers("y")[4], 1.0 / 3.0);
  EXPECT_EQ(table.numbers("y")[4], 1.0 / 3.0);
}

// Golden data: the numbers behind a box figure (hand-computed type-7 quartiles).
TEST(Figures, BoxFigureNumbersAreTheGoldenCsv) {
  const fs::path folder = fresh_folder("box_golden");
  BoxFigure fig;
  fig.title = "Groups";
  fig.y_label = "Force (BW)";
  fig.groups = {{"A", {4.0, 1.0, 100.0, 3.0, 2.0}}, {"B", {0.5, 1.5}}};
  FigureOptions options;
  options.formats = {ImageFormat::svg};
  write_figure(fig, folder / "g", options);
  const std::string expected =
      "# Groups\n"
      "# y = Force (BW); quartiles by linear interpolation (type 7)\n"
      "group,quantity,value\n"
      "A,n,5\nA,min,1\nA,q1,2\nA,median,3\nA,q3,4\nA,max,100\n"
      "A,whisker_low,1\nA,whisker_high,4\nA,mean,22\n"
      "A,value,4\nA,value,1\nA,value,100\nA,value,3\nA,value,2\n"
      "B,n,2\nB,min,0.5\nB,q1,0.75\nB,median,1\nB,q3,1.25\nB,max,1.5\n"
      "B,whisker_low,0.5\nB,whisker_high,1.5\nB,mean,1\n"
      "B,value,0.5\nB,value,1.5\n";
  EXPECT_EQ(file_bytes(folder / "g.csv"), expected);
}

TEST(Figures, BoxStatisticsMatchSortedOrderStatistics) {
  std::mt19937 random(42);
  std::normal_distribution<double> normal(1.35, 0.236);
  for (int n : {1, 2, 7, 8, 51}) {
    std::vector<double> values;
    for (int i = 0; i < n; ++i) values.push_back(normal(random));
    const BoxStatistics s = box_statistics(values);
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(s.n, static_cast<std::size_t>(n));
    EXPECT_EQ(s.min, sorted.front());
    EXPECT_EQ(s.max, sorted.back());
    const double median = n % 2 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    EXPECT_NEAR(s.median, median, 1e-15);
    EXPECT_LE(s.q1, s.median);
    EXPECT_LE(s.median, s.q3);
    EXPECT_LE(s.whisker_low, s.q1);
    EXPECT_GE(s.whisker_high, s.q3);
    for (const double v : values) {
      const bool outside = v < s.whisker_low || v > s.whisker_high;
      const bool listed = std::find(s.outliers.begin(), s.outliers.end(), v) != s.outliers.end();
      EXPECT_EQ(outside, listed);
    }
  }
  EXPECT_THROW(box_statistics({}), std::invalid_argument);
  EXPECT_THROW(box_statistics({1.0, std::nan("")}), std::invalid_argument);
}

TEST(Figures, MalformedFiguresThrowAndWriteNothing) {
  const fs::path folder = fresh_folder("malformed");
  LineFigure mismatched;
  mismatched.add_panel("x", "y").add_series("bad", {1.0, 2.0}, {1.0});
  EXPECT_THROW(write_figure(mismatched, folder / "a"), std::invalid_argument);
  LineFigure empty;
  EXPECT_THROW(write_figure(empty, folder / "b"), std::invalid_argument);
  LineFigure all_nan;
  all_nan.add_panel("x", "y").add_series("nan", {std::nan("")}, {1.0});
  EXPECT_THROW(write_figure(all_nan, folder / "c"), std::invalid_argument);
  LineFigure bad_range = sample_force_figure();
  bad_range.panels[0].y_range = AxisRange{1.0, 1.0};
  EXPECT_THROW(write_figure(bad_range, folder / "d"), std::invalid_argument);
  BoxFigure empty_group;
  empty_group.groups = {{"none", {}}};
  EXPECT_THROW(write_figure(empty_group, folder / "e"), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(folder));
}

TEST(Figures, UnwritableFolderIsAnInputError) {
  const fs::path folder = fresh_folder("unwritable");
  { std::ofstream(folder / "plain_file") << "x"; }
  EXPECT_THROW(write_figure(sample_force_figure(), folder / "plain_file" / "fig"), InputError);
}

// PLplot keeps global state; write_figure serializes, so concurrent callers still get whole files.
TEST(Figures, ConcurrentCallersGetCompleteFiles) {
  const fs::path folder = fresh_folder("threads");
  FigureOptions options;
  options.formats = {ImageFormat::png};
  options.set_pixel_size(320, 240);
  std::vector<std::thread> threads;
  for (int k = 0; k < 3; ++k)
    threads.emplace_back([&, k] {
      write_figure(sample_force_figure(), folder / ("f" + std::to_string(k)), options);
    });
  for (auto& t : threads) t.join();
  for (int k = 0; k < 3; ++k) {
    const PngSize size = png_size(folder / ("f" + std::to_string(k) + ".png"));
    EXPECT_TRUE(size.valid);
    EXPECT_EQ(size.width, 320u);
  }
  expect_no_partial_files(folder);
}

TEST(Figures, TextMarkup) {
  EXPECT_EQ(plain_text("F_{TF-1} in m^{2}"), "F_TF-1 in m^2");
  EXPECT_EQ(markdown_text("F_{TF-1} in m^{2}"), "F<sub>TF-1</sub> in m<sup>2</sup>");
  EXPECT_EQ(markdown_text("N < 0 & k*x_1 [a]"), "N &lt; 0 &amp; k\\*x\\_1 \\[a\\]");
  EXPECT_EQ(detail::plplot_text("F_{TF-1} #1 m^{2}"), "F#dTF-1#u ##1 m#u2#d");
  EXPECT_EQ(detail::plplot_text("x_{open"), "x#dopen#u");
  EXPECT_EQ(plain_text("a_b {c}"), "a_b {c}");
  const auto lines = detail::wrap_words("one two three four five", 9);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "one two");
  EXPECT_EQ(lines[1], "three");
  EXPECT_EQ(lines[2], "four five");
  EXPECT_EQ(detail::wrap_words("°°°° °°°°", 9).size(), 1u);  // counts code points, not bytes
}

}  // namespace
}  // namespace jointload::plot
