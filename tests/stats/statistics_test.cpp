// Validation of the statistics module against published worked examples (source cited at each
// test) and hand derivations. Tolerances are half a unit of the last published digit unless the
// reference is exact.
#include "stats/statistics.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include "common/error.hpp"
#include "common/table.hpp"
#include "stats/descriptive.hpp"
#include "stats/group_comparison.hpp"

namespace jointload::stats {
namespace {

// R documentation, datasets::sleep (Cushny & Peebles 1905 as given by Student 1908): extra hours
// of sleep with drug 1 and drug 2.
const std::vector<double> kSleepDrug1 = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
const std::vector<double> kSleepDrug2 = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

// SciPy documentation, scipy.stats.levene / bartlett / fligner example (three samples).
const Groups kScipyLeveneGroups = {{8.88, 9.12, 9.04, 8.98, 9.00, 9.08, 9.01, 8.85, 9.06, 8.99},
                                   {8.88, 8.95, 9.29, 9.44, 9.15, 9.58, 8.36, 9.18, 8.67, 9.05},
                                   {8.95, 9.12, 8.95, 8.85, 9.03, 8.84, 9.07, 8.98, 8.86, 8.98}};

// ---------------------------------------------------------------- descriptive statistics

TEST(Descriptive, Type7QuartilesMatchR) {
  // R documentation, quantile(): quantile(x <- 1:10) (type 7) gives 1, 3.25, 5.5, 7.75, 10.
  std::vector<double> x(10);
  std::iota(x.begin(), x.end(), 1.0);
  std::reverse(x.begin(), x.end());  // describe() must not rely on sorted input
  const Descriptive d = describe(x);
  EXPECT_EQ(d.n, 10u);
  EXPECT_DOUBLE_EQ(d.min, 1.0);
  EXPECT_DOUBLE_EQ(d.q1, 3.25);
  EXPECT_DOUBLE_EQ(d.median, 5.5);
  EXPECT_DOUBLE_EQ(d.q3, 7.75);
  EXPECT_DOUBLE_EQ(d.max, 10.0);
  EXPECT_DOUBLE_EQ(d.mean, 5.5);
  // sum of squared deviations of 1..10 is 82.5, so sd = sqrt(82.5 / 9) (n - 1 divisor).
  EXPECT_NEAR(d.sd, std::sqrt(82.5 / 9.0), 1e-14);
}

TEST(Descriptive, SampleSdAndOddMedian) {
  // Hand derivation: {2,4,4,4,5,5,7,9} has mean 5 and squared deviations summing to 32.
  const Descriptive d = describe({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(d.mean, 5.0);
  EXPECT_NEAR(d.sd, std::sqrt(32.0 / 7.0), 1e-14);
  EXPECT_DOUBLE_EQ(median_of({3, 1, 2}), 2.0);
  EXPECT_DOUBLE_EQ(quantile_of_sorted({1, 2, 3, 4, 5}, 0.9), 4.6);  // h = 3.6
  EXPECT_DOUBLE_EQ(quantile_of_sorted({7}, 0.25), 7.0);
}

TEST(Descriptive, SingleValueHasNoSdAndEmptyInputThrows) {
  const Descriptive d = describe({4.2});
  EXPECT_TRUE(std::isnan(d.sd));
  EXPECT_DOUBLE_EQ(d.median, 4.2);
  EXPECT_THROW(describe({}), InputError);
  EXPECT_THROW(describe({1.0, std::nan("")}), InputError);
  EXPECT_THROW(quantile_of_sorted({1, 2}, 1.5), InputError);
}

// ---------------------------------------------------------------- t-tests

TEST(TTest, WelchMatchesRSleepExample) {
  // R documentation, t.test(): t.test(extra ~ group, data = sleep) prints
  // t = -1.8608, df = 17.776, p-value = 0.07939, 95 percent CI -3.3654832 0.2054832,
  // means 0.75 and 2.33.
  const TTest w = welch_t_test(kSleepDrug1, kSleepDrug2);
  EXPECT_NEAR(w.mean_difference, 0.75 - 2.33, 1e-12);
  EXPECT_NEAR(w.t, -1.8608, 5e-5);
  EXPECT_NEAR(w.df, 17.776, 5e-4);
  EXPECT_NEAR(w.p, 0.07939, 5e-6);
  EXPECT_NEAR(w.ci_low, -3.3654832, 5e-8);
  EXPECT_NEAR(w.ci_high, 0.2054832, 5e-8);
}

TEST(TTest, StudentMatchesRSleepExample) {
  // Same data with var.equal = TRUE: t = -1.8608, df = 18, p-value = 0.07919,
  // 95 percent CI -3.363874 0.203874.
  const TTest s = student_t_test(kSleepDrug1, kSleepDrug2);
  EXPECT_NEAR(s.t, -1.8608, 5e-5);
  EXPECT_DOUBLE_EQ(s.df, 18.0);
  EXPECT_NEAR(s.p, 0.07919, 5e-6);
  EXPECT_NEAR(s.ci_low, -3.363874, 5e-7);
  EXPECT_NEAR(s.ci_high, 0.203874, 5e-7);
}

TEST(TTest, WelchMatchesWikipediaExample) {
  // Wikipedia, "Welch's t-test", Examples, first pair of samples (equal sizes, similar spread):
  // Student t = -2.46, df = 28, p = 0.021; Welch t = -2.46, df = 25.0, p = 0.021.
  const std::vector<double> a1 = {27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1,
                                  21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
  const std::vector<double> a2 = {27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0,
                                  24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
  const TTest w = welch_t_test(a1, a2);
  EXPECT_NEAR(w.t, -2.46, 5e-3);
  EXPECT_NEAR(w.df, 25.0, 5e-2);
  EXPECT_NEAR(w.p, 0.021, 5e-4);
  const TTest s = student_t_test(a1, a2);
  EXPECT_NEAR(s.t, -2.46, 5e-3);
  EXPECT_NEAR(s.p, 0.021, 5e-4);
}

TEST(TTest, ThesisWelchFromSummaryStatistics) {
  // Outten 2005, 3.2: max axial TF force normal 1.35 BW (sd 0.236, n 7) vs TKA 2.99 BW
  // (sd 0.889, n 7); Welch (unequal variances) p = 0.0023.
  const TTest w =
      welch_t_test(SummaryStatistics{1.35, 0.236, 7}, SummaryStatistics{2.99, 0.889, 7});
  EXPECT_NEAR(w.p, 0.0023, 5e-5);
  EXPECT_LT(w.t, 0.0);   // first minus second
  EXPECT_GT(w.df, 6.0);  // between min(n) - 1 and n1 + n2 - 2
  EXPECT_LT(w.df, 12.0);
  EXPECT_LT(w.ci_high, 0.0);  // a significant difference excludes 0
}

TEST(TTest, SummaryAndDataPathsAgree) {
  const Descriptive d1 = describe(kSleepDrug1);
  const Descriptive d2 = describe(kSleepDrug2);
  for (const bool pooled : {true, false}) {
    const TTest from_data =
        pooled ? student_t_test(kSleepDrug1, kSleepDrug2) : welch_t_test(kSleepDrug1, kSleepDrug2);
    const TTest from_summary = pooled ? student_t_test(d1.summary(), d2.summary())
                                      : welch_t_test(d1.summary(), d2.summary());
    EXPECT_DOUBLE_EQ(from_data.t, from_summary.t);
    EXPECT_DOUBLE_EQ(from_data.df, from_summary.df);
    EXPECT_DOUBLE_EQ(from_data.p, from_summary.p);
    EXPECT_DOUBLE_EQ(from_data.ci_low, from_summary.ci_low);
  }
}

TEST(TTest, ClosedFormTwoDegreesOfFreedom) {
  // With df = 2 the t distribution has the closed form two-sided p = 1 - |t| / sqrt(2 + t^2), and
  // the 95 % critical value is sqrt(2 / (1 - 0.95^2) - 2) = 4.302652729749...
  // Groups {0, 1} and {2, 4}: pooled variance (0.5 + 2) / 2 = 1.25, SE = sqrt(1.25).
  const TTest s = student_t_test(std::vector<double>{0, 1}, std::vector<double>{2, 4});
  const double t = -2.5 / std::sqrt(1.25);
  EXPECT_NEAR(s.t, t, 1e-14);
  EXPECT_NEAR(s.p, 1.0 - std::abs(t) / std::sqrt(2.0 + t * t), 1e-13);
  const double critical = std::sqrt(2.0 / (1.0 - 0.95 * 0.95) - 2.0);
  EXPECT_NEAR(s.ci_high, -2.5 + critical * std::sqrt(1.25), 1e-12);
  // A 99 % interval is wider than the 95 % one.
  const TTest wide = student_t_test(std::vector<double>{0, 1}, std::vector<double>{2, 4}, 0.99);
  EXPECT_GT(wide.ci_high - wide.ci_low, s.ci_high - s.ci_low);
}

TEST(TTest, DegenerateAndInvalidInput) {
  const TTest zero_spread = welch_t_test(std::vector<double>{1, 1}, std::vector<double>{2, 2});
  EXPECT_TRUE(std::isinf(zero_spread.t));
  EXPECT_EQ(zero_spread.p, 0.0);
  const TTest identical = student_t_test(std::vector<double>{3, 3}, std::vector<double>{3, 3});
  EXPECT_TRUE(std::isnan(identical.t));
  EXPECT_TRUE(std::isnan(identical.p));
  EXPECT_THROW(welch_t_test(std::vector<double>{1}, std::vector<double>{2, 3}), InputError);
  EXPECT_THROW(welch_t_test(SummaryStatistics{1, -0.1, 5}, SummaryStatistics{1, 1, 5}), InputError);
  EXPECT_THROW(student_t_test(SummaryStatistics{1, 1, 5}, SummaryStatistics{1, 1, 5}, 1.0),
               InputError);
}

// ---------------------------------------------------------------- ANOVA and Levene

TEST(Anova, WikipediaExample) {
  // Wikipedia, "One-way analysis of variance", example with three groups of six: the
  // published F = 9.3 and p ~ 0.002 come from SS_between = 84 and SS_within = 68, i.e.
  // F = (84/2) / (68/15). For df_between = 2 the upper tail is (1 + 2F/df_within)^(-df_within/2).
  const FTest r = one_way_anova({{6, 8, 4, 5, 3, 4}, {8, 12, 9, 11, 6, 8}, {13, 9, 11, 8, 7, 12}});
  EXPECT_DOUBLE_EQ(r.df_between, 2.0);
  EXPECT_DOUBLE_EQ(r.df_within, 15.0);
  EXPECT_NEAR(r.f, 42.0 / (68.0 / 15.0), 1e-12);
  EXPECT_NEAR(r.f, 9.3, 5e-2);
  EXPECT_NEAR(r.p, std::pow(1.0 + 2.0 * r.f / 15.0, -7.5), 1e-14);
  EXPECT_NEAR(r.p, 0.002, 5e-4);
}

TEST(Anova, TwoGroupAnovaIsStudentTSquared) {
  const FTest f = one_way_anova({kSleepDrug1, kSleepDrug2});
  const TTest t = student_t_test(kSleepDrug1, kSleepDrug2);
  EXPECT_NEAR(f.f, t.t * t.t, 1e-12);
  EXPECT_NEAR(f.p, t.p, 1e-12);
}

TEST(Levene, MeanCentredMatchesStatsampleExample) {
  // Ruby statsample documentation, Statsample::Test::Levene (citing the NIST/SEMATECH
  // e-Handbook 1.3.5.10): a = [1..8, 100, 10], b = [30, 40, ..., 120] gives
  // F = 0.778121319848449, p = 0.389344552595791.
  const FTest r =
      levene_test({{1, 2, 3, 4, 5, 6, 7, 8, 100, 10}, {30, 40, 50, 60, 70, 80, 90, 100, 110, 120}},
                  LeveneCenter::kMean);
  EXPECT_NEAR(r.f, 0.778121319848449, 1e-12);
  EXPECT_NEAR(r.p, 0.389344552595791, 1e-12);
  EXPECT_DOUBLE_EQ(r.df_between, 1.0);
  EXPECT_DOUBLE_EQ(r.df_within, 18.0);
}

TEST(Levene, MedianCentredMatchesScipyExample) {
  // SciPy documentation, scipy.stats.levene (default center='median', i.e. Brown-Forsythe):
  // p = 0.002431505967249681. With df_between = 2 the F tail has the closed form used above.
  const FTest r = levene_test(kScipyLeveneGroups, LeveneCenter::kMedian);
  EXPECT_NEAR(r.p, 0.002431505967249681, 1e-14);
  EXPECT_NEAR(r.p, std::pow(1.0 + 2.0 * r.f / 27.0, -13.5), 1e-14);
}

TEST(Levene, IsAnovaOfAbsoluteDeviationsFromTheChosenCentre) {
  // Cross-check: the definition, formed here independently, on groups of odd and even size.
  const Groups groups = {{1.0, 4.0, 2.5, 9.0, 3.0}, {2.0, 2.5, 8.0, 1.0}, {5.0, 5.5, 7.0}};
  for (const LeveneCenter center : {LeveneCenter::kMean, LeveneCenter::kMedian}) {
    Groups deviations;
    for (const auto& g : groups) {
      const Descriptive d = describe(g);
      const double c = center == LeveneCenter::kMean ? d.mean : d.median;
      std::vector<double> z;
      for (double v : g) z.push_back(std::abs(v - c));
      deviations.push_back(z);
    }
    const FTest expected = one_way_anova(deviations);
    const FTest actual = levene_test(groups, center);
    EXPECT_DOUBLE_EQ(actual.f, expected.f);
    EXPECT_DOUBLE_EQ(actual.p, expected.p);
  }
  EXPECT_NE(levene_test(groups, LeveneCenter::kMean).f,
            levene_test(groups, LeveneCenter::kMedian).f);
}

TEST(Levene, InvalidAndDegenerateInput) {
  EXPECT_THROW(levene_test({{1, 2, 3}}, LeveneCenter::kMean), InputError);
  EXPECT_THROW(levene_test({{1, 2, 3}, {4}}, LeveneCenter::kMedian), InputError);
  EXPECT_THROW(one_way_anova({{1}, {2}}), InputError);  // N == k: no within-group df
  EXPECT_TRUE(std::isnan(levene_test({{1, 1}, {2, 2}}, LeveneCenter::kMean).p));
  const FTest no_within = one_way_anova({{1, 1}, {2, 2}});
  EXPECT_TRUE(std::isinf(no_within.f));
  EXPECT_EQ(no_within.p, 0.0);
}

// ---------------------------------------------------------------- Kruskal-Wallis

TEST(KruskalWallis, ScipyExampleWithTies) {
  // SciPy documentation, scipy.stats.kruskal: x = [1, 1, 1], y = [2, 2, 2], z = [2, 2] gives
  // statistic 7.0, p = 0.0301973834223185. By hand: rank sums 6, 18, 12 of N = 8 give H = 5
  // before correction; ties (3 and 5) give C = 1 - (24 + 120)/504 = 5/7, so H = 7 and, with
  // 2 df, p = exp(-H/2).
  const KruskalWallis r = kruskal_wallis({{1, 1, 1}, {2, 2, 2}, {2, 2}});
  EXPECT_NEAR(r.h, 7.0, 1e-12);
  EXPECT_NEAR(r.tie_correction, 5.0 / 7.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.df, 2.0);
  EXPECT_NEAR(r.p, 0.0301973834223185, 1e-15);
  EXPECT_NEAR(r.p, std::exp(-3.5), 1e-15);
}

TEST(KruskalWallis, HollanderWolfeExampleFromR) {
  // R documentation, kruskal.test(), Hollander & Wolfe (1973, p. 116) mucociliary efficiency:
  // Kruskal-Wallis chi-squared = 0.77143, df = 2, p-value = 0.68.
  const KruskalWallis r =
      kruskal_wallis({{2.9, 3.0, 2.5, 2.6, 3.2}, {3.8, 2.7, 4.0, 2.4}, {2.8, 3.4, 3.7, 2.2, 2.0}});
  EXPECT_NEAR(r.h, 0.77143, 5e-6);
  EXPECT_DOUBLE_EQ(r.tie_correction, 1.0);
  EXPECT_NEAR(r.p, 0.68, 5e-3);
}

TEST(KruskalWallis, OrderOfGroupsDoesNotMatterAndAllTiedIsUndefined) {
  const KruskalWallis a = kruskal_wallis({{1, 2, 2}, {3, 5, 2, 8}, {4, 4}});
  const KruskalWallis b = kruskal_wallis({{4, 4}, {1, 2, 2}, {3, 5, 2, 8}});
  EXPECT_NEAR(a.h, b.h, 1e-12);
  EXPECT_TRUE(std::isnan(kruskal_wallis({{2, 2}, {2, 2}}).p));
  EXPECT_THROW(kruskal_wallis({{1, 2}}), InputError);
  EXPECT_THROW(kruskal_wallis({{1, 2}, {}}), InputError);
}

// ---------------------------------------------------------------- Mann-Whitney U

TEST(MannWhitney, ScipyExampleExactAndAsymptotic) {
  // SciPy documentation, scipy.stats.mannwhitneyu (ages of male and female staff):
  // males [19, 22, 16, 29, 24], females [20, 11, 17, 12]: U = 17, exact p = 0.1111111111111111,
  // method='asymptotic' p = 0.11134688653314041.
  const MannWhitney r = mann_whitney_u({19, 22, 16, 29, 24}, {20, 11, 17, 12});
  EXPECT_DOUBLE_EQ(r.u, 17.0);
  EXPECT_TRUE(r.exact);
  EXPECT_NEAR(r.p_exact, 0.1111111111111111, 1e-15);
  EXPECT_NEAR(r.p_normal, 0.11134688653314041, 1e-14);
  EXPECT_DOUBLE_EQ(r.p, r.p_exact);
}

TEST(MannWhitney, RExampleExact) {
  // R documentation, wilcox.test(), two-sample example: W = 35 with the one-sided
  // (alternative = "greater") exact p-value = 0.1272, so the two-sided p is 0.2544.
  const std::vector<double> x = {0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
  const std::vector<double> y = {1.15, 0.88, 0.90, 0.74, 1.21};
  const MannWhitney r = mann_whitney_u(x, y);
  EXPECT_DOUBLE_EQ(r.u, 35.0);
  EXPECT_NEAR(r.p, 2 * 0.1272, 1e-4);
  // Swapping the groups mirrors U and keeps p.
  const MannWhitney swapped = mann_whitney_u(y, x);
  EXPECT_DOUBLE_EQ(swapped.u, 50.0 - 35.0);
  EXPECT_NEAR(swapped.p, r.p, 1e-15);
  EXPECT_NEAR(swapped.z, -r.z, 1e-15);
}

TEST(MannWhitney, ExactDistributionMatchesEnumeration) {
  // Cross-check: count U over every way of choosing which pooled ranks belong to the first group.
  for (std::size_t n1 = 1; n1 <= 6; ++n1) {
    for (std::size_t n2 = 1; n2 <= 6; ++n2) {
      const std::size_t n = n1 + n2;
      std::vector<double> counts(n1 * n2 + 1, 0.0);
      double total = 0;
      for (unsigned mask = 0; mask < (1u << n); ++mask) {
        std::size_t members = 0;
        for (std::size_t rank = 0; rank < n; ++rank) members += (mask >> rank) & 1u;
        if (members != n1) continue;
        std::size_t u = 0;  // pairs (first, second) with first above second
        std::size_t seconds_below = 0;
        for (std::size_t rank = 0; rank < n; ++rank) {
          if (mask & (1u << rank)) {
            u += seconds_below;
          } else {
            ++seconds_below;
          }
        }
        counts[u] += 1;
        total += 1;
      }
      for (std::size_t u = 0; u <= n1 * n2; ++u) {
        double lower = 0, upper = 0;
        for (std::size_t v = 0; v <= n1 * n2; ++v) {
          if (v <= u) lower += counts[v];
          if (v >= u) upper += counts[v];
        }
        const double expected = std::min(1.0, 2.0 * std::min(lower, upper) / total);
        ASSERT_NEAR(mann_whitney_exact_p(static_cast<double>(u), n1, n2), expected, 1e-13)
            << "n1=" << n1 << " n2=" << n2 << " u=" << u;
      }
    }
  }
}

TEST(MannWhitney, TiesUseCorrectedNormalApproximation) {
  // Hand derivation: first {1, 2, 2}, second {2, 3, 4}. Midranks 1; 3, 3, 3 (the three 2s);
  // 5; 6. R_1 = 7, U = 7 - 6 = 1, n1 n2 / 2 = 4.5. Tie term 3^3 - 3 = 24, so
  // sigma^2 = 9/12 (7 - 24/30) = 4.65 and z = (1 - 4.5 + 0.5) / sqrt(4.65).
  const MannWhitney r = mann_whitney_u({1, 2, 2}, {2, 3, 4});
  EXPECT_DOUBLE_EQ(r.u, 1.0);
  EXPECT_FALSE(r.exact);
  EXPECT_TRUE(std::isnan(r.p_exact));
  const double z = -3.0 / std::sqrt(4.65);
  EXPECT_NEAR(r.z, z, 1e-14);
  EXPECT_NEAR(r.p, std::erfc(std::abs(z) / std::sqrt(2.0)), 1e-14);
}

TEST(MannWhitney, LargeSamplesUseNormalApproximation) {
  std::vector<double> a(60), b(55);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = 0.37 * static_cast<double>(i);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = 5.0 + 0.41 * static_cast<double>(i);
  const MannWhitney r = mann_whitney_u(a, b);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.p, r.p_normal);
  EXPECT_LT(r.z, 0.0);  // the first group lies lower
  EXPECT_THROW(mann_whitney_u({}, {1.0}), InputError);
  EXPECT_TRUE(std::isnan(mann_whitney_u({1, 1}, {1, 1}).p));
}

TEST(MannWhitney, ExactAndNormalAgreeForModerateSamples) {
  // n = 20 + 20 without ties, U = 136. Reference: the exact two-sided p, 2 * #{U <= 136} / C(40,
  // 20) = 0.08591401998569383, counted in integers with the arrangement recursion c(u; m, n) = c(u
  // - n; m - 1, n) + c(u; m, n - 1) (evaluated outside the repository). The continuity-corrected
  // normal approximation is within 1e-4 of it at this size.
  std::vector<double> a, b;
  for (int i = 0; i < 20; ++i) {
    a.push_back(2.0 * i + 0.25 * (i % 3));
    b.push_back(2.0 * i + 7.0);
  }
  const MannWhitney r = mann_whitney_u(a, b);
  ASSERT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.u, 136.0);
  EXPECT_NEAR(r.p_exact, 0.08591401998569383, 1e-14);
  EXPECT_NEAR(r.p_exact, r.p_normal, 1e-4);
}

TEST(MannWhitney, ExactStaysAccurateAtTheLargestExactSize) {
  // n = 49 + 49 (the largest sizes given an exact p), U = 908. Reference 0.03761847924749784:
  // integer arrangement counts as above over C(98, 49), evaluated outside the repository.
  std::vector<double> a, b;
  for (int i = 0; i < 49; ++i) {
    a.push_back(1.1 * i);
    b.push_back(1.3 * i + 3.05);
  }
  const MannWhitney r = mann_whitney_u(a, b);
  ASSERT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.u, 908.0);
  EXPECT_NEAR(r.p_exact, 0.03761847924749784, 1e-14);
}

// ---------------------------------------------------------------- group comparison and report

TEST(GroupComparison, TableGroupsInFirstAppearanceOrderWithErrorsNamingTheCell) {
  const Table t = parse_csv("subject,group,value\ns1,tka,3\ns2,normal,1\ns3,tka,4\ns4,normal,2\n",
                            "cohort.csv");
  const NamedGroups g = group_table_values(t, "group", "value");
  ASSERT_EQ(g.names.size(), 2u);
  EXPECT_EQ(g.names[0], "tka");
  EXPECT_EQ(g.values[0], (std::vector<double>{3, 4}));
  EXPECT_EQ(g.values[1], (std::vector<double>{1, 2}));

  const Table bad = parse_csv("group,value\na,1\na,x\nb,2\nb,3\n", "bad.csv");
  try {
    group_table_values(bad, "group", "value");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.csv:3: 'value': 'x' is not a finite number");
  }
  EXPECT_THROW(group_table_values(t, "arm", "value"), InputError);
  EXPECT_THROW(
      group_table_values(parse_csv("group,value\na,1\na,2\n", "one.csv"), "group", "value"),
      InputError);
  EXPECT_THROW(
      group_table_values(parse_csv("group,value\na,1\na,2\nb,3\n", "small.csv"), "group", "value"),
      InputError);
  EXPECT_THROW(
      group_table_values(parse_csv("group,value\n,1\na,2\nb,3\n", "blank.csv"), "group", "value"),
      InputError);
}

TEST(GroupComparison, TwoGroupTestsOnlyForTwoGroups) {
  const GroupComparison two = compare_groups({{"drug1", "drug2"}, {kSleepDrug1, kSleepDrug2}});
  ASSERT_TRUE(two.two_groups.has_value());
  EXPECT_DOUBLE_EQ(two.two_groups->welch.p, welch_t_test(kSleepDrug1, kSleepDrug2).p);
  const GroupComparison three = compare_groups({{"a", "b", "c"}, kScipyLeveneGroups});
  EXPECT_FALSE(three.two_groups.has_value());
  EXPECT_DOUBLE_EQ(three.levene_median.p, levene_test(kScipyLeveneGroups, LeveneCenter::kMedian).p);
  EXPECT_THROW(compare_groups({{"a", "a"}, {kSleepDrug1, kSleepDrug2}}), InputError);
  EXPECT_THROW(compare_groups({{"a"}, {kSleepDrug1, kSleepDrug2}}), InputError);
}

TEST(GroupComparison, YamlReportReadsBackExactly) {
  const GroupComparison c = compare_groups({{"drug \"1\"", "2"}, {kSleepDrug1, kSleepDrug2}});
  std::ostringstream out;
  write_yaml(out, c, "sleep", 0);
  const YAML::Node y = YAML::Load(out.str());
  EXPECT_EQ(y["groups"]["drug \"1\""]["n"].as<int>(), 10);
  EXPECT_EQ(y["groups"]["2"]["mean"].as<double>(), c.groups[1].mean);  // quoted key stays text
  EXPECT_EQ(y["welch_p"].as<double>(), c.two_groups->welch.p);
  EXPECT_EQ(y["student_ci95_low"].as<double>(), c.two_groups->student.ci_low);
  EXPECT_EQ(y["levene_median_p"].as<double>(), c.levene_median.p);
  EXPECT_EQ(y["kruskal_h"].as<double>(), c.kruskal.h);
  EXPECT_EQ(y["anova_f"].as<double>(), c.anova.f);
  EXPECT_EQ(y["mannwhitney_method"].as<std::string>(), "normal");  // the sleep data have ties
  for (const char* key : {"levene_mean_p", "student_p", "welch_t", "welch_df", "mannwhitney_p",
                          "anova_p", "kruskal_p", "mean_difference"}) {
    EXPECT_TRUE(y[key].IsScalar()) << key;
  }
  std::ostringstream rounded;
  write_yaml(rounded, c, "", 3);
  EXPECT_NE(rounded.str().find("welch_t: -1.86\n"), std::string::npos) << rounded.str();
  EXPECT_THROW(write_yaml(rounded, c, "", 18), InputError);
}

TEST(GroupComparison, SummaryReportHasOnlyTTests) {
  const SummaryComparison c =
      compare_summaries("normal", {1.35, 0.236, 7}, "tka", {2.99, 0.889, 7});
  std::ostringstream out;
  write_yaml(out, c, "", 0);
  const YAML::Node y = YAML::Load(out.str());
  EXPECT_EQ(y["groups"]["tka"]["n"].as<int>(), 7);
  EXPECT_EQ(y["welch_p"].as<double>(), c.welch.p);
  EXPECT_FALSE(y["kruskal_p"]);
  EXPECT_THROW(compare_summaries("x", {1, 1, 3}, "x", {2, 1, 3}), InputError);
}

// Issue 16: data that leave a test undefined give an error naming the test and the reason; a
// report never holds .nan or .inf.
std::string undefined_message(const GroupComparison& c) {
  try {
    require_defined(c, "g.csv");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GroupComparison, AllEqualGroupsAreUndefinedNotNaN) {
  const GroupComparison equal = compare_groups({{"a", "b"}, {{1, 1}, {1, 1}}});
  EXPECT_EQ(undefined_tests(equal).size(), 7u);
  EXPECT_EQ(undefined_message(equal),
            "g.csv: undefined for these data, so no report is written: Levene (mean), Levene "
            "(median), ANOVA, Student t-test, Welch t-test: no group has any spread (sd 0); "
            "Kruskal-Wallis, Mann-Whitney U: every value is tied");
  std::ostringstream out;
  EXPECT_THROW(write_yaml(out, equal, "", 0), InputError);
  EXPECT_EQ(out.str().find("nan"), std::string::npos);
}

TEST(GroupComparison, ZeroSpreadWithDifferentMeansLeavesRankTestsDefined) {
  const GroupComparison c = compare_groups({{"a", "b"}, {{1, 1}, {2, 2}}});
  std::vector<std::string> names;
  for (const UndefinedTest& u : undefined_tests(c)) names.push_back(u.test);
  EXPECT_EQ(names, (std::vector<std::string>{"Levene (mean)", "Levene (median)", "ANOVA",
                                             "Student t-test", "Welch t-test"}));
  // One constant group next to a varying one: everything is defined and written.
  const GroupComparison fine = compare_groups({{"a", "b"}, {{1, 1}, {1, 2, 3}}});
  EXPECT_TRUE(undefined_tests(fine).empty());
  std::ostringstream out;
  write_yaml(out, fine, "", 0);
  EXPECT_EQ(out.str().find(".nan"), std::string::npos);
  EXPECT_EQ(out.str().find(".inf"), std::string::npos);
}

TEST(GroupComparison, SummariesWithZeroSdAreUndefined) {
  const SummaryComparison c = compare_summaries("a", {1, 0, 5}, "b", {2, 0, 5});
  ASSERT_EQ(undefined_tests(c).size(), 2u);
  EXPECT_EQ(undefined_tests(c)[1].reason, "both groups have sd 0");
  std::ostringstream out;
  EXPECT_THROW(write_yaml(out, c, "", 0), InputError);
  EXPECT_NO_THROW(require_defined(compare_summaries("a", {1, 0, 5}, "b", {2, 1, 5}), ""));
}

}  // namespace
}  // namespace jointload::stats
