#include "studies/cohort_spm.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/interpolation.hpp"
#include "common/output.hpp"
#include "common/yaml_writer.hpp"
#include "plot/spm_figure.hpp"

namespace jointload::studies {
namespace fs = std::filesystem;

namespace {

void write_clusters(YamlWriter& y, const std::vector<double>& grid, const stats::Cluster& c,
                    double p, const char* metric_name, double metric) {
  const ClusterSpan span = cluster_span(grid, c);
  y.begin_flow_map()
      .key("start_deg")
      .value(span.start_deg)
      .key("end_deg")
      .value(span.end_deg)
      .key("extent_nodes")
      .value(c.extent)
      .key("sign")
      .value(c.sign)
      .key("peak")
      .value(c.peak)
      .key("peak_deg")
      .value(grid[c.peak_node]);
  if (metric_name) y.key(metric_name).value(metric);
  y.key("p").value(p).end_map();
}

std::string clusters_text(const std::vector<double>& grid, const std::vector<ClusterSpan>& spans,
                          const std::vector<double>& p) {
  if (spans.empty()) return "no supra-threshold cluster";
  std::string text;
  for (std::size_t i = 0; i < spans.size(); ++i)
    text += (i ? "; " : "") + format_number(std::round(spans[i].start_deg * 10) / 10) + "-" +
            format_number(std::round(spans[i].end_deg * 10) / 10) +
            " deg (p = " + format_number(p[i]) + ")";
  (void)grid;
  return text;
}

}  // namespace

ClusterSpan cluster_span(const std::vector<double>& grid, const stats::Cluster& cluster) {
  return {plot::grid_position(grid, cluster.start), plot::grid_position(grid, cluster.end)};
}

CohortSpm run_cohort_spm(const CohortResult& result, const CohortSpmOptions& options) {
  if (options.nodes < 2) throw InputError("--spm-nodes: need at least 2 nodes");
  CohortSpm spm;
  spm.options = options;
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  for (const CohortSubjectResult& s : result.subjects) {
    if (s.flexion_deg.size() < 2)
      throw InputError(s.file + ": fewer than 2 frames in the cohort's flexion range for SPM");
    for (std::size_t i = 1; i < s.flexion_deg.size(); ++i)
      if (!(s.flexion_deg[i] > s.flexion_deg[i - 1]))
        throw InputError(s.file + ": flexion does not increase at frame " + std::to_string(i) +
                         " (" + format_number(s.flexion_deg[i]) +
                         " deg); SPM needs curves over a common flexion grid");
    low = std::max(low, s.flexion_deg.front());
    high = std::min(high, s.flexion_deg.back());
  }
  if (!(high > low))
    throw InputError("study compare --spm: the subjects share no flexion range (" +
                     format_number(low) + " to " + format_number(high) + " deg)");
  const std::size_t q = static_cast<std::size_t>(options.nodes);
  stats::CurveSet& curves = spm.curves;
  curves.x_name = "flexion_deg";
  curves.value_name = result.metric;
  for (std::size_t k = 0; k < q; ++k)
    curves.x.push_back(k + 1 == q ? high : low + (high - low) * static_cast<double>(k) / (q - 1));
  curves.values.resize(static_cast<Eigen::Index>(result.subjects.size()),
                       static_cast<Eigen::Index>(q));
  for (std::size_t r = 0; r < result.subjects.size(); ++r) {
    const CohortSubjectResult& s = result.subjects[r];
    curves.subjects.push_back(s.name);
    curves.groups.push_back(s.group);
    for (std::size_t k = 0; k < q; ++k)
      curves.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k)) =
          interpolate_linear(s.flexion_deg, s.metric_values, curves.x[k]);
  }
  for (const CohortGroup& g : result.cohort.groups) {
    std::vector<Eigen::Index> rows;
    for (std::size_t r = 0; r < result.subjects.size(); ++r)
      if (result.subjects[r].group == g.name) rows.push_back(static_cast<Eigen::Index>(r));
    stats::Curves c(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(q));
    for (std::size_t i = 0; i < rows.size(); ++i)
      c.row(static_cast<Eigen::Index>(i)) = curves.values.row(rows[i]);
    spm.group_names.push_back(g.name);
    spm.groups.push_back(std::move(c));
  }
  stats::SpmOptions rft_options;
  rft_options.alpha = options.alpha;
  stats::PermutationOptions perm_options;
  perm_options.alpha = options.alpha;
  perm_options.max_permutations = options.permutations;
  perm_options.seed = options.seed;
  perm_options.threads = options.threads;
  if (spm.groups.size() == 2) {
    spm.rft = stats::spm_inference(stats::spm_ttest2(spm.groups[0], spm.groups[1]), rft_options);
    spm.permutation = stats::permutation_ttest2(spm.groups[0], spm.groups[1], perm_options);
  } else {
    spm.rft = stats::spm_inference(stats::spm_anova1(spm.groups), rft_options);
    spm.permutation = stats::permutation_anova1(spm.groups, perm_options);
  }
  return spm;
}

