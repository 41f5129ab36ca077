// Issue 16, end to end: no result file holds a non-finite number (an overflow is an error naming
// the frame and the quantity), absurd options are errors, and doubtful results are warned about
// once each (with --strict: refused).
#include <algorithm>
#include <sstream>

#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

class PlausibilityCli : public CliTest {
 protected:
  fs::path data(const std::string& relative) const {
    return fs::path(JOINTLOAD_SOURCE_DIR) / "data" / relative;
  }
  // The sample normal subject with its registration table cut at `last_flexion_deg`.
  fs::path cut_subject(double last_flexion_deg) const {
    std::istringstream in(read_text_file(data("subjects/sample_normal_registration.csv").string()));
    std::string table, line;
    bool header_seen = false;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (header_seen && std::stod(line.substr(0, line.find(','))) > last_flexion_deg) continue;
      header_seen = true;
      table += line + "\n";
    }
    write("cut_registration.csv", table);
    return write("cut.yaml",
                 "name: cut\ngroup: normal\nside: right\nfacing: left\n"
                 "fluoroscope_rotation_deg: 0\nbody_weight_N: 757\nmax_flexion_deg: 120\n"
                 "cruciates: {acl: true, pcl: true}\nregistration: cut_registration.csv\n");
  }
  static int lines_with(const std::string& text, const std::string& fragment) {
    int n = 0;
    for (std::size_t at = text.find(fragment); at != std::string::npos;
         at = text.find(fragment, at + 1))
      ++n;
    return n;
  }
};

TEST_F(PlausibilityCli, AnOverflowingLoadIsAnErrorNamingFrameAndQuantity) {
  const fs::path parameters =
      write("huge.yaml", "ground_reaction_N:\n  superior: [1e200, 1e200, 1e200]\n");
  const fs::path out = dir_ / "out";
  expect_one_line_error(
      "inverse -q --frames 11 --parameters " + parameters.string() + " -o " + out.string(),
      "is not finite");
  const CommandResult r =
      run("inverse -q --frames 11 --parameters " + parameters.string() + " -o " + out.string());
  EXPECT_NE(r.err.find("loads: row "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(t = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'tf_resultant_N': inf"), std::string::npos) << r.err;  // sqrt(1e400)
  EXPECT_FALSE(fs::exists(out));
}

// Found by fuzz_parameters: a mass that overflows the inertia computed from it was a raw
// std::invalid_argument from the engine; now an error at the model's node.
TEST_F(PlausibilityCli, AnOverflowingInertiaIsAnInputErrorAtTheModelNode) {
  const fs::path parameters = write("heavy_thigh.yaml", "thigh: {mass_kg: 1e308}\n");
  expect_one_line_error("inverse -q --frames 11 --parameters " + parameters.string() + " -o " +
                            (dir_ / "out").string(),
                        "'bodies.femur.inertia_kg_m2': is not finite");
}

TEST_F(PlausibilityCli, AbsurdForwardOptionsAreErrors) {
  const fs::path out = dir_ / "out";
  expect_one_line_error("forward -q --dt inf -o " + out.string(), "--dt");
  expect_one_line_error("forward -q --amplitude 1e400 -o " + out.string(), "--amplitude");
  expect_one_line_error("forward -q --dt 1 -o " + out.string(), "solver.dt_s");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(PlausibilityCli, ExtrapolatingPastTheFittedRangeWarnsOnceAndStrictRefuses) {
  const fs::path subject = cut_subject(90.0);
  const fs::path out = dir_ / "out";
  const CommandResult r = run("inverse -q --frames 21 " + subject.string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines_with(r.err, "outside the fitted range"), 1) << r.err;
  EXPECT_NE(r.err.find("0..90 deg"), std::string::npos) << r.err;
  EXPECT_NE(read_text_file((out / "report.md").string()).find("outside the fitted range"),
            std::string::npos);
  const fs::path strict_out = dir_ / "strict";
  expect_one_line_error(
      "inverse -q --strict --frames 21 " + subject.string() + " -o " + strict_out.string(),
      "--strict");
  EXPECT_FALSE(fs::exists(strict_out));
  // The bundled subject stays inside its range: no warning.
  const CommandResult plain = run("inverse -q --frames 21 -o " + (dir_ / "plain").string());
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(plain.err, "");
}

TEST_F(PlausibilityCli, ImplausibleLoadsWarnOnceAndStrictRefuses) {
  const fs::path parameters =
      write("heavy.yaml", "ground_reaction_N:\n  superior: [40000, 0, 0, 0, 0, 0, 0]\n");
  const std::string arguments = "--frames 21 --parameters " + parameters.string() + " -o ";
  const CommandResult r = run("inverse -q " + arguments + (dir_ / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines_with(r.err, "implausible loads beyond 20 body weights"), 1) << r.err;
  expect_one_line_error("inverse -q --strict " + arguments + (dir_ / "strict").string(),
                        "implausible loads");
  EXPECT_FALSE(fs::exists(dir_ / "strict"));
}

TEST_F(PlausibilityCli, EnergyDriftWarnsAndStrictRefuses) {
  std::string text = read_text_file(data("forward/default_case.yaml").string());
  const std::string from = "tibia_mass_kg: 3.1479";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "tibia_mass_kg: 1e-6");
  const fs::path light = write("light.yaml", text);
  const CommandResult r = run("forward -q " + light.string() + " -o " + (dir_ / "out").string());
  const CommandResult plain = run("forward -q -o " + (dir_ / "plain").string());
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(plain.err, "");         // the bundled case drifts far less than 1 %
  ASSERT_EQ(r.status, 0) << r.err;  // a 1 mg tibia: about 40 % drift at the report's step
  ASSERT_EQ(lines_with(r.err, "energy drift"), 1) << r.err;
  expect_one_line_error("forward -q --strict " + light.string() + " -o " + (dir_ / "s").string(),
                        "energy drift");
  EXPECT_FALSE(fs::exists(dir_ / "s"));
}

}  // namespace
}  // namespace jointload
