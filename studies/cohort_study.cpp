#include "studies/cohort_study.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/output_folder.hpp"
#include "common/parallel.hpp"
#include "common/peaks.hpp"
#include "common/progress.hpp"
#include "common/table.hpp"
#include "common/yaml_reader.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "report/report.hpp"
#include "studies/cohort_spm.hpp"
#include "studies/sample_study.hpp"

namespace jointload::studies {
namespace {

namespace fs = std::filesystem;

std::string resolve(const fs::path& folder, const std::string& path) {
  const fs::path p(path);
  if (p.is_absolute() || folder.empty()) return p.lexically_normal().string();
  return (folder / p).lexically_normal().string();
}

// A CSV table of text cells (subjects.csv has names and numbers). Cells holding a comma, a quote
// or a line break are quoted (RFC 4180).
struct TextTable {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
};

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

void write_text_csv(const fs::path& path, const TextTable& table) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  for (std::size_t c = 0; c < table.columns.size(); ++c)
    out << (c ? "," : "") << csv_cell(table.columns[c]);
  out << '\n';
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c ? "," : "") << csv_cell(row[c]);
    out << '\n';
  }
  file.commit();
}

// "Axial tibiofemoral force (BW)" -> "axial tibiofemoral force (BW)".
std::string plain_lower_first(std::string text) {
  if (!text.empty() && text[0] >= 'A' && text[0] <= 'Z')
    text[0] = static_cast<char>(text[0] - 'A' + 'a');
  return text;
}

// "Axial tibiofemoral force (BW)" -> "Axial tibiofemoral force".
std::string without_unit(const std::string& label) {
  const auto open = label.rfind(" (");
  return open == std::string::npos || label.back() != ')' ? label : label.substr(0, open);
}

}  // namespace

Cohort read_cohort(const std::string& path) {
  const YamlDocument doc = YamlDocument::load(path);
  const YamlNode root = doc.root();
  if (!root.is_map()) root.fail("expected a YAML mapping of fields");
  const fs::path folder = fs::path(path).parent_path();
  Cohort cohort;
  cohort.source_file = path;

  const auto non_empty_text = [](const YamlNode& node) {
    const std::string text = node.text();
    if (text.empty()) node.fail("expected a non-empty text value");
    return text;
  };
  cohort.name = non_empty_text(root.child("name"));
  if (const auto d = root.optional("description")) cohort.description = non_empty_text(*d);
  if (const auto m = root.optional("metric")) cohort.metric = non_empty_text(*m);
  if (const auto r = root.optional("flexion_range_deg")) {
    if (!r->is_sequence() || r->size() != 2) r->fail("expected [min, max] in degrees");
    cohort.flexion_min_deg = r->at(0).number();
    cohort.flexion_max_deg = r->at(1).number();
    if (!(cohort.flexion_min_deg < cohort.flexion_max_deg)) r->fail("min must be below max");
  }

  const YamlNode groups = root.child("groups");
  if (!groups.is_map())
    groups.fail("expected a mapping of group name to a list of subject YAML files");
  std::set<std::string> seen_files;
  for (const auto& [name, list] : groups.entries()) {
    CohortGroup group;
    group.name = name;
    if (group.name.empty()) groups.fail("a group name is empty");
    if (!list.is_sequence() || list.size() == 0)
      list.fail("expected a non-empty list of subject YAML files");
    for (const YamlNode& item : list.items()) {
      const std::string file = resolve(folder, non_empty_text(item));
      // error_code overloads: a name the file system refuses (too long, say) is a missing file.
      std::error_code error;
      if (!fs::is_regular_file(file, error))
        item.fail("subject file '" + file + "' does not exist");
      const fs::path canonical = fs::weakly_canonical(file, error);
      if (error) item.fail("subject file '" + file + "' cannot be resolved: " + error.message());
      if (!seen_files.insert(canonical.string()).second)
        item.fail("subject file '" + file + "' is listed twice");
      group.subject_files.push_back(file);
    }
    if (group.subject_files.size() < 2)
      list.fail("a group needs at least 2 subjects for the statistics");
    cohort.groups.push_back(std::move(group));
  }
  if (cohort.groups.size() < 2) groups.fail("at least 2 groups are needed");
  doc.check_unknown_keys();
  return cohort;
}

std::string default_cohort_path() { return (data_dir() / "cohorts" / "outten2005.yaml").string(); }

