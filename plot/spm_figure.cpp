#include "plot/spm_figure.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/output.hpp"

namespace jointload::plot {

namespace {

std::string number(double value, int significant = 3) {
  return format_significant(value, significant);
}

std::string p_text(double p) { return p < 0.001 ? "p < 0.001" : "p = " + number(p, 2); }

// What both inferences have in common, for drawing.
struct Inference {
  stats::FieldStatistic statistic = stats::FieldStatistic::t;
  std::string test;
  const Eigen::VectorXd* z = nullptr;
  double threshold = 0;
  bool two_tailed = false;
  std::vector<stats::Cluster> clusters;
  std::vector<double> p;
  std::string method;  // caption text: how the threshold was found
};

LineFigure build(const Inference& inference, const std::vector<double>& x,
                 const std::string& x_label, const std::string& y_label,
                 const std::vector<CurveGroup>& groups, const std::string& title) {
  const auto nodes = static_cast<std::size_t>(inference.z->size());
  if (x.size() != nodes)
    throw std::invalid_argument("SPM figure: " + std::to_string(x.size()) + " grid values for " +
                                std::to_string(nodes) + " nodes");
  LineFigure fig;
  fig.title = title.empty() ? "SPM: " + inference.test : title;
  fig.panel_columns = 1;

  Panel& means = fig.add_panel(x_label, y_label, "Group means ± 1 SD");
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const stats::Curves& c = groups[g].curves;
    if (static_cast<std::size_t>(c.cols()) != nodes)
      throw std::invalid_argument("SPM figure: group '" + groups[g].name + "' has " +
                                  std::to_string(c.cols()) + " nodes, the field " +
                                  std::to_string(nodes));
    std::vector<double> mean(nodes), low(nodes), high(nodes);
    for (std::size_t q = 0; q < nodes; ++q) {
      const auto col = c.col(static_cast<Eigen::Index>(q));
      mean[q] = col.mean();
      const double sd =
          c.rows() > 1 ? std::sqrt((col.array() - mean[q]).square().sum() / (c.rows() - 1.0)) : 0.0;
      low[q] = mean[q] - sd;
      high[q] = mean[q] + sd;
    }
    const int style = static_cast<int>(g);
    means.add_band(groups[g].name + " ± SD", x, low, high, style);
    means.add_series(groups[g].name + " (n = " + std::to_string(c.rows()) + ")", x, mean,
                     SeriesStyle{true, false, style});
  }

  const std::string stat = inference.statistic == stats::FieldStatistic::f ? "F" : "t";
  Panel& spm = fig.add_panel(x_label, "SPM{" + stat + "}", "Statistical parametric map");
  const std::vector<double> z(inference.z->data(), inference.z->data() + nodes);
  const double u = inference.threshold;
  for (std::size_t k = 0; k < inference.clusters.size(); ++k) {
    const stats::Cluster& c = inference.clusters[k];
    std::vector<double> bx, low, high;
    const double edge = c.sign * u;
    const auto add = [&](double node_x, double value) {
      bx.push_back(node_x);
      low.push_back(std::min(edge, value));
      high.push_back(std::max(edge, value));
    };
    add(grid_position(x, c.start),
        c.start < static_cast<double>(c.first_node) ? edge : z[c.first_node]);
    for (std::size_t q = c.first_node; q <= c.last_node; ++q) add(x[q], z[q]);
    add(grid_position(x, c.end), c.end > static_cast<double>(c.last_node) ? edge : z[c.last_node]);
    spm.add_band("cluster " + std::to_string(k + 1), bx, low, high);
  }
  spm.add_series("SPM{" + stat + "}", x, z, SeriesStyle{true, false, 0});
  spm.add_horizontal_line(u, stat + "* = " + number(u));
  if (inference.two_tailed) spm.add_horizontal_line(-u, "-" + stat + "*");
  spm.zero_line = inference.statistic == stats::FieldStatistic::t;
  spm.legend = false;

  std::string caption = "Top: mean ± 1 SD of each group. Bottom: SPM{" + stat + "} of the " +
                        inference.test + "; dashed: the critical threshold " + inference.method +
                        "; shaded: supra-threshold clusters.";
  if (inference.clusters.empty()) {
    caption += " No cluster exceeds the threshold: H0 is not rejected.";
  } else {
    caption += " Clusters:";
    for (std::size_t k = 0; k < inference.clusters.size(); ++k) {
      const stats::Cluster& c = inference.clusters[k];
      caption += std::string(k ? ";" : "") + " " + number(grid_position(x, c.start), 4) + " to " +
                 number(grid_position(x, c.end), 4) + " (" + p_text(inference.p[k]) + ")";
    }
    caption += ".";
  }
  fig.caption = caption;
  return fig;
}

}  // namespace

double grid_position(const std::vector<double>& x, double node) {
  if (x.empty()) throw std::invalid_argument("grid_position on an empty grid");
  if (node <= 0.0) return x.front();
  const auto last = static_cast<double>(x.size() - 1);
  if (node >= last) return x.back();
  const auto q = static_cast<std::size_t>(std::floor(node));
  const double f = node - static_cast<double>(q);
  return x[q] + f * (x[q + 1] - x[q]);
}

LineFigure spm_figure(const stats::SpmResult& result, const std::vector<double>& x,
                      const std::string& x_label, const std::string& y_label,
                      const std::vector<CurveGroup>& groups, const std::string& title) {
  Inference inference;
  inference.statistic = result.field.statistic;
  inference.test = result.field.test;
  inference.z = &result.field.z;
  inference.threshold = result.threshold;
  inference.two_tailed = result.options.two_tailed;
  for (const stats::SpmCluster& c : result.clusters) {
    inference.clusters.push_back(c);
    inference.p.push_back(c.p);
  }
  const std::string stat = result.field.statistic == stats::FieldStatistic::f ? "F" : "t";
  inference.method = "from random field theory (alpha = " + number(result.options.alpha) +
                     (inference.two_tailed ? ", two-tailed" : "") + "; df = " +
                     (result.field.statistic == stats::FieldStatistic::f
                          ? number(result.field.df_effect) + ", " + number(result.field.df_error)
                          : number(result.field.df_error)) +
                     "; FWHM = " + number(result.field.fwhm) + " nodes)";
  return build(inference, x, x_label, y_label, groups, title);
}

LineFigure spm_figure(const stats::PermutationResult& result, const std::vector<double>& x,
                      const std::string& x_label, const std::string& y_label,
                      const std::vector<CurveGroup>& groups, const std::string& title) {
  Inference inference;
  inference.statistic = result.statistic;
  inference.test = result.test;
  inference.z = &result.z;
  inference.threshold = result.threshold;
  inference.two_tailed = result.options.two_tailed;
  for (const stats::PermutationCluster& c : result.clusters) {
    inference.clusters.push_back(c);
    inference.p.push_back(c.p);
  }
  inference.method = "from " + std::to_string(result.permutations()) +
                     (result.exhaustive ? " (all)" : " random") +
                     " relabellings (alpha = " + number(result.options.alpha) +
                     (inference.two_tailed ? ", max |t|" : "") + ")";
  return build(inference, x, x_label, y_label, groups, title);
}

}  // namespace jointload::plot
