#pragma once
// Every test of studies/statistics.hpp on one set of named groups, and the YAML report that
// `jointload stats` prints (the cohort study writes the same report to a file).
//
// Which tests run: descriptive statistics for every group; Levene (mean- and median-centred),
// one-way ANOVA and Kruskal-Wallis for k >= 2 groups; Student and Welch t-tests with 95 %
// confidence intervals and Mann-Whitney U only when there are exactly two groups (first minus
// second, in the order given). Every group needs at least 2 values.
//
// Undefined tests: data can make a test's statistic 0/0 or x/0 (statistics.hpp: NaN or an infinite
// statistic). Such a test is undefined for those data, and its numbers are never written:
// undefined_tests() lists each with the reason, require_defined() throws one InputError line naming
// them all, and write_yaml() calls require_defined() first, so a report never holds .nan or .inf.
// Per test: Levene (mean and median) is undefined when the absolute deviations do not vary within
// any group; one-way ANOVA and the Student and Welch t-tests when no group has any spread (sd 0;
// Welch's degrees of freedom are then 0/0 even when the means differ); Kruskal-Wallis and
// Mann-Whitney U when every value is tied. A value that overflows (data near the double range) is
// reported the same way. Descriptive statistics are always defined for n >= 2 finite values.
//
// YAML keys (numbers with the requested significant digits, default every digit):
//   groups: {"NAME": {n, mean, sd, min, q1, median, q3, max}, ...}   (in the order given)
//   levene_mean_f, levene_mean_p, levene_median_f, levene_median_p, levene_df_between,
//   levene_df_within, anova_f, anova_df_between, anova_df_within, anova_p, kruskal_h, kruskal_df,
//   kruskal_p, and for two groups: mean_difference, student_t, student_df, student_p,
//   student_ci95_low, student_ci95_high, welch_t, welch_df, welch_p, welch_ci95_low,
//   welch_ci95_high, mannwhitney_u, mannwhitney_z, mannwhitney_p, mannwhitney_p_normal,
//   mannwhitney_method (exact | normal).
// From summary statistics only the groups (n, mean, sd) and the t-test keys are written.
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "common/table.hpp"
#include "stats/descriptive.hpp"
#include "stats/statistics.hpp"

namespace jointload::stats {

struct NamedGroups {
  std::vector<std::string> names;  // distinct, in first-appearance order
  Groups values;                   // values[i] belongs to names[i]
};

// Groups of a table: one group per distinct text of `group_column`, in first-appearance order,
// holding the numbers of `value_column`. Throws InputError naming the file, line and column for a
// missing column, an empty group name or a cell that is not a finite number, and naming the group
// when one has fewer than 2 values or there are fewer than 2 groups.
NamedGroups group_table_values(const Table& table, const std::string& group_column,
                               const std::string& value_column);

struct TwoGroupTests {
  TTest student;
  TTest welch;
  MannWhitney mann_whitney;
};

struct GroupComparison {
  std::vector<std::string> names;
  std::vector<Descriptive> groups;
  FTest levene_mean;
  FTest levene_median;  // Brown-Forsythe
  FTest anova;
  KruskalWallis kruskal;
  std::optional<TwoGroupTests> two_groups;  // exactly two groups only
};

// Throws InputError when there are fewer than 2 groups, names and values differ in count, names
// repeat, or a group has fewer than 2 values.
GroupComparison compare_groups(const NamedGroups& groups);

struct SummaryComparison {
  std::string first_name;
  std::string second_name;
  SummaryStatistics first;
  SummaryStatistics second;
  TTest student;
  TTest welch;
};

SummaryComparison compare_summaries(const std::string& first_name, const SummaryStatistics& first,
                                    const std::string& second_name,
                                    const SummaryStatistics& second);

struct UndefinedTest {
  std::string test;    // e.g. "Welch t-test"
  std::string reason;  // e.g. "no group has any spread (sd 0)"
};
std::vector<UndefinedTest> undefined_tests(const GroupComparison& comparison);
std::vector<UndefinedTest> undefined_tests(const SummaryComparison& comparison);
// Throws InputError "SOURCE: TEST, TEST: REASON; ...: undefined for these data" when any test is
// undefined (`source` may be empty).
void require_defined(const GroupComparison& comparison, const std::string& source);
void require_defined(const SummaryComparison& comparison, const std::string& source);

// `heading` is written as a leading '#' comment (may be empty). significant_digits in 1..17, or 0
// for the shortest text that reads back to the same double.
void write_yaml(std::ostream& out, const GroupComparison& comparison, const std::string& heading,
                int significant_digits);
void write_yaml(std::ostream& out, const SummaryComparison& comparison, const std::string& heading,
                int significant_digits);

}  // namespace jointload::stats
