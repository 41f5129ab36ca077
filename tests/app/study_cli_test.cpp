// `jointload study compare|rollback|sample` end to end: output files, progress on stderr, the
// cohort's stats.yaml equal to `jointload stats` on its subjects.csv, and one-line errors with exit
// status 1 that leave no output behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "common/table.hpp"
#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

class StudyCli : public CliTest {
 protected:
  std::string out(const std::string& name) const { return (dir_ / "out" / name).string(); }
  std::string quoted_out() const { return "'" + (dir_ / "out").string() + "'"; }
};

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST_F(StudyCli, CompareWritesTablesStatsFiguresAndReport) {
  const CommandResult r = run("study compare -o " + quoted_out() + " --frames 31 --threads 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("14 subjects in 2 groups"), std::string::npos) << r.out;
  EXPECT_EQ(lines(r.err), 14u) << r.err;  // one progress line per subject
  EXPECT_NE(r.err.find("jointload study compare: [14/14]"), std::string::npos) << r.err;
  for (const char* f : {"subjects.csv", "stats.yaml", "cohort_box.png", "cohort_box.svg",
                        "cohort_box.csv", "cohort_curves.png", "report.md"})
    EXPECT_TRUE(fs::exists(out(f))) << f;

  const Table subjects = read_csv(out("subjects.csv"));
  ASSERT_EQ(subjects.rows(), 14u);
  EXPECT_EQ(subjects.text(0, subjects.require_column("group")), "normal");
  EXPECT_EQ(subjects.text(13, subjects.require_column("group")), "tka");
  EXPECT_EQ(subjects.text(0, subjects.require_column("metric")), "tf_axial_bw");

  // stats.yaml is exactly what `jointload stats` computes from subjects.csv.
  const CommandResult stats = run("stats '" + out("subjects.csv") + "' --digits 0");
  ASSERT_EQ(stats.status, 0) << stats.err;
  const YAML::Node from_cli = YAML::Load(stats.out);
  const YAML::Node from_study = YAML::LoadFile(out("stats.yaml"));
  for (const char* key :
       {"welch_p", "welch_t", "welch_df", "levene_mean_p", "levene_median_p", "student_p",
        "kruskal_h", "kruskal_p", "mannwhitney_p", "anova_f", "anova_p"})
    EXPECT_EQ(from_cli[key].as<std::string>(), from_study[key].as<std::string>()) << key;
  EXPECT_EQ(from_study["groups"]["tka"]["n"].as<int>(), 7);
  EXPECT_GT(from_study["groups"]["tka"]["mean"].as<double>(),
            from_study["groups"]["normal"]["mean"].as<double>());

  const std::string report = read_text_file(out("report.md"));
  EXPECT_NE(report.find("Outten 2005 TKA: 2.99 BW"), std::string::npos);
  EXPECT_NE(report.find("cohort_box.png"), std::string::npos);
  EXPECT_NE(report.find("cohort_tka_07_registration.csv"), std::string::npos);  // hashed input
}

TEST_F(StudyCli, CompareSpmWritesCurveMatrixFieldAndFigures) {
  const CommandResult r =
      run("study compare -o " + quoted_out() + " --frames 31 --threads 2 -q --spm --spm-nodes 41");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"curves_tf_axial_bw.csv", "spm.yaml", "spm_tf_axial_bw.png",
                        "spm_tf_axial_bw_permutation.png"})
    EXPECT_TRUE(fs::exists(out(f))) << f;
  const Table curves = read_csv(out("curves_tf_axial_bw.csv"));
  EXPECT_EQ(curves.rows(), 14u);
  EXPECT_EQ(curves.columns.size(), 2u + 41u);
  const YAML::Node spm = YAML::LoadFile(out("spm.yaml"));
  EXPECT_EQ(spm["test"].as<std::string>(), "two-sample t");
  EXPECT_EQ(spm["permutation"]["relabellings"].as<int>(), 3432);  // C(14, 7): exhaustive
  EXPECT_GT(spm["rft"]["threshold"].as<double>(), 2.0);
  EXPECT_NE(read_text_file(out("report.md")).find("SPM{t} clusters (RFT)"), std::string::npos);
}

TEST_F(StudyCli, SensitivityWritesSamplesPeaksFiguresAndReport) {
  const CommandResult r = run("study sensitivity -o " + quoted_out() +
                              " --samples 70 --frames 11 --threads 2 --seed 3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("70 samples of 60 inputs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("peak quadriceps_bw"), std::string::npos) << r.out;
  for (const char* f : {"samples.csv", "peaks.yaml", "sensitivity_bands.png",
                        "tornado_tf_axial_bw.png", "tornado_quadriceps_bw.png", "report.md"})
    EXPECT_TRUE(fs::exists(out(f))) << f;
  EXPECT_EQ(read_csv(out("samples.csv")).rows(), 70u);
  // Too few samples to rank 60 inputs: one line, exit 1.
  const std::string few_out = (dir_ / "few").string();
  const CommandResult few = run("study sensitivity -o '" + few_out + "' --samples 20");
  EXPECT_EQ(few.status, 1);
  EXPECT_NE(few.err.find("cannot rank 60 inputs"), std::string::npos) << few.err;
  EXPECT_EQ(lines(few.err), 1u) << few.err;
  EXPECT_FALSE(fs::exists(few_out));
}