MetricPeak max_over_flexion_range(const NumericTable& loads, const std::string& metric,
                                  double flexion_min_deg, double flexion_max_deg) {
  if (std::find(loads.columns.begin(), loads.columns.end(), metric) == loads.columns.end()) {
    std::string available;
    for (const std::string& c : loads.columns) available += (available.empty() ? "" : ", ") + c;
    throw InputError("metric '" + metric +
                     "': no such column in the inverse model's loads table (columns: " + available +
                     ")");
  }
  const std::vector<double> flexion = loads.column("flexion_deg");
  const std::vector<double> t = loads.column("t");
  constexpr double kSlackDeg = 1e-9;
  const ColumnExtremes e = column_extremes(loads, metric, [&](std::size_t r) {
    return flexion[r] >= flexion_min_deg - kSlackDeg && flexion[r] <= flexion_max_deg + kSlackDeg;
  });
  const bool found = e.found;
  const MetricPeak peak{e.max, found ? flexion[e.max_row] : 0.0, found ? t[e.max_row] : 0.0};
  if (!found) {
    std::ostringstream range;
    range << "[" << format_number(flexion_min_deg) << ", " << format_number(flexion_max_deg)
          << "] deg";
    throw InputError("metric '" + metric + "': no frame with flexion in " + range.str());
  }
  return peak;
}

CohortResult run_cohort_study(const Cohort& cohort, const CohortOptions& options) {
  CohortResult result;
  result.cohort = cohort;
  result.metric = options.metric.empty() ? cohort.metric : options.metric;
  for (const CohortGroup& group : cohort.groups)
    for (const std::string& file : group.subject_files) {
      CohortSubjectResult s;
      s.group = group.name;
      s.file = file;
      result.subjects.push_back(std::move(s));
    }
  const std::size_t count = result.subjects.size();
  result.threads = worker_count(options.threads, count);
  Progress progress("jointload study compare", count, options.progress);
  const Stopwatch total;
  parallel_for(count, options.threads, [&](std::size_t i) {
    CohortSubjectResult& s = result.subjects[i];
    const Stopwatch watch;
    try {
      const lowerlimb::LoadedSubject loaded = lowerlimb::load_subject(s.file);
      lowerlimb::InverseRunOptions run_options;
      run_options.frames = options.frames;
      const lowerlimb::InverseRun run =
          lowerlimb::run_inverse(loaded.subject, loaded.kinematics, run_options);
      const NumericTable loads = run.result.table();
      s.name = loaded.subject.name;
      s.input_files = report::subject_input_files(loaded.subject);
      s.peak = max_over_flexion_range(loads, result.metric, cohort.flexion_min_deg,
                                      cohort.flexion_max_deg);
      const std::vector<double> flexion = loads.column("flexion_deg");
      const std::vector<double> t = loads.column("t");
      const std::vector<double> values = loads.column(result.metric);
      for (std::size_t r = 0; r < flexion.size(); ++r) {
        if (flexion[r] < cohort.flexion_min_deg - 1e-9 ||
            flexion[r] > cohort.flexion_max_deg + 1e-9)
          continue;
        s.flexion_deg.push_back(flexion[r]);
        s.t.push_back(t[r]);
        s.metric_values.push_back(values[r]);
      }
      s.warnings = run.result.warnings;
    } catch (const InputError& e) {
      throw InputError(cohort.source_file + ": group '" + s.group + "' subject '" + s.file +
                       "': " + e.what());
    } catch (const NumericalError& e) {
      throw NumericalError(cohort.source_file + ": group '" + s.group + "' subject '" + s.file +
                           "': " + e.what());
    }
    progress.done(s.name + " (" + s.group + ")", watch.seconds());
  });
  result.seconds = total.seconds();
  result.comparison = stats::compare_groups(metric_groups(result));
  return result;
}

stats::NamedGroups metric_groups(const CohortResult& result) {
  stats::NamedGroups groups;
  for (const CohortGroup& g : result.cohort.groups) {
    groups.names.push_back(g.name);
    groups.values.emplace_back();
  }
  for (const CohortSubjectResult& s : result.subjects) {
    const auto it = std::find(groups.names.begin(), groups.names.end(), s.group);
    groups.values[static_cast<std::size_t>(it - groups.names.begin())].push_back(s.peak.value);
  }
  return groups;
}

std::string metric_unit(const std::string& column) {
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"_bwm", "BW m"}, {"_bw", "BW"}, {"_Nm", "N m"},  {"_N", "N"},
      {"_deg", "deg"},  {"_mm", "mm"}, {"_strain", "-"}};
  for (const auto& [suffix, unit] : units)
    if (column.size() > suffix.size() &&
        column.compare(column.size() - suffix.size(), suffix.size(), suffix) == 0)
      return unit;
  return "";
}

