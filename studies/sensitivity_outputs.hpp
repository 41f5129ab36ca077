#pragma once
// What the Monte Carlo sensitivity studies (studies/sensitivity_study.hpp for the inverse model,
// studies/forward_sensitivity_study.hpp for the forward model) write alike: the samples table,
// the distributions and input rankings of their scalar outputs, the band panels and the tornado
// figures.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "common/output.hpp"
#include "common/yaml_writer.hpp"
#include "plot/figures.hpp"
#include "stats/input_distributions.hpp"
#include "stats/sensitivity.hpp"

namespace jointload::studies {

// The inputs and scalar outputs of one study, by sample (rows of `samples` and `outputs`).
struct SensitivityTable {
  const std::vector<stats::InputDistribution>& inputs;
  const Eigen::MatrixXd& samples;  // samples x inputs, in the inputs' units
  const std::vector<std::string>& output_names;
  const Eigen::MatrixXd& outputs;                               // samples x outputs
  const std::vector<stats::ScalarDistribution>& distributions;  // per output
  const std::vector<stats::RegressionRanking>& rankings;        // per output, on the inputs
};

// samples.csv: sample, every input as NAME_UNITS, every output under `output_prefix` + name.
NumericTable samples_table(const SensitivityTable& table, const std::string& output_prefix);

// One map entry per output: mean, sd, min, max, p05, p95, R^2 and the ranked inputs (src,
// per_unit, units), into an open YAML map.
void write_output_rankings(YamlWriter& yaml, const SensitivityTable& table);

// "name (SRC 0.812), name (SRC -0.3), ..." for the `count` largest |SRC| of output `index`.
std::string top_inputs_text(const SensitivityTable& table, std::size_t index, std::size_t count);

// The tornado of output `index`: the 12 largest SRCs; `what` names the output in the title.
plot::TornadoFigure tornado_figure(const SensitivityTable& table, std::size_t index,
                                   const std::string& what);

// A panel of median, 25-75 % and 5-95 % bands (bands from stats::percentile_bands with the
// default probabilities) against x.
void add_band_panel(plot::LineFigure& figure, const std::vector<double>& x,
                    const std::string& x_label, const stats::PercentileBands& bands,
                    const std::string& y_label, const std::string& title);

}  // namespace jointload::studies