void write_cohort_spm_outputs(const CohortSpm& spm, const std::string& metric,
                              const fs::path& folder, bool plots, const plot::FigureOptions& figure,
                              report::RunReport& report) {
  const std::vector<double>& grid = spm.curves.x;
  const stats::SpmResult& rft = spm.rft;
  const stats::PermutationResult& perm = spm.permutation;
  const std::string field_name =
      std::string("SPM{") + stats::statistic_name(rft.field.statistic) + "}";
  YamlWriter y;
  y.comment("jointload study compare --spm: " + rft.field.test + " of " + metric +
            " over a common flexion grid (studies/cohort_spm.hpp)");
  y.begin_map();
  y.key("metric").value(metric);
  y.key("test").value(rft.field.test);
  y.key("groups").begin_flow_list();
  for (const std::string& g : spm.group_names) y.value(g);
  y.end_list();
  y.key("nodes").value(grid.size());
  y.key("flexion_range_deg").begin_flow_list().value(grid.front()).value(grid.back()).end_list();
  y.key("alpha").value(spm.options.alpha);
  y.key("two_tailed").value(rft.options.two_tailed);
  y.key("df").begin_flow_list().value(rft.field.df_effect).value(rft.field.df_error).end_list();
  y.key("field").values(
      std::vector<double>(rft.field.z.data(), rft.field.z.data() + rft.field.z.size()));
  y.key("rft").begin_map();
  y.key("fwhm_nodes").value(rft.field.fwhm);
  y.key("fwhm_deg").value(rft.field.fwhm * (grid.back() - grid.front()) / (grid.size() - 1));
  y.key("resels").begin_flow_list().value(rft.field.resels0).value(rft.field.resels1).end_list();
  y.key("threshold").value(rft.threshold);
  y.key("p_set").value(rft.p_set);
  y.key("clusters").begin_list();
  for (const stats::SpmCluster& c : rft.clusters)
    write_clusters(y, grid, c, c.p, "extent_resels", c.extent_resels);
  y.end_list();
  y.end_map();
  y.key("permutation").begin_map();
  y.key("relabellings").value(perm.permutations());
  y.key("possible_relabellings").value(perm.possible_permutations);
  y.key("exhaustive").value(perm.exhaustive);
  y.key("seed").value(static_cast<long>(spm.options.seed));
  y.key("threshold").value(perm.threshold);
  y.key("threshold_ci95")
      .begin_flow_list()
      .value(perm.threshold_ci_low)
      .value(perm.threshold_ci_high);
  y.end_list();
  y.key("p_max").value(perm.p_max);
  y.key("clusters").begin_list();
  for (const stats::PermutationCluster& c : perm.clusters)
    write_clusters(y, grid, c, c.p, "metric", c.metric);
  y.end_list();
  y.end_map();
  y.end_map();

  const fs::path curves_path = folder / ("curves_" + metric + ".csv");
  stats::write_curve_csv(curves_path, spm.curves);
  {
    AtomicFile file(folder / "spm.yaml");
    file.stream() << y.text();
    file.commit();
  }

  std::vector<ClusterSpan> rft_spans, perm_spans;
  std::vector<double> rft_p, perm_p;
  for (const auto& c : rft.clusters)
    rft_spans.push_back(cluster_span(grid, c)), rft_p.push_back(c.p);
  for (const auto& c : perm.clusters)
    perm_spans.push_back(cluster_span(grid, c)), perm_p.push_back(c.p);
  report.add_parameter(
      "SPM", rft.field.test + " of " + metric + " on " + std::to_string(grid.size()) +
                 " nodes over " + format_number(grid.front()) + "-" + format_number(grid.back()) +
                 " deg, alpha " + format_number(spm.options.alpha) + ", permutation check with " +
                 std::to_string(perm.permutations()) +
                 (perm.exhaustive ? " (all) relabellings" : " random relabellings"));
  report.add_key_number(field_name + " smoothness FWHM", rft.field.fwhm, "nodes");
  report.add_key_number(field_name + " RFT critical threshold", rft.threshold, "");
  report.add_key_number(field_name + " permutation critical threshold", perm.threshold, "");
  report.add_note(field_name + " clusters (RFT): " + clusters_text(grid, rft_spans, rft_p) +
                  ". Permutation: " + clusters_text(grid, perm_spans, perm_p) + ".");
  report.add_output(curves_path, "subject x node curve matrix (" + metric + ")");
  report.add_output(folder / "spm.yaml", "SPM field, thresholds and clusters (RFT, permutation)");
  if (!plots) return;
  std::vector<plot::CurveGroup> groups;
  for (std::size_t g = 0; g < spm.groups.size(); ++g)
    groups.push_back({spm.group_names[g], spm.groups[g]});
  const std::string label = metric_label(metric);
  report.add_figure(
      plot::write_figure(plot::spm_figure(rft, grid, "Flexion angle (deg)", label, groups,
                                          field_name + " of " + metric + " (random field theory)"),
                         folder / ("spm_" + metric), figure));
  report.add_figure(
      plot::write_figure(plot::spm_figure(perm, grid, "Flexion angle (deg)", label, groups,
                                          field_name + " of " + metric + " (permutation test)"),
                         folder / ("spm_" + metric + "_permutation"), figure));
}

}  // namespace jointload::studies
