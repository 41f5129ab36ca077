#include "studies/sensitivity_outputs.hpp"

#include <algorithm>
#include <cmath>

namespace jointload::studies {
namespace {
double rounded(double x) { return std::round(x * 1000) / 1000; }
}  // namespace

NumericTable samples_table(const SensitivityTable& table, const std::string& output_prefix) {
  NumericTable out;
  out.columns.push_back("sample");
  for (const auto& input : table.inputs) out.columns.push_back(input.name + "_" + input.units);
  for (const std::string& name : table.output_names) out.columns.push_back(output_prefix + name);
  for (Eigen::Index i = 0; i < table.samples.rows(); ++i) {
    std::vector<double> row = {static_cast<double>(i)};
    for (Eigen::Index j = 0; j < table.samples.cols(); ++j) row.push_back(table.samples(i, j));
    for (Eigen::Index c = 0; c < table.outputs.cols(); ++c) row.push_back(table.outputs(i, c));
    out.add_row(std::move(row));
  }
  return out;
}

void write_output_rankings(YamlWriter& y, const SensitivityTable& table) {
  for (std::size_t c = 0; c < table.output_names.size(); ++c) {
    const stats::ScalarDistribution& d = table.distributions[c];
    const stats::RegressionRanking& r = table.rankings[c];
    y.key(table.output_names[c]).begin_map();
    y.key("mean").value(d.summary.mean).key("sd").value(d.summary.sd);
    y.key("min").value(d.summary.min).key("max").value(d.summary.max);
    y.key("p05").value(d.p05).key("p95").value(d.p95);
    y.key("regression_r_squared").value(r.r_squared);
    y.key("ranking").begin_list();
    for (const std::size_t j : r.order)
      y.begin_flow_map()
          .key("input")
          .value(table.inputs[j].name)
          .key("src")
          .value(r.src[j])
          .key("per_unit")
          .value(r.coefficients[j])
          .key("units")
          .value(table.inputs[j].units)
          .end_map();
    y.end_list();
    y.end_map();
  }
}

std::string top_inputs_text(const SensitivityTable& table, std::size_t index, std::size_t count) {
  const stats::RegressionRanking& r = table.rankings[index];
  std::string top;
  for (std::size_t k = 0; k < std::min(count, r.order.size()); ++k)
    top += (k ? ", " : "") + table.inputs[r.order[k]].name + " (SRC " +
           format_number(rounded(r.src[r.order[k]])) + ")";
  return top;
}

plot::TornadoFigure tornado_figure(const SensitivityTable& table, std::size_t index,
                                   const std::string& what) {
  const stats::RegressionRanking& r = table.rankings[index];
  plot::TornadoFigure tornado;
  tornado.title = "What sets " + what;
  tornado.x_label = "Standardised regression coefficient (-)";
  tornado.caption = "SRC of " + what + " on each input over " +
                    std::to_string(table.samples.rows()) +
                    " samples (R^2 = " + format_number(rounded(r.r_squared)) +
                    "), the 12 largest of " + std::to_string(table.inputs.size()) +
                    " inputs (all in peaks.yaml); SRC^2 is the input's share of the variance "
                    "when R^2 is near 1.";
  // The 12 largest (all of them are in peaks.yaml); '_' would read as subscript markup.
  for (std::size_t k = 0; k < std::min<std::size_t>(12, r.order.size()); ++k) {
    const std::size_t j = r.order[k];
    std::string label = table.inputs[j].name;
    std::replace(label.begin(), label.end(), '_', ' ');
    tornado.bars.push_back({label, std::min(0.0, r.src[j]), std::max(0.0, r.src[j])});
  }
  return tornado;
}

void add_band_panel(plot::LineFigure& figure, const std::vector<double>& x,
                    const std::string& x_label, const stats::PercentileBands& b,
                    const std::string& y_label, const std::string& title) {
  const auto row = [&](Eigen::Index k) {
    std::vector<double> v(static_cast<std::size_t>(b.values.cols()));
    for (Eigen::Index q = 0; q < b.values.cols(); ++q)
      v[static_cast<std::size_t>(q)] = b.values(k, q);
    return v;
  };
  plot::Panel& panel = figure.add_panel(x_label, y_label, title);
  panel.add_band("5-95 %", x, row(0), row(4), 0);
  panel.add_band("25-75 %", x, row(1), row(3), 0);
  panel.add_series("median", x, row(2));
  panel.zero_line = true;
}

}  // namespace jointload::studies
