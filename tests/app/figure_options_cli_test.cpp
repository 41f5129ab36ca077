// The figure options every drawing command shares (app/figure_options.hpp), end to end through
// `jointload inverse --plots`: journal sizes and dpi give PNGs of size x dpi pixels,
// --figure-formats adds PDF, SVG keeps its text as <text>, ligament forces are in body weights like
// the other load figures, and a bad option is one error line before anything runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "common/table.hpp"
#include "tests/app/cli_test_fixture.hpp"
#include "tests/image_checks.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

class FigureOptionsCli : public CliTest {
 public:
  FigureOptionsCli() : CliTest("inverse ") {}
};

TEST_F(FigureOptionsCli, SingleColumnAt300DpiWithPdfAndSvgText) {
  const fs::path out = dir_ / "out";
  const CommandResult r =
      run("-q --frames 11 --plots --figure-size single --dpi 300 "
          "--figure-formats png,svg,pdf -o " +
          out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const testing::PngSize png = testing::png_size(out / "fig3_4_tf_forces.png");
  ASSERT_TRUE(png.valid);
  EXPECT_EQ(png.width, static_cast<std::uint32_t>(std::lround(90.0 / 25.4 * 300)));
  EXPECT_EQ(png.height, static_cast<std::uint32_t>(std::lround(70.0 / 25.4 * 300)));
  testing::expect_valid_pdf(out / "fig3_4_tf_forces.pdf");
  const std::vector<testing::SvgText> texts = testing::svg_texts(out / "fig3_4_tf_forces.svg");
  EXPECT_GT(texts.size(), 10u);
  bool axis_label = false;
  for (const testing::SvgText& t : texts)
    axis_label = axis_label || t.text == "Flexion angle (deg)";
  EXPECT_TRUE(axis_label);
}

TEST_F(FigureOptionsCli, LigamentForcesAreInBodyWeights) {
  const fs::path out = dir_ / "out";
  const CommandResult r =
      run("-q --frames 11 --plots --figure-formats png --dpi 72 -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string numbers = read_text_file((out / "fig3_10_cruciate_forces.csv").string());
  EXPECT_NE(numbers.find("y = Force (BW)"), std::string::npos) << numbers.substr(0, 300);
  const Table loads = read_csv((out / "loads.csv").string());
  const Table plotted = read_csv((out / "fig3_10_cruciate_forces.csv").string());
  // The first plotted ACL value is loads.csv's ACL_anteromedial_bw at frame 0.
  EXPECT_EQ(plotted.numbers("y").front(), loads.numbers("ACL_anteromedial_bw").front());
  // The bundles are slack over most of the bend: the flexion panel ends near the taut range, and
  // the caption (in report.md) says where they go slack.
  const std::string report = read_text_file((out / "report.md").string());
  EXPECT_NE(report.find("slack (no force) beyond"), std::string::npos);
}

TEST_F(FigureOptionsCli, BadFigureOptionsAreOneLineErrors) {
  expect_one_line_error("-q --plots --figure-size wide -o " + (dir_ / "a").string(),
                        "--figure-size");
  expect_one_line_error("-q --plots --figure-formats png,eps -o " + (dir_ / "b").string(),
                        "--figure-formats");
  expect_one_line_error("-q --plots --figure-size 1000x1000 --dpi 2400 -o " + (dir_ / "c").string(),
                        "--dpi");
  EXPECT_FALSE(fs::exists(dir_ / "a"));
}

}  // namespace
}  // namespace jointload
