#include "stats/group_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

#include "common/error.hpp"
#include "common/output.hpp"

namespace jointload::stats {

namespace {

constexpr std::size_t kMinimumGroupSize = 2;

constexpr const char* kOverflow = "a result overflowed (values too large for double arithmetic)";

bool finite(std::initializer_list<double> values) {
  for (const double v : values)
    if (!std::isfinite(v)) return false;
  return true;
}

bool defined(const TTest& t) {
  return finite({t.mean_difference, t.t, t.df, t.p, t.ci_low, t.ci_high});
}
bool defined(const FTest& f) { return finite({f.f, f.df_between, f.df_within, f.p}); }

// "A, B: reason; C: reason" with tests of one reason together, in first-appearance order.
std::string undefined_text(const std::vector<UndefinedTest>& tests) {
  std::vector<std::pair<std::string, std::string>> by_reason;  // reason, tests
  for (const UndefinedTest& u : tests) {
    auto it = std::find_if(by_reason.begin(), by_reason.end(),
                           [&](const auto& entry) { return entry.first == u.reason; });
    if (it == by_reason.end())
      by_reason.emplace_back(u.reason, u.test);
    else
      it->second += ", " + u.test;
  }
  std::string out;
  for (const auto& [reason, names] : by_reason)
    out += (out.empty() ? "" : "; ") + names + ": " + reason;
  return out;
}

void throw_undefined(const std::vector<UndefinedTest>& tests, const std::string& source) {
  if (tests.empty()) return;
  throw InputError((source.empty() ? std::string() : location(source)) +
                   "undefined for these data, so no report is written: " + undefined_text(tests));
}

std::string format_value(double value, int significant_digits) {
  if (!std::isfinite(value))  // require_defined() runs first; this is the last guard
    throw NumericalError("stats report: " + std::string(std::isnan(value) ? "nan" : "inf") +
                         " would be written");
  if (value == 0.0) return "0";
  if (significant_digits == 0) return format_number(value);
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", significant_digits, value);
  return buffer;
}

// Double-quoted YAML scalar: any group text is safe as a key and never read back as a number.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char escape[8];
      std::snprintf(escape, sizeof(escape), "\\x%02x", c);
      out += escape;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

class YamlWriter {
 public:
  YamlWriter(std::ostream& out, int significant_digits) : out_(out), digits_(significant_digits) {
    if (significant_digits < 0 || significant_digits > 17) {
      throw InputError("significant digits must be 0 (shortest exact) or 1..17, not " +
                       std::to_string(significant_digits));
    }
  }
  void comment(const std::string& text) {
    if (!text.empty()) out_ << "# " << text << '\n';
  }
  void number(const char* key, double value, const char* indent = "") {
    out_ << indent << key << ": " << format_value(value, digits_) << '\n';
  }
  void count(const char* key, std::size_t value, const char* indent = "") {
    out_ << indent << key << ": " << value << '\n';
  }
  void text(const char* key, const std::string& value) { out_ << key << ": " << value << '\n'; }
  void open(const std::string& key, const char* indent = "") { out_ << indent << key << ":\n"; }

  void summary(const std::string& name, const SummaryStatistics& s) {
    open(quoted(name), "  ");
    count("n", s.n, "    ");
    number("mean", s.mean, "    ");
    number("sd", s.sd, "    ");
  }
  void t_test(const char* prefix, const TTest& t) {
    const std::string p(prefix);
    number((p + "_t").c_str(), t.t);
    number((p + "_df").c_str(), t.df);
    number((p + "_p").c_str(), t.p);
    number((p + "_ci95_low").c_str(), t.ci_low);
    number((p + "_ci95_high").c_str(), t.ci_high);
  }

