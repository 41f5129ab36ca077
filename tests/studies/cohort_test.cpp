// studies/cohort_study.hpp: the cohort file, the metric per subject, and the bundled Outten 2005
// cohort (TKA mean maximum axial force clearly above normal, Welch p < 0.05; results identical for
// every thread count).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "common/output.hpp"
#include "studies/cohort_study.hpp"

namespace jointload::studies {
namespace {

namespace fs = std::filesystem;

class CohortFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           (std::string("jointload_cohort_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* s : {"a1", "a2", "b1", "b2"})
      std::ofstream(dir_ / (std::string(s) + ".yaml")) << "x";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& text) const {
    const fs::path p = dir_ / "cohort.yaml";
    std::ofstream(p) << text;
    return p.string();
  }
  std::string error_of(const std::string& text) const {
    try {
      read_cohort(write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(CohortFile, ReadsGroupsInOrderWithPathsRelativeToTheFile) {
  const Cohort c =
      read_cohort(write("name: mini\nmetric: quadriceps_bw\nflexion_range_deg: [10, 80]\n"
                        "groups:\n  zeta: [b1.yaml, b2.yaml]\n  alpha: [a1.yaml, a2.yaml]\n"));
  EXPECT_EQ(c.name, "mini");
  EXPECT_EQ(c.metric, "quadriceps_bw");
  EXPECT_EQ(c.flexion_min_deg, 10.0);
  EXPECT_EQ(c.flexion_max_deg, 80.0);
  ASSERT_EQ(c.groups.size(), 2u);
  EXPECT_EQ(c.groups[0].name, "zeta");  // file order, not alphabetical
  EXPECT_EQ(c.groups[1].subject_files[1], (dir_ / "a2.yaml").string());
}

TEST_F(CohortFile, DefaultsForMetricAndRange) {
  const Cohort c =
      read_cohort(write("name: m\ngroups: {a: [a1.yaml, a2.yaml], b: [b1.yaml, b2.yaml]}\n"));
  EXPECT_EQ(c.metric, "tf_axial_bw");
  EXPECT_TRUE(std::isinf(c.flexion_min_deg) && c.flexion_min_deg < 0);
  EXPECT_TRUE(std::isinf(c.flexion_max_deg) && c.flexion_max_deg > 0);
}

TEST_F(CohortFile, ErrorsNameTheFileLineAndField) {
  EXPECT_NE(error_of("name: m\n").find("'groups': missing"), std::string::npos);
  EXPECT_NE(
      error_of("groups: {a: [a1.yaml, a2.yaml], b: [b1.yaml, b2.yaml]}\n").find("'name': missing"),
      std::string::npos);
  EXPECT_NE(error_of("name: m\ngroups: {a: [a1.yaml, a2.yaml]}\n").find("at least 2 groups"),
            std::string::npos);
  const std::string missing =
      error_of("name: m\ngroups:\n  a: [a1.yaml, a2.yaml]\n  b:\n    - b1.yaml\n    - nope.yaml\n");
  EXPECT_NE(missing.find("cohort.yaml:6: 'groups.b[1]': subject file"), std::string::npos)
      << missing;
  EXPECT_NE(missing.find("does not exist"), std::string::npos) << missing;
  EXPECT_NE(error_of("name: m\ngroups: {a: [a1.yaml, a2.yaml], b: [b1.yaml, a1.yaml]}\n")
                .find("listed twice"),
            std::string::npos);
  EXPECT_NE(error_of("name: m\ngroups: {a: [a1.yaml], b: [b1.yaml, b2.yaml]}\n")
                .find("at least 2 subjects"),
            std::string::npos);
  EXPECT_NE(error_of("name: m\nflexion_range_deg: [90, 0]\ngroups: {a: [a1.yaml, a2.yaml], b: "
                     "[b1.yaml, b2.yaml]}\n")
                .find("'flexion_range_deg'"),
            std::string::npos);
  EXPECT_NE(error_of("name: m\ngroups: [a1.yaml]\n").find("expected a mapping"), std::string::npos);
  // A name longer than the file system allows (found by fuzz_cohort) is a missing file, not a
  // crash.
  const std::string long_name(300, 'x');
  EXPECT_NE(error_of("name: m\ngroups: {a: [a1.yaml, " + long_name + "], b: [b1.yaml, b2.yaml]}\n")
                .find("does not exist"),
            std::string::npos);
  EXPECT_NE(error_of("name: [m\n").find("not valid YAML"), std::string::npos);
}

// Issue 16: a misspelt key is an error naming it and the closest valid key, and a key given twice
// is an error naming both lines.
TEST_F(CohortFile, UnknownAndDuplicateKeysAreErrors) {
  const std::string misspelt = error_of(
      "name: m\nmetrik: quadriceps_bw\ngroups: {a: [a1.yaml, a2.yaml], b: [b1.yaml, "
      "b2.yaml]}\n");
  EXPECT_NE(misspelt.find("cohort.yaml:2: 'metrik': unknown key"), std::string::npos) << misspelt;
  EXPECT_NE(misspelt.find("'metric'"), std::string::npos) << misspelt;
  const std::string twice =
      error_of("name: m\nname: n\ngroups: {a: [a1.yaml, a2.yaml], b: [b1.yaml, b2.yaml]}\n");
  EXPECT_NE(twice.find("'name'"), std::string::npos) << twice;
  EXPECT_NE(twice.find("dupl"), std::string::npos) << twice;
}

NumericTable small_loads() {
  NumericTable t;
  t.columns = {"t", "flexion_deg", "tf_axial_bw"};
  t.add_row({0.0, 0.0, 5.0});
  t.add_row({0.25, 30.0, 1.0});
  t.add_row({0.5, 60.0, 2.5});
  t.add_row({0.75, 90.0, 2.0});
  t.add_row({1.0, 120.0, 9.0});
  return t;
}

TEST(MetricPeak, MaximumInsideTheFlexionRangeOnly) {
  const MetricPeak p = max_over_flexion_range(small_loads(), "tf_axial_bw", 10.0, 90.0);
  EXPECT_EQ(p.value, 2.5);
  EXPECT_EQ(p.flexion_deg, 60.0);
  EXPECT_EQ(p.t, 0.5);
  const double inf = INFINITY;
  EXPECT_EQ(max_over_flexion_range(small_loads(), "tf_axial_bw", -inf, inf).value, 9.0);
  // Inclusive bounds.
  EXPECT_EQ(max_over_flexion_range(small_loads(), "tf_axial_bw", 0.0, 0.0).value, 5.0);
}

TEST(MetricPeak, UnknownMetricAndEmptyRangeAreInputErrors) {
  try {
    max_over_flexion_range(small_loads(), "tf_nope", 0, 90);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("metric 'tf_nope'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("tf_axial_bw"), std::string::npos);  // lists columns
  }
  EXPECT_THROW(max_over_flexion_range(small_loads(), "tf_axial_bw", 130, 140), InputError);
}

TEST(MetricLabel, KnownAndSuffixUnits) {
  EXPECT_EQ(metric_label("tf_axial_bw"), "Axial tibiofemoral force (BW)");
  EXPECT_EQ(metric_label("hip_torque_internal_bwm"), "hip_torque_internal_bwm (BW m)");
  EXPECT_EQ(metric_label("LCL_N"), "LCL_N (N)");
  EXPECT_EQ(metric_unit("tf_axial_bw"), "BW");
  EXPECT_EQ(metric_unit("tf_torque_valgus_bwm"), "BW m");
  EXPECT_EQ(metric_unit("ACL_posterolateral_strain"), "-");
  EXPECT_EQ(metric_unit("pl_to_quadriceps"), "");
}

TEST(BundledCohort, FileMatchesTheThesisDesign) {
  const Cohort c = read_cohort(default_cohort_path());
  ASSERT_EQ(c.groups.size(), 2u);
  EXPECT_EQ(c.groups[0].name, "normal");
  EXPECT_EQ(c.groups[1].name, "tka");
  EXPECT_EQ(c.groups[0].subject_files.size(), 7u);
  EXPECT_EQ(c.groups[1].subject_files.size(), 7u);
  EXPECT_EQ(c.metric, "tf_axial_bw");
  EXPECT_EQ(c.flexion_min_deg, 0.0);
  EXPECT_EQ(c.flexion_max_deg, 90.0);
}

class BundledCohortStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const Cohort cohort = read_cohort(default_cohort_path());
    CohortOptions one, several;
    one.threads = 1;
    several.threads = 3;
    serial_ = new CohortResult(run_cohort_study(cohort, one));
    parallel_ = new CohortResult(run_cohort_study(cohort, several));
  }
  static void TearDownTestSuite() {
    delete serial_;
    delete parallel_;
  }
  static CohortResult* serial_;
  static CohortResult* parallel_;
};
CohortResult* BundledCohortStudy::serial_ = nullptr;
CohortResult* BundledCohortStudy::parallel_ = nullptr;

TEST_F(BundledCohortStudy, TkaMeanMaximumAxialForceClearlyAboveNormal) {
  const stats::GroupComparison& g = serial_->comparison;
  ASSERT_EQ(g.names, (std::vector<std::string>{"normal", "tka"}));
  ASSERT_TRUE(g.two_groups.has_value());
  const double normal = g.groups[0].mean, tka = g.groups[1].mean;
  EXPECT_GT(normal, 0.0);
  EXPECT_GT(tka, normal);
  // Welch's test (the thesis's choice after Levene) at alpha = 0.05: the 95 % interval of
  // normal - tka lies entirely below zero.
  EXPECT_LT(g.two_groups->welch.p, 0.05);
  EXPECT_LT(g.two_groups->welch.ci_high, 0.0);
  // Every TKA subject's own metric is a maximum of its curve within 0-90 deg.
  for (const CohortSubjectResult& s : serial_->subjects) {
    EXPECT_GE(s.peak.flexion_deg, 0.0);
    EXPECT_LE(s.peak.flexion_deg, 90.0 + 1e-9);
    for (const double v : s.metric_values) EXPECT_LE(v, s.peak.value);
    EXPECT_EQ(s.group, s.name.find("tka") != std::string::npos ? "tka" : "normal") << s.name;
  }
}

TEST_F(BundledCohortStudy, ResultsDoNotDependOnTheThreadCount) {
  EXPECT_EQ(serial_->threads, 1u);
  EXPECT_EQ(parallel_->threads, 3u);
  ASSERT_EQ(serial_->subjects.size(), parallel_->subjects.size());
  for (std::size_t i = 0; i < serial_->subjects.size(); ++i) {
    const CohortSubjectResult& a = serial_->subjects[i];
    const CohortSubjectResult& b = parallel_->subjects[i];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.peak.value, b.peak.value) << a.name;  // bit for bit
    EXPECT_EQ(a.metric_values, b.metric_values) << a.name;
  }
  EXPECT_EQ(serial_->comparison.two_groups->welch.p, parallel_->comparison.two_groups->welch.p);
}

TEST(CohortStudy, UnknownMetricNamesTheSubject) {
  const Cohort cohort = read_cohort(default_cohort_path());
  CohortOptions options;
  options.metric = "no_such_column";
  options.frames = 3;
  try {
    run_cohort_study(cohort, options);
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cohort_normal_01.yaml"), std::string::npos) << what;  // lowest index
    EXPECT_NE(what.find("metric 'no_such_column'"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace jointload::studies
