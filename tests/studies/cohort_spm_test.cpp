#include "studies/cohort_spm.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/table.hpp"

namespace jointload::studies {
namespace {

namespace fs = std::filesystem;

// A subject's metric curve on its own flexion frames: a smooth bump (group effect `shift` over
// 30-60 deg) plus a subject offset and a subject-specific wiggle (index 0-5 in its group), all
// exactly known.
CohortSubjectResult subject(const std::string& name, const std::string& group, double shift,
                            int index, double last_flexion, int frames) {
  CohortSubjectResult s;
  s.name = name;
  s.group = group;
  s.file = name + ".yaml";
  for (int f = 0; f < frames; ++f) {
    const double x = last_flexion * f / (frames - 1);
    s.flexion_deg.push_back(x);
    const double bump = std::exp(-std::pow((x - 45.0) / 12.0, 2));
    // Subject offsets and wiggles have zero mean over the six phases of a group, so without a
    // shift the group means are equal.
    const double phase = 2.0 * M_PI * index / 6.0;
    s.metric_values.push_back(1.0 + 0.01 * x + shift * bump + 0.05 * std::sin(phase + 1.0) +
                              0.04 * std::sin(x / 9.0 + phase));
  }
  return s;
}

CohortResult synthetic_cohort(double shift) {
  CohortResult r;
  r.metric = "tf_axial_bw";
  r.cohort.groups = {{"normal", {}}, {"tka", {}}};
  for (int i = 0; i < 6; ++i)
    r.subjects.push_back(subject("n" + std::to_string(i), "normal", 0.0, i, 90.0 + i, 60 + 7 * i));
  for (int i = 0; i < 6; ++i)
    r.subjects.push_back(
        subject("t" + std::to_string(i), "tka", shift, (i + 2) % 6, 92.0 - i, 80 + 3 * i));
  return r;
}

TEST(CohortSpm, ResamplesOntoTheCommonFlexionRange) {
  const CohortResult r = synthetic_cohort(0.0);
  CohortSpmOptions options;
  options.nodes = 31;
  options.permutations = 200;
  const CohortSpm spm = run_cohort_spm(r, options);
  // Range every subject covers: 0 to min(last) = 87 deg (tka 5 ends at 87).
  ASSERT_EQ(spm.curves.x.size(), 31u);
  EXPECT_DOUBLE_EQ(spm.curves.x.front(), 0.0);
  EXPECT_DOUBLE_EQ(spm.curves.x.back(), 87.0);
  ASSERT_EQ(spm.curves.values.rows(), 12);
  ASSERT_EQ(spm.groups.size(), 2u);
  EXPECT_EQ(spm.groups[0].rows(), 6);
  // Linear interpolation between a subject's own frames.
  const CohortSubjectResult& s = r.subjects[3];
  const double xq = spm.curves.x[7];
  std::size_t i = 1;
  while (s.flexion_deg[i] < xq) ++i;
  const double w = (xq - s.flexion_deg[i - 1]) / (s.flexion_deg[i] - s.flexion_deg[i - 1]);
  EXPECT_NEAR(spm.curves.values(3, 7), (1 - w) * s.metric_values[i - 1] + w * s.metric_values[i],
              1e-14);
  // The field is the two-sample t of the resampled groups.
  const stats::SpmField direct = stats::spm_ttest2(spm.groups[0], spm.groups[1]);
  EXPECT_NEAR((direct.z - spm.rft.field.z).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_EQ(spm.rft.field.df_error, 10.0);
}

TEST(CohortSpm, FindsTheGroupEffectWhereItIsAndAgreesWithPermutation) {
  CohortSpmOptions options;
  options.nodes = 91;
  options.permutations = 2000;
  const CohortSpm spm = run_cohort_spm(synthetic_cohort(-0.5), options);
  // normal minus tka: + where tka dips (the bump at 45 deg, half width ~ 12 deg); every cluster
  // lies on the bump and one holds its centre.
  ASSERT_FALSE(spm.rft.clusters.empty());
  bool centre = false;
  for (const stats::SpmCluster& c : spm.rft.clusters) {
    const ClusterSpan span = cluster_span(spm.curves.x, c);
    std::cout << "cluster " << span.start_deg << " to " << span.end_deg << " p " << c.p << '\n';
    EXPECT_EQ(c.sign, 1);
    EXPECT_GT(span.start_deg, 15.0);
    EXPECT_LT(span.end_deg, 75.0);
    if (span.start_deg < 45.0 && span.end_deg > 45.0) {
      centre = true;
      EXPECT_LT(c.p, 0.05);
    }
  }
  EXPECT_TRUE(centre);
  ASSERT_FALSE(spm.permutation.clusters.empty());
  EXPECT_LT(spm.permutation.clusters[0].p, 0.05);
  // Without an effect: no cluster.
  const CohortSpm null = run_cohort_spm(synthetic_cohort(0.0), options);
  EXPECT_TRUE(null.rft.clusters.empty());
}

TEST(CohortSpm, PermutationDoesNotDependOnThreads) {
  CohortSpmOptions options;
  options.nodes = 41;
  options.permutations = 500;  // 924 labellings: random mode
  options.threads = 1;
  const CohortSpm one = run_cohort_spm(synthetic_cohort(-0.3), options);
  options.threads = 2;
  const CohortSpm two = run_cohort_spm(synthetic_cohort(-0.3), options);
  EXPECT_FALSE(one.permutation.exhaustive);
  EXPECT_EQ(one.permutation.max_statistic, two.permutation.max_statistic);
  EXPECT_EQ(one.permutation.threshold, two.permutation.threshold);
}

TEST(CohortSpm, WritesTheCurveMatrixAndTheResult) {
  CohortSpmOptions options;
  options.nodes = 11;
  options.permutations = 300;
  const CohortSpm spm = run_cohort_spm(synthetic_cohort(-0.5), options);
  const fs::path dir = fs::temp_directory_path() / ("jointload_spm_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  report::RunReport report("test");
  write_cohort_spm_outputs(spm, "tf_axial_bw", dir, false, {}, report);
  const Table curves = read_csv((dir / "curves_tf_axial_bw.csv").string());
  ASSERT_EQ(curves.columns.size(), 13u);  // subject, group, 11 nodes
  EXPECT_EQ(curves.columns[2], "node_0");
  ASSERT_EQ(curves.rows(), 12u);
  EXPECT_EQ(curves.number(4, 7), spm.curves.values(4, 5));
  std::ifstream in(dir / "spm.yaml");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("threshold: " + format_number(spm.rft.threshold)), std::string::npos)
      << text.str();
  EXPECT_NE(text.str().find("permutation:"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CohortSpm, NonIncreasingFlexionIsAnInputError) {
  CohortResult r = synthetic_cohort(0.0);
  r.subjects[2].flexion_deg[5] = r.subjects[2].flexion_deg[4];
  try {
    run_cohort_spm(r, {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("n2.yaml: flexion does not increase at frame 5"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace jointload::studies