 private:
  std::ostream& out_;
  int digits_;
};

}  // namespace

std::vector<UndefinedTest> undefined_tests(const GroupComparison& c) {
  std::vector<UndefinedTest> out;
  bool no_spread = true, all_tied = true;
  for (const Descriptive& d : c.groups) {
    no_spread = no_spread && d.sd == 0.0;
    all_tied = all_tied && d.min == d.max && d.min == c.groups.front().min;
    if (!finite({d.mean, d.sd, d.min, d.q1, d.median, d.q3, d.max}))
      out.push_back({"descriptive statistics", kOverflow});
  }
  const char* spread = "no group has any spread (sd 0)";
  const char* tied = "every value is tied";
  const char* deviations = "the absolute deviations do not vary within any group";
  if (!defined(c.levene_mean)) out.push_back({"Levene (mean)", no_spread ? spread : deviations});
  if (!defined(c.levene_median))
    out.push_back({"Levene (median)", no_spread ? spread : deviations});
  if (!defined(c.anova)) out.push_back({"ANOVA", no_spread ? spread : kOverflow});
  if (!finite({c.kruskal.h, c.kruskal.df, c.kruskal.p}))
    out.push_back({"Kruskal-Wallis", all_tied ? tied : kOverflow});
  if (c.two_groups) {
    const TwoGroupTests& t = *c.two_groups;
    if (!defined(t.student)) out.push_back({"Student t-test", no_spread ? spread : kOverflow});
    if (!defined(t.welch)) out.push_back({"Welch t-test", no_spread ? spread : kOverflow});
    const MannWhitney& m = t.mann_whitney;
    if (!finite({m.u, m.z, m.p, m.p_normal}))
      out.push_back({"Mann-Whitney U", all_tied ? tied : kOverflow});
  }
  return out;
}

std::vector<UndefinedTest> undefined_tests(const SummaryComparison& c) {
  std::vector<UndefinedTest> out;
  const char* reason =
      c.first.sd == 0.0 && c.second.sd == 0.0 ? "both groups have sd 0" : kOverflow;
  if (!defined(c.student)) out.push_back({"Student t-test", reason});
  if (!defined(c.welch)) out.push_back({"Welch t-test", reason});
  return out;
}

void require_defined(const GroupComparison& c, const std::string& source) {
  throw_undefined(undefined_tests(c), source);
}

void require_defined(const SummaryComparison& c, const std::string& source) {
  throw_undefined(undefined_tests(c), source);
}

NamedGroups group_table_values(const Table& table, const std::string& group_column,
                               const std::string& value_column) {
  const int group_index = table.require_column(group_column);
  const int value_index = table.require_column(value_column);
  NamedGroups groups;
  for (std::size_t row = 0; row < table.rows(); ++row) {
    const std::string& name = table.text(row, group_index);
    if (name.empty()) {
      throw InputError(location(table.source, table.line_numbers[row], group_column) +
                       "empty group name");
    }
    const double value = table.number(row, value_index);
    std::size_t g = 0;
    while (g < groups.names.size() && groups.names[g] != name) ++g;
    if (g == groups.names.size()) {
      groups.names.push_back(name);
      groups.values.emplace_back();
    }
    groups.values[g].push_back(value);
  }
  if (groups.names.size() < 2) {
    throw InputError(location(table.source) + "column '" + group_column +
                     "' needs at least 2 groups to compare (has " +
                     std::to_string(groups.names.size()) + ")");
  }
  for (std::size_t g = 0; g < groups.names.size(); ++g) {
    if (groups.values[g].size() < kMinimumGroupSize) {
      throw InputError(location(table.source) + "group '" + groups.names[g] + "' has " +
                       std::to_string(groups.values[g].size()) +
                       " value(s); every group needs at least 2");
    }
  }
  return groups;
}

GroupComparison compare_groups(const NamedGroups& groups) {
  if (groups.names.size() != groups.values.size()) {
    throw InputError("group comparison: " + std::to_string(groups.names.size()) + " names for " +
                     std::to_string(groups.values.size()) + " groups");
  }
  if (groups.names.size() < 2) throw InputError("group comparison: needs at least 2 groups");
  for (std::size_t i = 0; i < groups.names.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (groups.names[i] == groups.names[j]) {
        throw InputError("group comparison: group name '" + groups.names[i] + "' repeats");
      }
    }
    if (groups.values[i].size() < kMinimumGroupSize) {
      throw InputError("group comparison: group '" + groups.names[i] + "' has " +
                       std::to_string(groups.values[i].size()) +
                       " value(s); every group needs at least 2");
    }
  }
  GroupComparison c;
  c.names = groups.names;
  for (const auto& values : groups.values) c.groups.push_back(describe(values));
  c.levene_mean = levene_test(groups.values, LeveneCenter::kMean);
  c.levene_median = levene_test(groups.values, LeveneCenter::kMedian);
  c.anova = one_way_anova(groups.values);
  c.kruskal = kruskal_wallis(groups.values);
  if (groups.values.size() == 2) {
    const auto& first = groups.values[0];
    const auto& second = groups.values[1];
    c.two_groups = TwoGroupTests{student_t_test(first, second), welch_t_test(first, second),
                                 mann_whitney_u(first, second)};
  }
  return c;
}

