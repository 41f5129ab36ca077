// `jointload stats`: every group-comparison test of stats/statistics.hpp on any CSV table, or the
// t-tests from two groups' published summary statistics. Prints YAML on stdout (keys listed in
// stats/group_comparison.hpp), or writes it to -o FILE.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"
#include "stats/group_comparison.hpp"

namespace jointload::app {
namespace {

struct StatsOptions {
  std::string table;
  std::string group_column = "group";
  std::string value_column = "value";
  std::vector<std::string> summaries;
  std::string significant_digits = "0";  // parsed here so a bad value is a one-line error
  std::string output;                    // YAML file; empty = stdout
  bool quiet = false;
};

struct NamedSummary {
  std::string name;
  stats::SummaryStatistics statistics;
};

// "NAME:MEAN,SD,N" (the name may itself contain ':'; the last one separates it).
NamedSummary parse_summary(const std::string& text) {
  const std::string where = "--summary '" + text + "': ";
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) throw InputError(where + "expected NAME:MEAN,SD,N");
  NamedSummary out;
  out.name = text.substr(0, colon);
  std::vector<std::string> fields;
  std::istringstream in(text.substr(colon + 1));
  std::string field;
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (fields.size() != 3 || text.back() == ',') throw InputError(where + "expected NAME:MEAN,SD,N");
  double n = 0;
  if (!parse_double(fields[0], out.statistics.mean)) {
    throw InputError(where + "mean '" + fields[0] + "' is not a finite number");
  }
  if (!parse_double(fields[1], out.statistics.sd) || out.statistics.sd < 0) {
    throw InputError(where + "sd '" + fields[1] + "' is not a finite number >= 0");
  }
  if (!parse_double(fields[2], n) || n < 2 || n != std::floor(n) || n > 1e15) {
    throw InputError(where + "n '" + fields[2] + "' is not a whole number >= 2");
  }
  out.statistics.n = static_cast<std::size_t>(n);
  return out;
}

int parse_digits(const std::string& text) {
  double digits = 0;
  if (!parse_double(text, digits) || digits != std::floor(digits) || digits < 0 || digits > 17) {
    throw InputError("--digits '" + text + "': expected a whole number from 0 to 17");
  }
  return static_cast<int>(digits);
}

void run_stats(const StatsOptions& options, bool columns_given) {
  const int digits = parse_digits(options.significant_digits);
  refuse_output_over_input(options.output, options.table);
  std::ostringstream report;  // everything is computed before anything is printed
  if (!options.summaries.empty()) {
    if (!options.table.empty()) throw InputError("give either TABLE.csv or --summary, not both");
    if (columns_given)
      throw InputError("--group-col/--value-col apply to a table, not to --summary");
    if (options.summaries.size() != 2) {
      throw InputError("--summary must be given exactly twice (got " +
                       std::to_string(options.summaries.size()) + ")");
    }
    const NamedSummary first = parse_summary(options.summaries[0]);
    const NamedSummary second = parse_summary(options.summaries[1]);
    const stats::SummaryComparison comparison =
        stats::compare_summaries(first.name, first.statistics, second.name, second.statistics);
    stats::require_defined(comparison, "--summary");
    stats::write_yaml(report, comparison, "jointload stats: summary statistics", digits);
  } else {
    if (options.table.empty()) throw InputError("give TABLE.csv or --summary NAME:MEAN,SD,N twice");
    const Table table = read_csv(options.table);
    const stats::NamedGroups groups =
        stats::group_table_values(table, options.group_column, options.value_column);
    const stats::GroupComparison comparison = stats::compare_groups(groups);
    stats::require_defined(comparison, options.table);
    stats::write_yaml(report, comparison,
                      "jointload stats: " + options.table + ", groups from column '" +
                          options.group_column + "', values from column '" + options.value_column +
                          "'",
                      digits);
  }
  if (options.output.empty()) {
    std::cout << report.str() << std::flush;
    return;
  }
  AtomicFile file(options.output);
  file.stream() << report.str();
  file.commit();
  if (!options.quiet) std::cout << "Wrote " << options.output << '\n';
}

void setup_stats(CLI::App& command) {
  auto options = std::make_shared<StatsOptions>();
  command.add_option("table", options->table,
                     "CSV table (comma, semicolon or tab delimited) with a group column (text or "
                     "numbers) and a value column");
  CLI::Option* group = command.add_option("--group-col", options->group_column,
                                          "column whose distinct values define the groups, in "
                                          "first-appearance order (default: group)");
  CLI::Option* value =
      command.add_option("--value-col", options->value_column, "column of values (default: value)");
  command
      .add_option("--summary", options->summaries,
                  "NAME:MEAN,SD,N of one group; give it twice for Student and Welch t-tests and "
                  "95 % confidence intervals from summary statistics instead of a table")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  command.add_option("--digits", options->significant_digits,
                     "significant digits of the numbers, 1-17; 0 (default): every digit, the "
                     "shortest text that reads back to the same double");
  command.add_option("-o,--output", options->output,
                     "write the YAML report to this file instead of standard output");
  command.add_flag("-q,--quiet", options->quiet, "with -o: print nothing but errors");
  command.footer(
      "Prints YAML: per group n, mean, sd (n - 1), min, q1, median, q3, max (type 7 quartiles);\n"
      "Levene (mean) and Brown-Forsythe (median) tests, one-way ANOVA and Kruskal-Wallis (tie\n"
      "corrected) over all groups; with exactly two groups also Student and Welch t-tests with\n"
      "95 % CIs of the first-minus-second mean difference and Mann-Whitney U (exact p without\n"
      "ties and n < 50, else normal approximation with tie and continuity correction).\n"
      "p: two-sided.\n"
      "A test that is undefined for the data (no spread, every value tied) is an error naming it\n"
      "and the reason: no .nan or .inf is ever printed.");
  command.callback(
      [options, group, value]() { run_stats(*options, group->count() > 0 || value->count() > 0); });
}

const bool registered = register_command(
    "stats", "group statistics and tests (Levene, t-tests, ANOVA, Kruskal-Wallis, Mann-Whitney)",
    60, &setup_stats);

}  // namespace
}  // namespace jointload::app