std::string metric_label(const std::string& column) {
  static const std::vector<std::pair<std::string, std::string>> known = {
      {"tf_axial_bw", "Axial tibiofemoral force (BW)"},
      {"tf_axial_N", "Axial tibiofemoral force (N)"},
      {"tf_resultant_bw", "Resultant tibiofemoral force (BW)"},
      {"tf_ap_bw", "AP tibiofemoral force (BW)"},
      {"quadriceps_bw", "Quadriceps force (BW)"},
      {"quadriceps_N", "Quadriceps force (N)"},
      {"patellar_ligament_bw", "Patellar ligament force (BW)"},
      {"pf_normal_bw", "Normal patellofemoral force (BW)"},
      {"hip_resultant_bw", "Resultant hip force (BW)"},
  };
  for (const auto& [name, label] : known)
    if (name == column) return label;
  const std::string unit = metric_unit(column);
  if (!unit.empty()) return column + " (" + unit + ")";
  return column;
}

void write_cohort_outputs(const CohortResult& result, const fs::path& destination,
                          const CohortOutputOptions& options) {
  OutputFolder out(destination);  // the whole set appears at once on commit()
  out.protect_input(result.cohort.source_file);
  for (const CohortSubjectResult& s : result.subjects)
    for (const std::string& f : s.input_files) out.protect_input(f);
  const fs::path& folder = out.staging();
  const stats::GroupComparison& comparison = result.comparison;
  const std::string& metric = result.metric;

  // Everything is computed first; then each file is written atomically.
  TextTable subjects;
  subjects.columns = {"subject",  "group", "metric", "value", "flexion_at_max_deg",
                      "t_at_max", "file"};
  for (const CohortSubjectResult& s : result.subjects)
    subjects.rows.push_back({s.name, s.group, metric, format_number(s.peak.value),
                             format_number(s.peak.flexion_deg), format_number(s.peak.t), s.file});
  std::ostringstream stats;
  stats::write_yaml(stats, comparison,
                    "jointload study compare: " + result.cohort.name + ", maximum of " + metric +
                        " per subject (subjects.csv)",
                    0);

  write_text_csv(folder / "subjects.csv", subjects);
  {
    AtomicFile file(folder / "stats.yaml");
    file.stream() << stats.str();
    file.commit();
  }

  const std::string label = metric_label(metric);
  std::string range_text = "the whole run";
  if (std::isfinite(result.cohort.flexion_min_deg) || std::isfinite(result.cohort.flexion_max_deg))
    range_text = format_number(result.cohort.flexion_min_deg) + "-" +
                 format_number(result.cohort.flexion_max_deg) + " deg of flexion";

  report::RunReport run_report("jointload study compare: " + result.cohort.name);
  if (!result.cohort.description.empty()) run_report.add_note(result.cohort.description);
  run_report.add_input(result.cohort.source_file, "cohort");
  std::set<std::string> hashed;
  for (const CohortSubjectResult& s : result.subjects)
    for (const std::string& f : s.input_files)
      if (hashed.insert(f).second) run_report.add_input(f, s.name + " (" + s.group + ")");
  run_report.add_parameter("metric", metric + ": maximum per subject over " + range_text);
  run_report.add_parameter("subjects", std::to_string(result.subjects.size()));
  if (!result.subjects.empty())
    run_report.add_parameter("frames per subject",
                             std::to_string(result.subjects.front().t.size()) + " in range");

  const bool thesis = options.thesis_reference && comparison.names.size() == 2;
  for (std::size_t g = 0; g < comparison.names.size(); ++g) {
    const stats::Descriptive& d = comparison.groups[g];
    std::string mean_ref, sd_ref;
    if (thesis && g == 0) {
      mean_ref = "Outten 2005 normal: 1.35 BW (min 1.00, max 1.70)";
      sd_ref = "Outten 2005 normal: 0.236 BW";
    }
    if (thesis && g == 1) {
      mean_ref = "Outten 2005 TKA: 2.99 BW (min 2.09, max 4.56)";
      sd_ref = "Outten 2005 TKA: 0.889 BW";
    }
    const std::string& n = comparison.names[g];
    const std::string unit = metric_unit(metric);
    run_report.add_key_number(n + ": mean of max " + metric, d.mean, unit, mean_ref);
    run_report.add_key_number(n + ": sd", d.sd, unit, sd_ref);
    run_report.add_key_number(n + ": min", d.min, unit);
    run_report.add_key_number(n + ": max", d.max, unit);
  }
  run_report.add_key_number("Levene (mean-centred) p", comparison.levene_mean.p, "",
                            thesis ? "Outten 2005: 0.0064" : "");
  if (comparison.two_groups) {
    run_report.add_key_number("Welch t-test p", comparison.two_groups->welch.p, "",
                              thesis ? "Outten 2005: 0.0023" : "");
    run_report.add_key_number("Student t-test p", comparison.two_groups->student.p, "");
    run_report.add_key_number("Mann-Whitney U p", comparison.two_groups->mann_whitney.p, "");
  }
  run_report.add_key_number("Kruskal-Wallis p", comparison.kruskal.p, "",
                            thesis ? "Outten 2005: 0.0023" : "");
  run_report.add_key_number("ANOVA p", comparison.anova.p, "");

  if (options.plots) {
    plot::BoxFigure box;
    box.title = "Maximum " + plain_lower_first(without_unit(label)) + " by group";
    box.y_label = "Maximum " + plain_lower_first(label);
    box.caption =
        "Maximum of " + metric + " per subject over " + range_text +
        " of the deep knee bend (Outten 2005 Fig 3.13). " +
        (comparison.two_groups
             ? "Welch t-test p = " + format_number(comparison.two_groups->welch.p) +
                   " (Mann-Whitney U p = " + format_number(comparison.two_groups->mann_whitney.p) +
                   ")."
             : "Kruskal-Wallis p = " + format_number(comparison.kruskal.p) +
                   ", ANOVA p = " + format_number(comparison.anova.p) + ".");
    const stats::NamedGroups groups = metric_groups(result);
    for (std::size_t g = 0; g < groups.names.size(); ++g)
      box.groups.push_back({groups.names[g], groups.values[g]});
    run_report.add_figure(plot::write_figure(box, folder / "cohort_box", options.figure));

    plot::LineFigure curves;
    curves.title = without_unit(label) + " versus flexion, every subject";
    curves.caption = "One curve per subject over " + range_text +
                     "; signs as in lowerlimb/conventions.hpp (tf_axial: + compression).";
    curves.panel_columns = static_cast<int>(std::min<std::size_t>(comparison.names.size(), 3));
    double low = std::numeric_limits<double>::infinity(), high = -low;
    // Legend entries: the subject names without the prefix every subject shares ("cohort_").
    std::size_t prefix = result.subjects.empty() ? 0 : result.subjects.front().name.size();
    for (const CohortSubjectResult& s : result.subjects) {
      std::size_t k = 0;
      while (k < prefix && k < s.name.size() && s.name[k] == result.subjects.front().name[k]) ++k;
      prefix = k;
    }
    for (const std::string& g : comparison.names) {
      plot::Panel& panel = curves.add_panel("Flexion angle (deg)", label, g);
      std::vector<const CohortSubjectResult*> members;
      for (const CohortSubjectResult& s : result.subjects)
        if (s.group == g) members.push_back(&s);
      for (const CohortSubjectResult* s : members) {
        const std::string short_name = s->name.substr(std::min(prefix, s->name.size()));
        panel.add_series(short_name.empty() ? s->name : short_name, s->flexion_deg,
                         s->metric_values);
        for (const double v : s->metric_values) {
          low = std::min(low, v);
          high = std::max(high, v);
        }
      }
    }
    // One y axis for every group, with head room above the curves for the legend.
    if (std::isfinite(low) && std::isfinite(high) && high > low)
      for (plot::Panel& panel : curves.panels)
        panel.y_range = plot::AxisRange{low - 0.05 * (high - low), high + 0.6 * (high - low)};
    run_report.add_figure(plot::write_figure(curves, folder / "cohort_curves", options.figure));
  }
  if (options.spm)
    write_cohort_spm_outputs(*options.spm, metric, folder, options.plots, options.figure,
                             run_report);
  run_report.add_output(folder / "subjects.csv", "maximum of the metric per subject");
  run_report.add_output(folder / "stats.yaml", "group statistics and tests (jointload stats keys)");
  run_report.add_note(
      "Statistics: studies/statistics.hpp (sd with n - 1; two-sided p; Welch-Satterthwaite df; "
      "Kruskal-Wallis with tie correction). Two groups compare first minus second.");
  run_report.write(folder);
  out.commit();
}

}  // namespace jointload::studies