SummaryComparison compare_summaries(const std::string& first_name, const SummaryStatistics& first,
                                    const std::string& second_name,
                                    const SummaryStatistics& second) {
  if (first_name == second_name) {
    throw InputError("summary comparison: both groups are named '" + first_name + "'");
  }
  return {first_name,
          second_name,
          first,
          second,
          student_t_test(first, second),
          welch_t_test(first, second)};
}

void write_yaml(std::ostream& out, const GroupComparison& c, const std::string& heading,
                int significant_digits) {
  require_defined(c, "");
  YamlWriter yaml(out, significant_digits);
  yaml.comment(heading);
  yaml.comment("sd: n - 1 divisor; quartiles: linear interpolation (type 7); p: two-sided");
  yaml.open("groups");
  for (std::size_t g = 0; g < c.names.size(); ++g) {
    const Descriptive& d = c.groups[g];
    yaml.open(quoted(c.names[g]), "  ");
    yaml.count("n", d.n, "    ");
    yaml.number("mean", d.mean, "    ");
    yaml.number("sd", d.sd, "    ");
    yaml.number("min", d.min, "    ");
    yaml.number("q1", d.q1, "    ");
    yaml.number("median", d.median, "    ");
    yaml.number("q3", d.q3, "    ");
    yaml.number("max", d.max, "    ");
  }
  yaml.comment("k-group tests over all " + std::to_string(c.names.size()) + " groups");
  yaml.number("levene_mean_f", c.levene_mean.f);
  yaml.number("levene_mean_p", c.levene_mean.p);
  yaml.number("levene_median_f", c.levene_median.f);
  yaml.number("levene_median_p", c.levene_median.p);
  yaml.number("levene_df_between", c.levene_mean.df_between);
  yaml.number("levene_df_within", c.levene_mean.df_within);
  yaml.number("anova_f", c.anova.f);
  yaml.number("anova_df_between", c.anova.df_between);
  yaml.number("anova_df_within", c.anova.df_within);
  yaml.number("anova_p", c.anova.p);
  yaml.number("kruskal_h", c.kruskal.h);
  yaml.number("kruskal_df", c.kruskal.df);
  yaml.number("kruskal_p", c.kruskal.p);
  if (!c.two_groups) return;
  const TwoGroupTests& t = *c.two_groups;
  yaml.comment("two-group tests: " + quoted(c.names[0]) + " minus " + quoted(c.names[1]));
  yaml.number("mean_difference", t.welch.mean_difference);
  yaml.t_test("student", t.student);
  yaml.t_test("welch", t.welch);
  yaml.number("mannwhitney_u", t.mann_whitney.u);
  yaml.number("mannwhitney_z", t.mann_whitney.z);
  yaml.number("mannwhitney_p", t.mann_whitney.p);
  yaml.number("mannwhitney_p_normal", t.mann_whitney.p_normal);
  yaml.text("mannwhitney_method", t.mann_whitney.exact ? "exact" : "normal");
}

void write_yaml(std::ostream& out, const SummaryComparison& c, const std::string& heading,
                int significant_digits) {
  require_defined(c, "");
  YamlWriter yaml(out, significant_digits);
  yaml.comment(heading);
  yaml.comment("from summary statistics (mean, sd with n - 1 divisor, n); p: two-sided");
  yaml.open("groups");
  yaml.summary(c.first_name, c.first);
  yaml.summary(c.second_name, c.second);
  yaml.comment("two-group tests: " + quoted(c.first_name) + " minus " + quoted(c.second_name));
  yaml.number("mean_difference", c.welch.mean_difference);
  yaml.t_test("student", c.student);
  yaml.t_test("welch", c.welch);
}

}  // namespace jointload::stats