TEST_F(StudyCli, CompareWithoutPlotsQuietAndAnotherMetric) {
  const CommandResult r =
      run("study compare -o " + quoted_out() + " --frames 11 --no-plots -q --metric quadriceps_bw");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(fs::exists(out("subjects.csv")));
  EXPECT_FALSE(fs::exists(out("cohort_box.png")));
  const Table subjects = read_csv(out("subjects.csv"));
  EXPECT_EQ(subjects.text(0, subjects.require_column("metric")), "quadriceps_bw");
  // No thesis reference for another metric.
  EXPECT_EQ(read_text_file(out("report.md")).find("Outten 2005 TKA"), std::string::npos);
}

TEST_F(StudyCli, RollbackWritesTable3_1AndFigures) {
  const CommandResult r = run("study rollback -o " + quoted_out() +
                              " --frames 31 --translations=+6,0,-6 --femur-shift=-2,+2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.err), 6u) << r.err;  // in vivo + 3 translations + 2 shifts
  const Table table = read_csv(out("rollback.csv"));
  ASSERT_EQ(table.rows(), 4u);
  const int translation = table.require_column("translation_mm");
  const int in_vivo = table.require_column("in_vivo");
  const int tf = table.require_column("max_tf_axial_bw");
  const int pct = table.require_column("tf_axial_change_pct");
  // Rows by decreasing translation, in vivo (-1.85 mm) between 0 and -6.
  EXPECT_EQ(table.number(0, translation), 6.0);
  EXPECT_EQ(table.number(2, in_vivo), 1.0);
  EXPECT_EQ(table.number(2, pct), 0.0);
  EXPECT_EQ(table.number(3, translation), -6.0);
  for (std::size_t row = 1; row < table.rows(); ++row)
    EXPECT_LT(table.number(row, tf), table.number(row - 1, tf));
  EXPECT_EQ(read_csv(out("femur_shift.csv")).rows(), 3u);
  for (const char* f :
       {"fig2_14_contact_patterns.png", "fig3_14_in_vivo_loads.png",
        "fig3_15_max_tf_vs_translation.png", "fig3_16_max_quadriceps_vs_translation.png",
        "rollback_load_curves.png", "femur_shift_max_loads.png", "report.md"})
    EXPECT_TRUE(fs::exists(out(f))) << f;
  const std::string report = read_text_file(out("report.md"));
  EXPECT_NE(report.find("Outten TF (BW)"), std::string::npos);
  EXPECT_NE(report.find("| +6.0 |"), std::string::npos) << report;
}

TEST_F(StudyCli, RollbackWithoutFemurShift) {
  const CommandResult r = run("study rollback -o " + quoted_out() +
                              " --frames 11 --translations=+2 --femur-shift=none -q --no-plots");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out("rollback.csv")));
  EXPECT_FALSE(fs::exists(out("femur_shift.csv")));
}

TEST_F(StudyCli, SampleWritesLoadsFiguresAndReport) {
  const CommandResult r = run("study sample -o " + quoted_out() + " --frames 21");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"loads.csv", "loads.sto", "summary.yaml", "fig3_4_tf_forces.png",
                        "fig3_4_tf_forces.svg", "fig3_10_cruciate_forces.png",
                        "fig3_12_collateral_forces.png", "fig4_extensor_ratios.png", "report.md"})
    EXPECT_TRUE(fs::exists(out(f))) << f;
  EXPECT_EQ(read_csv(out("loads.csv")).rows(), 21u);
  EXPECT_NE(read_text_file(out("report.md")).find("Outten 2005: 1.61 BW"), std::string::npos);
}

TEST_F(StudyCli, BadInputIsAOneLineErrorAndWritesNothing) {
  const std::string o = " -o " + quoted_out();
  expect_one_line_error("study compare '" + (dir_ / "missing.yaml").string() + "'" + o,
                        "missing.yaml");
  expect_one_line_error("study compare --frames 3 --metric nope" + o, "metric 'nope'");
  expect_one_line_error("study rollback --translations=+6,abc" + o, "--translations");
  expect_one_line_error("study rollback --femur-shift=1,,2" + o, "--femur-shift");
  expect_one_line_error("study sample '" + (dir_ / "nobody.yaml").string() + "'" + o,
                        "nobody.yaml");
  {
    std::ofstream(dir_ / "cohort.yaml") << "name: x\ngroups: {only: [a.yaml]}\n";
    expect_one_line_error("study compare '" + (dir_ / "cohort.yaml").string() + "'" + o,
                          "cohort.yaml");
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));  // no partial output folder
  // A subcommand is required.
  const CommandResult none = run("study");
  EXPECT_NE(none.status, 0);
}

}  // namespace
}  // namespace jointload
