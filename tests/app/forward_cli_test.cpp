// `jointload forward` end to end (app/cmd_forward.cpp): files, columns, errors.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class ForwardCli : public ::testing::Test {
 protected:
  fs::path folder_ = fs::temp_directory_path() /
                     ("jointload_forward_cli_" +
                      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
  void SetUp() override {
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  // Runs `jointload forward ARGUMENTS`; returns its exit status, stderr in `errors`.
  int run(const std::string& arguments, std::string& errors) {
    return run_command("forward", arguments, errors);
  }
  // Runs `jointload SUBCOMMAND ARGUMENTS`; stdout goes to stdout.txt in the test's folder.
  int run_command(const std::string& subcommand, const std::string& arguments,
                  std::string& errors) {
    const fs::path err = folder_ / "stderr.txt";
    const std::string command = std::string(JOINTLOAD_BINARY) + " " + subcommand + " " + arguments +
                                " >" + (folder_ / "stdout.txt").string() + " 2>" + err.string();
    const int status = std::system(command.c_str());
    errors = slurp(err);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
};

TEST_F(ForwardCli, DefaultCaseWritesTableStoAndSummary) {
  std::string errors;
  const fs::path out = folder_ / "out";
  ASSERT_EQ(run("-o " + out.string(), errors), 0) << errors;
  std::ifstream csv(out / "forward.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header,
            "t_s,flexion_deg,x0_m,y0_m,x0_acc_mps2,y0_acc_mps2,alpha_acc_radps2,xc_m,xpc_m,"
            "contact_N,lig_MC_N,lig_LC_N,lig_AC_N,lig_PC_N,iterations,energy_internal_J,"
            "work_external_J");
  EXPECT_EQ(first.substr(0, 2), "0,");  // the start pose at t = 0
  EXPECT_TRUE(fs::exists(out / "forward.sto"));
  const std::string summary = slurp(out / "summary.yaml");
  EXPECT_NE(summary.find("stop: turning_point"), std::string::npos) << summary;
  EXPECT_NE(summary.find("max_energy_drift_pct:"), std::string::npos);
  EXPECT_NE(summary.find("mean_newton_iterations:"), std::string::npos);
  EXPECT_NE(summary.find("min_contact_N:"), std::string::npos);
  for (const auto& entry : fs::directory_iterator(out))
    EXPECT_EQ(entry.path().extension() == ".partial", false) << entry.path();
}

TEST_F(ForwardCli, OptionsOverrideTheCase) {
  std::string errors;
  const fs::path out = folder_ / "out";
  ASSERT_EQ(run("-o " + out.string() +
                    " --pulse sine --amplitude 60 --duration 0.1 --dt 2e-4 --end-time 0.05 "
                    "--tolerance 1e-6 --max-iterations 50",
                errors),
            0)
      << errors;
  const std::string summary = slurp(out / "summary.yaml");
  EXPECT_NE(summary.find("shape: sine"), std::string::npos) << summary;
  EXPECT_NE(summary.find("amplitude_N: 60"), std::string::npos) << summary;
  EXPECT_NE(summary.find("stop: end_time"), std::string::npos) << summary;
  EXPECT_NE(summary.find("end_time_s: 0.05"), std::string::npos) << summary;
}

TEST_F(ForwardCli, SweepWritesThirtyCases) {
  std::string errors;
  const fs::path out = folder_ / "out";
  ASSERT_EQ(run("-o " + out.string() + " --sweep --dt 4e-4", errors), 0) << errors;
  std::ifstream csv(out / "sweep.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(
      line.rfind("shape,amplitude_N,duration_s,turning_time_s,end_time_s,min_flexion_deg,", 0), 0u);
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 30);
  EXPECT_NE(errors.find("30/30"), std::string::npos) << errors;  // progress on stderr
}

// Issue 16: `forward --sweep --plots` used to draw nothing; it draws the turning times, with the
// plotted numbers beside the figure and the figure named in report.md.
TEST_F(ForwardCli, SweepWithPlotsDrawsTheTurningTimes) {
  std::string errors;
  const fs::path out = folder_ / "out";
  ASSERT_EQ(run("-o " + out.string() + " --sweep --plots --dt 4e-4", errors), 0) << errors;
  for (const char* extension : {".png", ".svg", ".csv"})
    EXPECT_TRUE(fs::exists(out / (std::string("forward_sweep_turning_times") + extension)))
        << extension;
  std::ifstream numbers(out / "forward_sweep_turning_times.csv");
  const std::string text((std::istreambuf_iterator<char>(numbers)),
                         std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("0.15 s pulse"), std::string::npos) << text.substr(0, 400);
  std::ifstream report(out / "report.md");
  const std::string md((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(md.find("forward_sweep_turning_times"), std::string::npos);
}

TEST_F(ForwardCli, UnilateralContactThatWouldPullFailsWithoutFiles) {
  std::string errors;
  const fs::path out = folder_ / "out";
  EXPECT_EQ(run("-o " + out.string() + " --unilateral", errors), 1);
  EXPECT_EQ(errors.rfind("jointload: error: ", 0), 0u) << errors;
  EXPECT_NE(errors.find("contact would have to pull"), std::string::npos) << errors;
  EXPECT_FALSE(fs::exists(out / "forward.csv"));
}

TEST_F(ForwardCli, BadInputIsOneLineErrorNamingTheProblem) {
  std::string errors;
  const fs::path out = folder_ / "out";
  EXPECT_EQ(run((folder_ / "missing.yaml").string() + " -o " + out.string(), errors), 1);
  EXPECT_NE(errors.find("missing.yaml"), std::string::npos) << errors;
  const fs::path bad = folder_ / "bad.yaml";
  std::ofstream(bad) << "model: {tibia_mass_kg: 3}\n";
  EXPECT_EQ(run(bad.string() + " -o " + out.string(), errors), 1);
  EXPECT_NE(errors.find("'model.femur_profile'"), std::string::npos) << errors;
  EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 1) << errors;
  EXPECT_NE(run("-o " + out.string() + " --dt -1", errors), 0);
  EXPECT_NE(errors.find("--dt"), std::string::npos) << errors;
  EXPECT_FALSE(fs::exists(out / "forward.csv"));
}

}  // namespace

namespace {

// `jointload study forward-sensitivity` end to end: a small study, and a bad input that leaves
// no folder.
class ForwardSensitivityCli : public ForwardCli {
 protected:
  int study(const std::string& arguments, std::string& errors) {
    return run_command("study forward-sensitivity", arguments, errors);
  }
};

TEST_F(ForwardSensitivityCli, BundledDistributionsRunAndWriteTheStudy) {
  std::string errors;
  const fs::path out = folder_ / "out";
  ASSERT_EQ(study("--samples 40 --no-plots -o " + out.string(), errors), 0) << errors;
  for (const char* f : {"samples.csv", "bands.csv", "peaks.yaml", "report.md"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  EXPECT_NE(slurp(out / "peaks.yaml").find("turning_time_s:"), std::string::npos);
  EXPECT_NE(slurp(folder_ / "stdout.txt").find("40 samples of 24 inputs"), std::string::npos)
      << slurp(folder_ / "stdout.txt");
}

TEST_F(ForwardSensitivityCli, MisspeltInputIsOneLineAndNoFolder) {
  const fs::path d = folder_ / "d.yaml";
  std::ofstream(d) << "inputs:\n  - {name: load.amplitud_N, units: percent, distribution: "
                      "normal, mean: 0, sd: 5}\n";
  std::string errors;
  const fs::path out = folder_ / "out";
  EXPECT_EQ(study("--samples 10 --distributions " + d.string() + " -o " + out.string(), errors), 1);
  EXPECT_NE(errors.find("did you mean 'load.amplitude_N'"), std::string::npos) << errors;
  EXPECT_EQ(std::count(errors.begin(), errors.end(), '\n'), 1) << errors;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
