#include "studies/sensitivity_study.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "common/output.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "tests/studies/study_scratch.hpp"

namespace jointload::studies {
namespace {

namespace fs = std::filesystem;

class Sensitivity : public StudyScratch {
 protected:
  Sensitivity() : StudyScratch("jointload_sensitivity_") {}
  static std::string subject() {
    return (fs::path(JOINTLOAD_SOURCE_DIR) / "data/subjects/sample_normal.yaml").string();
  }
};

const char* kFour =
    "inputs:\n"
    "  - {name: ligaments.MCL_deep.stiffness_N, units: percent, distribution: uniform, low: -40, "
    "high: 40}\n"
    "  - {name: ligaments.PCL_anterolateral.femoral_m.1, units: mm, distribution: normal, mean: "
    "0, sd: 2}\n"
    "  - {name: ligaments.ACL_anteromedial.extension_ratio, units: percent, distribution: normal, "
    "mean: 0, sd: 2}\n"
    "  - {name: patella_tilt_deg, units: deg, distribution: normal, mean: 0, sd: 3}\n"
    "  - {name: thigh.mass_kg, units: percent, distribution: normal, mean: 0, sd: 10}\n";

TEST_F(Sensitivity, ResultsDoNotDependOnTheThreadCount) {
  SensitivityOptions options;
  options.samples = 24;
  options.frames = 21;
  options.distributions = write("d.yaml", kFour);
  options.threads = 1;
  const SensitivityResult one = run_sensitivity_study(subject(), options);
  options.threads = 2;
  const SensitivityResult two = run_sensitivity_study(subject(), options);
  EXPECT_EQ(two.threads, 2u);
  EXPECT_EQ(one.samples, two.samples);
  EXPECT_EQ(one.peaks, two.peaks);
  for (std::size_t c = 0; c < one.curves.size(); ++c) EXPECT_EQ(one.curves[c], two.curves[c]);
  EXPECT_EQ(one.rankings[0].src, two.rankings[0].src);
}

// A sample's loads equal a direct run with the same changes written by hand into a parameter
// file and the kinematics: the name/unit rules do what the header says.
TEST_F(Sensitivity, SampleEqualsAHandWrittenParameterChange) {
  SensitivityOptions options;
  options.samples = 8;
  options.frames = 21;
  options.distributions = write("d.yaml", kFour);
  const SensitivityResult result = run_sensitivity_study(subject(), options);
  const int i = 5;
  const double stiffness = 1000.0 * (1.0 + result.samples(i, 0) / 100.0);  // MCL_deep 1000 N
  const double femoral_y = 0.01405 + result.samples(i, 1) / 1000.0;        // PCL_al [1]
  const double ratio = 1.0 + result.samples(i, 2) / 100.0;                 // ACL_am 1.0
  const double thigh = 8.4832 * (1.0 + result.samples(i, 4) / 100.0);
  const std::string parameters = write(
      "p.yaml", "ligaments:\n  MCL_deep: {stiffness_N: " + format_number(stiffness) +
                    "}\n  PCL_anterolateral: {femoral_m: [0.0112, " + format_number(femoral_y) +
                    ", -0.00475]}\n  ACL_anteromedial: {extension_ratio: " + format_number(ratio) +
                    "}\nthigh: {mass_kg: " + format_number(thigh) + "}\n");
  lowerlimb::LoadedSubject loaded = lowerlimb::load_subject(subject(), parameters);
  const kin::ChannelPolynomial& tilt = loaded.kinematics.polynomial(kin::Channel::PatellaTilt);
  std::vector<double> c(tilt.coefficients.begin(), tilt.coefficients.begin() + tilt.degree + 1);
  c[0] += result.samples(i, 3);
  loaded.kinematics.set_polynomial(kin::Channel::PatellaTilt, c);
  lowerlimb::InverseRunOptions run_options;
  run_options.frames = 21;
  const lowerlimb::InverseRun run =
      lowerlimb::run_inverse(loaded.subject, loaded.kinematics, run_options);
  for (std::size_t k = 0; k < result.curve_names.size(); ++k) {
    const std::vector<double> y = run.result.column(result.curve_names[k]);
    for (std::size_t f = 0; f < y.size(); ++f)
      EXPECT_NEAR(result.curves[k](i, static_cast<Eigen::Index>(f)), y[f],
                  1e-12 * (1.0 + std::abs(y[f])))
          << result.curve_names[k] << " frame " << f;
  }
  // And the perturbation matters: sample 5 differs from sample 6.
  EXPECT_NE(result.peaks(5, 3), result.peaks(6, 3));
}

TEST_F(Sensitivity, RanksTheOnlyInfluentialInputFirst) {
  SensitivityOptions options;
  options.samples = 40;
  options.frames = 21;
  // The patellar ligament angle moves the axial force by tenths of BW; a 0.001 % change of the
  // shank mass cannot.
  options.distributions = write(
      "d.yaml",
      "inputs:\n"
      "  - {name: patellar_ligament_angle_deg, units: deg, distribution: normal, mean: 0, sd: 3}\n"
      "  - {name: shank.mass_kg, units: percent, distribution: normal, mean: 0, sd: 0.001}\n");
  const SensitivityResult result = run_sensitivity_study(subject(), options);
  ASSERT_EQ(result.curve_names[0], "tf_axial_bw");
  const stats::RegressionRanking& axial = result.rankings[0];
  EXPECT_EQ(axial.order.front(), 0u);
  EXPECT_GT(std::abs(axial.src[0]), 10 * std::abs(axial.src[1]));
  EXPECT_GT(axial.r_squared, 0.9);
}

TEST_F(Sensitivity, BadNamesAndUnitsNameTheInput) {
  SensitivityOptions options;
  options.samples = 10;
  options.frames = 11;
  auto error_of = [&](const std::string& input) {
    options.distributions = write("bad.yaml", "inputs:\n  - " + input + "\n");
    try {
      run_sensitivity_study(subject(), options);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("{name: ligaments.NOPE.stiffness_N, units: N, distribution: normal, mean: 0, "
                     "sd: 1}")
                .find("input 'ligaments.NOPE.stiffness_N' (N): names neither"),
            std::string::npos);
  EXPECT_NE(error_of("{name: patella_tilt_deg, units: mm, distribution: normal, mean: 0, sd: 1}")
                .find("units must be deg"),
            std::string::npos);
  EXPECT_NE(error_of("{name: thigh.mass_kg, units: mm, distribution: normal, mean: 0, sd: 1}")
                .find("mm perturbs a parameter in metres"),
            std::string::npos);
}

TEST_F(Sensitivity, WritesSamplesPeaksAndReport) {
  SensitivityOptions options;
  options.samples = 12;
  options.frames = 11;
  options.distributions = write("d.yaml", kFour);
  const SensitivityResult result = run_sensitivity_study(subject(), options);
  write_sensitivity_outputs(result, dir_ / "out", false);
  EXPECT_TRUE(fs::exists(dir_ / "out/samples.csv"));
  EXPECT_TRUE(fs::exists(dir_ / "out/peaks.yaml"));
  EXPECT_TRUE(fs::exists(dir_ / "out/report.md"));
}

}  // namespace
}  // namespace jointload::studies
