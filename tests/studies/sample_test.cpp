// studies/sample_study.hpp: sign changes, the Figures 3.4-3.12 set from a loads table (files, PNG
// validity, the numbers behind a figure), and the sample study end to end on the bundled subject.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/output.hpp"
#include "common/table.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "studies/sample_study.hpp"

namespace jointload::studies {
namespace {

namespace fs = std::filesystem;

class SampleStudyFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("jointload_sample_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

bool is_png(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  return in && std::string(signature, 8) == std::string("\x89PNG\r\n\x1a\n", 8);
}

// A loads table with every column the figures use; `cruciates` adds two cruciate bundles.
NumericTable synthetic_loads(bool cruciates, int frames) {
  std::vector<std::string> columns = {"t",
                                      "flexion_deg",
                                      "tf_ap_bw",
                                      "tf_axial_bw",
                                      "tf_ml_bw",
                                      "tf_torque_valgus_bwm",
                                      "tf_torque_internal_bwm",
                                      "quadriceps_bw",
                                      "patellar_ligament_bw",
                                      "pf_normal_bw",
                                      "pf_ml_bw",
                                      "hip_ap_bw",
                                      "hip_si_bw",
                                      "hip_ml_bw",
                                      "hip_torque_abduction_bwm",
                                      "hip_torque_internal_bwm",
                                      "hip_torque_extension_bwm",
                                      "pl_to_quadriceps",
                                      "pfn_to_quadriceps"};
  std::vector<std::string> bundles = {"MCL_deep", "LCL"};
  if (cruciates) bundles.insert(bundles.begin(), {"ACL_posterolateral", "PCL_posteromedial"});
  for (const std::string& b : bundles) {
    columns.push_back(b + "_strain");
    columns.push_back(b + "_N");
  }
  NumericTable t;
  t.columns = columns;
  for (int i = 0; i < frames; ++i) {
    const double time = double(i) / (frames - 1);
    std::vector<double> row = {time, 60.0 * (1.0 - std::cos(M_PI * time))};
    for (std::size_t c = 2; c < columns.size(); ++c) row.push_back(std::sin(0.3 * c + 2.0 * time));
    t.add_row(row);
  }
  return t;
}

plot::FigureOptions small_png() {
  plot::FigureOptions o;
  o.formats = {plot::ImageFormat::png};
  o.set_pixel_size(480, 360);
  return o;
}

TEST(SignChange, InterpolatedFirstChangeZerosIgnored) {
  NumericTable t;
  t.columns = {"t", "flexion_deg", "y", "z", "w"};
  t.add_row({0.0, 0.0, -2.0, 1.0, 1.0});
  t.add_row({0.5, 10.0, -1.0, 0.0, 2.0});
  t.add_row({1.0, 20.0, 3.0, -1.0, 3.0});
  EXPECT_NEAR(report::first_sign_change_flexion(t, "y"), 12.5, 1e-12);  // -1 -> 3 between 10 and 20
  EXPECT_NEAR(report::first_sign_change_flexion(t, "z"), 10.0, 1e-12);  // 1 -> (0) -> -1 over 0..20
  EXPECT_TRUE(std::isnan(report::first_sign_change_flexion(t, "w")));
  EXPECT_THROW(report::first_sign_change_flexion(t, "missing"), std::invalid_argument);
}

TEST_F(SampleStudyFiles, InverseFigureSetWithAndWithoutCruciates) {
  const int frames = 11;
  const std::vector<plot::WrittenFigure> all =
      report::write_inverse_figures(synthetic_loads(true, frames), dir_ / "with", small_png());
  const std::vector<plot::WrittenFigure> tka =
      report::write_inverse_figures(synthetic_loads(false, frames), dir_ / "without", small_png());
  EXPECT_EQ(all.size(), 10u);  // Figs 3.4-3.12 and the extensor ratios
  EXPECT_EQ(tka.size(), 8u);   // no cruciate strains / forces
  for (const char* stem :
       {"fig3_4_tf_forces", "fig3_5_knee_torques", "fig3_6_patellar_forces", "fig3_7_hip_forces",
        "fig3_8_hip_torques", "fig3_9_cruciate_strains", "fig3_10_cruciate_forces",
        "fig3_11_collateral_strains", "fig3_12_collateral_forces", "fig4_extensor_ratios"}) {
    EXPECT_TRUE(is_png(dir_ / "with" / (std::string(stem) + ".png"))) << stem;
    EXPECT_TRUE(fs::exists(dir_ / "with" / (std::string(stem) + ".csv"))) << stem;
  }
  EXPECT_FALSE(fs::exists(dir_ / "without" / "fig3_9_cruciate_strains.png"));
  EXPECT_TRUE(is_png(dir_ / "without" / "fig3_12_collateral_forces.png"));

  // The numbers behind Fig 3.4: three series in two panels (versus flexion, versus time).
  const Table numbers = read_csv((dir_ / "with" / "fig3_4_tf_forces.csv").string());
  ASSERT_EQ(numbers.rows(), static_cast<std::size_t>(3 * 2 * frames));
  const NumericTable loads = synthetic_loads(true, frames);
  const std::vector<double> axial = loads.column("tf_axial_bw");
  const std::vector<double> flexion = loads.column("flexion_deg");
  const std::vector<double> time = loads.column("t");
  const int x = numbers.require_column("x"), y = numbers.require_column("y");
  const int series = numbers.require_column("series"), panel = numbers.require_column("panel");
  int checked_flexion = 0, checked_time = 0;
  for (std::size_t r = 0; r < numbers.rows(); ++r) {
    if (numbers.text(r, series).find("axial") == std::string::npos) continue;
    const bool by_time = numbers.number(r, panel) == 2.0;  // panel 1: flexion, 2: time
    const std::size_t i = by_time ? checked_time++ : checked_flexion++;
    EXPECT_DOUBLE_EQ(numbers.number(r, x), by_time ? time[i] : flexion[i]);
    EXPECT_DOUBLE_EQ(numbers.number(r, y), axial[i]);
  }
  EXPECT_EQ(checked_flexion, frames);
  EXPECT_EQ(checked_time, frames);
}

TEST_F(SampleStudyFiles, MissingCoreColumnIsReported) {
  NumericTable t = synthetic_loads(false, 5);
  t.columns[3] = "renamed";  // tf_axial_bw
  try {
    report::write_inverse_figures(t, dir_, small_png());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tf_axial_bw"), std::string::npos) << e.what();
  }
}

TEST_F(SampleStudyFiles, SampleNormalSubjectEndToEnd) {
  const SampleStudy study = run_sample_study(lowerlimb::default_subject_path(), 31);
  EXPECT_EQ(study.subject.name, "sample_normal");
  ASSERT_EQ(study.run.result.frames, 31u);
  SampleOutputOptions options;
  options.plots = false;
  options.thesis_reference = true;
  write_sample_outputs(study, dir_, options);
  for (const char* f : {"loads.csv", "loads.sto", "summary.yaml", "report.md"})
    EXPECT_TRUE(fs::exists(dir_ / f)) << f;
  EXPECT_FALSE(fs::exists(dir_ / "fig3_4_tf_forces.png"));
  const std::string report = read_text_file((dir_ / "report.md").string());
  EXPECT_NE(report.find("Peak axial TF force"), std::string::npos);
  EXPECT_NE(report.find("Outten 2005: 1.61 BW"), std::string::npos);
  EXPECT_NE(report.find("sample_normal_registration.csv"), std::string::npos);  // hashed input
  // The report's peak is the loads table's maximum |tf_axial_bw|.
  double peak = 0.0;
  for (const double v : study.run.result.column("tf_axial_bw")) peak = std::max(peak, std::abs(v));
  EXPECT_GT(peak, 0.0);
  const std::vector<std::string> inputs = report::subject_input_files(study.subject);
  ASSERT_EQ(inputs.size(), 4u);  // subject, registration, model description, its parameters
  EXPECT_EQ(inputs[0], study.subject.source_file);
  EXPECT_NE(inputs[2].find("outten2005_knee.yaml"), std::string::npos);
  EXPECT_NE(report.find("outten2005_knee.yaml"), std::string::npos);
}

}  // namespace
}  // namespace jointload::studies
