#include "studies/forward_sensitivity_study.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "lowerlimb/forward_case.hpp"
#include "lowerlimb/forward_run.hpp"
#include "tests/studies/study_scratch.hpp"

namespace jointload::studies {
namespace {

namespace fs = std::filesystem;

class ForwardSensitivity : public StudyScratch {
 protected:
  ForwardSensitivity() : StudyScratch("jointload_forward_sensitivity_") {}
  static std::string bundled_case() { return lowerlimb::default_forward_case_path(); }
  // The bundled case with every ligament pre-strained 2 % (so that any sample's equilibrium is
  // unique: lowerlimb/forward_knee_static.hpp).
  std::string forward_case() const {
    std::ifstream in(bundled_case());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* name : {"MC: {", "LC: {", "AC: {", "PC: {"}) {
      const std::size_t at = text.find(name);
      EXPECT_NE(at, std::string::npos) << name;
      text.insert(at + 5, "initial_strain: 0.02, ");
    }
    return write("prestrained_case.yaml", text);
  }
};

const char* kFive =
    "inputs:\n"
    "  - {name: model.ligaments.AC.tibia.1, units: mm, distribution: normal, mean: 0, sd: 2}\n"
    "  - {name: model.ligaments.MC.femur.0, units: mm, distribution: normal, mean: 0, sd: 2}\n"
    "  - {name: model.ligaments.PC.initial_strain, units: percent, distribution: uniform, low: 0, "
    "high: 4}\n"
    "  - {name: model.ligaments.LC.stiffness_N_per_m2, units: percent, distribution: uniform, "
    "low: -30, high: 30}\n"
    "  - {name: load.amplitude_N, units: percent, distribution: uniform, low: -20, high: 20}\n";

TEST_F(ForwardSensitivity, ResultsDoNotDependOnTheThreadCount) {
  ForwardSensitivityOptions options;
  options.samples = 10;
  options.distributions = write("d.yaml", kFive);
  options.threads = 1;
  const ForwardSensitivityResult one = run_forward_sensitivity_study(forward_case(), options);
  options.threads = 2;
  const ForwardSensitivityResult two = run_forward_sensitivity_study(forward_case(), options);
  EXPECT_EQ(two.threads, 2u);
  EXPECT_EQ(one.samples, two.samples);
  EXPECT_EQ(one.outputs, two.outputs);
  for (std::size_t c = 0; c < one.curves.size(); ++c) EXPECT_EQ(one.curves[c], two.curves[c]);
}

// A sample's outputs equal a direct run of the case with the same changes made by hand: the
// name/unit rules do what the header says.
TEST_F(ForwardSensitivity, SampleEqualsAHandMadeChangeOfTheCase) {
  ForwardSensitivityOptions options;
  options.samples = 8;
  options.distributions = write("d.yaml", kFive);
  const ForwardSensitivityResult result = run_forward_sensitivity_study(forward_case(), options);
  const Eigen::Index i = 5;
  lowerlimb::ForwardCase c = lowerlimb::read_forward_case(forward_case());
  c.model.ligaments[lowerlimb::kAC].tibia_insertion.y() = 0.208 + result.samples(i, 0) / 1000.0;
  c.model.ligaments[lowerlimb::kMC].femur_origin.x() = -0.023 + result.samples(i, 1) / 1000.0;
  c.model.ligaments[lowerlimb::kPC].initial_strain = 0.02 + result.samples(i, 2) / 100.0;
  c.model.ligaments[lowerlimb::kLC].stiffness_N_per_m2 =
      15e6 * (1.0 + result.samples(i, 3) / 100.0);
  c.pulse.amplitude_N = 20.0 * (1.0 + result.samples(i, 4) / 100.0);
  const lowerlimb::ForwardRun run = lowerlimb::run_forward(c);
  ASSERT_TRUE(run.ok()) << run.message;
  EXPECT_DOUBLE_EQ(result.outputs(i, 0), run.summary.turning_time_s);
  EXPECT_DOUBLE_EQ(result.outputs(i, 1), run.summary.min_flexion_deg);
  EXPECT_DOUBLE_EQ(result.outputs(i, 2), run.summary.peak_contact_N);
  EXPECT_DOUBLE_EQ(result.outputs(i, 5), run.summary.peak_ligament_N[lowerlimb::kAC]);
  EXPECT_GT(result.samples(i, 2), 0.0);  // the sample did pre-strain the PC
}

// Only the pulse amplitude varies: a larger pulse turns sooner and extends further (the report's
// Figs 49-52), so the regression ranks it with a large negative SRC on both outputs.
TEST_F(ForwardSensitivity, LargerPulsesTurnSoonerAndExtendFurther) {
  ForwardSensitivityOptions options;
  options.samples = 12;
  options.distributions = write(
      "d.yaml",
      "inputs:\n"
      "  - {name: load.amplitude_N, units: percent, distribution: uniform, low: -30, high: 30}\n");
  const ForwardSensitivityResult result = run_forward_sensitivity_study(bundled_case(), options);
  EXPECT_LT(result.rankings[0].src[0], -0.9);  // turning_time_s
  EXPECT_LT(result.rankings[1].src[0], -0.9);  // min_flexion_deg
  EXPECT_GT(result.rankings[0].r_squared, 0.8);
  // The bands are ordered and span the grid to the earliest end.
  const stats::PercentileBands& b = result.bands[0];
  for (Eigen::Index k = 0; k < b.values.cols(); ++k)
    for (Eigen::Index q = 1; q < b.values.rows(); ++q)
      EXPECT_LE(b.values(q - 1, k), b.values(q, k));
  EXPECT_NEAR(result.time_s.back(), result.outputs.col(0).minCoeff(), 1e-3);
}

TEST_F(ForwardSensitivity, UnknownFieldOrWrongUnitsIsAnErrorNamingTheInput) {
  ForwardSensitivityOptions options;
  options.samples = 8;
  options.distributions = write(
      "d.yaml",
      "inputs:\n"
      "  - {name: model.ligaments.AC.tibai.1, units: mm, distribution: normal, mean: 0, sd: 2}\n");
  try {
    run_forward_sensitivity_study(forward_case(), options);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("model.ligaments.AC.tibai.1"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'model.ligaments.AC.tibia.1'"), std::string::npos) << m;
  }
  options.distributions =
      write("e.yaml",
            "inputs:\n"
            "  - {name: load.amplitude_N, units: mm, distribution: normal, mean: 0, sd: 2}\n");
  EXPECT_THROW(run_forward_sensitivity_study(forward_case(), options), InputError);
}

TEST_F(ForwardSensitivity, WritesTablesRankingsFiguresAndReport) {
  ForwardSensitivityOptions options;
  options.samples = 10;
  options.nodes = 11;
  options.distributions = write("d.yaml", kFive);
  const ForwardSensitivityResult result = run_forward_sensitivity_study(forward_case(), options);
  const fs::path out = dir_ / "out";
  write_forward_sensitivity_outputs(result, out, true);
  for (const char* f :
       {"samples.csv", "bands.csv", "peaks.yaml", "report.md", "forward_sensitivity_bands.png",
        "tornado_turning_time_s.svg", "tornado_peak_contact_N.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream samples(out / "samples.csv");
  std::string header;
  std::getline(samples, header);
  EXPECT_NE(header.find("model.ligaments.PC.initial_strain_percent"), std::string::npos) << header;
  EXPECT_NE(header.find("turning_time_s"), std::string::npos) << header;
  std::ifstream bands(out / "bands.csv");
  int lines = 0;
  for (std::string line; std::getline(bands, line);) ++lines;
  EXPECT_EQ(lines, 1 + 11);
}

}  // namespace
}  // namespace jointload::studies
