#include "studies/forward_sensitivity_study.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "common/error.hpp"
#include "common/interpolation.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "common/parallel.hpp"
#include "common/portable_path.hpp"
#include "common/progress.hpp"
#include "common/spelling.hpp"
#include "common/yaml_writer.hpp"
#include "lowerlimb/forward_case.hpp"
#include "lowerlimb/forward_run.hpp"
#include "report/report.hpp"
#include "studies/sensitivity_outputs.hpp"

namespace jointload::studies {
namespace fs = std::filesystem;
using lowerlimb::ForwardCase;

namespace {

// One perturbable field of a forward case: where it is, its units and how a sample acts on it.
struct CaseField {
  std::string name;
  std::string units;   // mm or percent
  bool scale = false;  // value * (1 + x factor), else value + x factor
  double factor = 1.0;
  std::function<double&(ForwardCase&)> access;
};

std::vector<CaseField> case_fields() {
  std::vector<CaseField> fields;
  const auto add = [&](std::string name, std::string units, bool scale, double factor,
                       std::function<double&(ForwardCase&)> access) {
    fields.push_back({std::move(name), std::move(units), scale, factor, std::move(access)});
  };
  for (int j = 0; j < lowerlimb::kLigamentCount; ++j) {
    const std::string base = std::string("model.ligaments.") + lowerlimb::kLigamentNames[j] + ".";
    for (int k = 0; k < 2; ++k) {
      add(base + "tibia." + std::to_string(k), "mm", false, 1e-3,
          [j, k](ForwardCase& c) -> double& { return c.model.ligaments[j].tibia_insertion[k]; });
      add(base + "femur." + std::to_string(k), "mm", false, 1e-3,
          [j, k](ForwardCase& c) -> double& { return c.model.ligaments[j].femur_origin[k]; });
    }
    add(base + "initial_strain", "percent", false, 1e-2,
        [j](ForwardCase& c) -> double& { return c.model.ligaments[j].initial_strain; });
    add(base + "stiffness_N_per_m2", "percent", true, 1e-2,
        [j](ForwardCase& c) -> double& { return c.model.ligaments[j].stiffness_N_per_m2; });
  }
  add("model.tibia_mass_kg", "percent", true, 1e-2,
      [](ForwardCase& c) -> double& { return c.model.tibia_mass_kg; });
  add("model.tibia_inertia_kgm2", "percent", true, 1e-2,
      [](ForwardCase& c) -> double& { return c.model.tibia_inertia_kgm2; });
  add("load.amplitude_N", "percent", true, 1e-2,
      [](ForwardCase& c) -> double& { return c.pulse.amplitude_N; });
  add("load.duration_s", "percent", true, 1e-2,
      [](ForwardCase& c) -> double& { return c.pulse.duration_s; });
  add("initial_contact.femur_x_m", "mm", false, 1e-3,
      [](ForwardCase& c) -> double& { return c.initial_xc_m; });
  add("initial_contact.tibia_x_m", "mm", false, 1e-3,
      [](ForwardCase& c) -> double& { return c.initial_xpc_m; });
  return fields;
}

std::vector<CaseField> fields_for(const std::vector<stats::InputDistribution>& inputs,
                                  const std::string& file) {
  const std::vector<CaseField> all = case_fields();
  std::vector<std::string> names;
  for (const CaseField& f : all) names.push_back(f.name);
  std::vector<CaseField> out;
  for (const stats::InputDistribution& input : inputs) {
    const std::string where = file + ": input '" + input.name + "' (" + input.units + "): ";
    const auto found = std::find_if(all.begin(), all.end(),
                                    [&](const CaseField& f) { return f.name == input.name; });
    if (found == all.end()) {
      const std::string near = closest_name(input.name, names);
      throw InputError(where + "not a perturbable field of the forward case" +
                       (near.empty() ? " (e.g. model.ligaments.MC.tibia.0, "
                                       "model.ligaments.AC.initial_strain, load.amplitude_N)"
                                     : " (did you mean '" + near + "'?)"));
    }
    if (input.units != found->units) throw InputError(where + "units must be " + found->units);
    out.push_back(*found);
  }
  return out;
}

const std::vector<std::string>& output_columns() {
  static const std::vector<std::string> names = {
      "turning_time_s", "min_flexion_deg", "peak_contact_N", "peak_lig_MC_N",
      "peak_lig_LC_N",  "peak_lig_AC_N",   "peak_lig_PC_N"};
  return names;
}

}  // namespace

std::string default_forward_distributions_path() {
  return (data_dir() / "sensitivity" / "engin1982_forward_inputs.yaml").string();
}

ForwardSensitivityResult run_forward_sensitivity_study(const std::string& case_yaml,
                                                       const ForwardSensitivityOptions& options) {
  if (options.samples < 3) throw InputError("--samples: need at least 3 samples");
  if (options.nodes < 2) throw InputError("--nodes: need at least 2 time nodes");
  ForwardSensitivityResult result;
  result.case_file = case_yaml;
  ForwardCase base = lowerlimb::read_forward_case(case_yaml);
  // Every sample runs to its turning point: a hyperextension stop would censor the turning time.
  base.hyperextension_limit_deg = std::numeric_limits<double>::quiet_NaN();
  result.distributions_file =
      options.distributions.empty() ? default_forward_distributions_path() : options.distributions;
  result.inputs = stats::read_input_distributions(result.distributions_file);
  if (result.inputs.empty())
    throw InputError(result.distributions_file + ": 'inputs': no inputs to perturb");
  const std::vector<CaseField> fields = fields_for(result.inputs, result.distributions_file);
  if (result.inputs.size() + 1 >= options.samples)
    throw InputError("--samples: " + std::to_string(options.samples) + " samples cannot rank " +
                     std::to_string(result.inputs.size()) + " inputs (need more than inputs + 1)");
  result.samples =
      stats::sample_inputs(result.inputs, options.samples, options.seed, options.threads);

  const std::size_t n = options.samples;
  result.output_names = output_columns();
  const auto outputs_of = [](const lowerlimb::ForwardRun& run) {
    const lowerlimb::ForwardSummary& s = run.summary;
    return std::vector<double>{s.turning_time_s,
                               s.min_flexion_deg,
                               s.peak_contact_N,
                               s.peak_ligament_N[lowerlimb::kMC],
                               s.peak_ligament_N[lowerlimb::kLC],
                               s.peak_ligament_N[lowerlimb::kAC],
                               s.peak_ligament_N[lowerlimb::kPC]};
  };
  {
    const lowerlimb::ForwardRun nominal = lowerlimb::run_forward(base);
    if (!nominal.ok()) throw InputError(case_yaml + ": the case itself fails: " + nominal.message);
    result.nominal_outputs = outputs_of(nominal);
  }
  result.outputs.resize(static_cast<Eigen::Index>(n),
                        static_cast<Eigen::Index>(result.output_names.size()));
  std::vector<std::vector<double>> times(n), flexion(n), contact(n);
  result.threads = worker_count(options.threads, n);
  const Stopwatch watch;
  parallel_for(n, options.threads, [&](std::size_t i) {
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    ForwardCase sample = base;
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const double x = result.samples(row, static_cast<Eigen::Index>(j));
      double& value = fields[j].access(sample);
      value = fields[j].scale ? value * (1.0 + x * fields[j].factor) : value + x * fields[j].factor;
    }
    try {
      lowerlimb::validate(sample);
      const lowerlimb::ForwardRun run = lowerlimb::run_forward(sample);
      if (!run.ok()) throw NumericalError(run.message);
      const std::vector<double> values = outputs_of(run);
      for (std::size_t c = 0; c < result.output_names.size(); ++c)
        result.outputs(row, static_cast<Eigen::Index>(c)) = values[c];
      times[i] = run.table.column("t_s");
      flexion[i] = run.table.column("flexion_deg");
      contact[i] = run.table.column("contact_N");
    } catch (const std::runtime_error& e) {
      throw InputError("sample " + std::to_string(i) + ": " + e.what());
    }
  });
  result.seconds = watch.seconds();
  // Outputs undefined for a stop rule (turning time under end_time) cannot be ranked.
  for (std::size_t c = 0; c < result.output_names.size(); ++c)
    if (!result.outputs.col(static_cast<Eigen::Index>(c)).allFinite())
      throw InputError(case_yaml + ": '" + result.output_names[c] +
                       "' is not defined for every sample (stop.rule: turning_point defines "
                       "the turning time)");

  double t_end = std::numeric_limits<double>::infinity();
  for (const std::vector<double>& t : times) t_end = std::min(t_end, t.back());
  result.time_s.resize(static_cast<std::size_t>(options.nodes));
  for (int k = 0; k < options.nodes; ++k) result.time_s[k] = t_end * k / (options.nodes - 1);
  result.curve_names = {"flexion_deg", "contact_N"};
  for (const auto* series : {&flexion, &contact}) {
    Eigen::MatrixXd curves(static_cast<Eigen::Index>(n), options.nodes);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < options.nodes; ++k)
        curves(static_cast<Eigen::Index>(i), k) =
            interpolate_linear(times[i], (*series)[i], result.time_s[k]);
    result.bands.push_back(stats::percentile_bands(curves));
    result.curves.push_back(std::move(curves));
  }
  for (std::size_t c = 0; c < result.output_names.size(); ++c) {
    const Eigen::VectorXd y = result.outputs.col(static_cast<Eigen::Index>(c));
    result.distributions.push_back(
        stats::scalar_distribution(std::vector<double>(y.data(), y.data() + y.size())));
    result.rankings.push_back(stats::standardized_regression(result.samples, y));
  }
  return result;
}

void write_forward_sensitivity_outputs(const ForwardSensitivityResult& result,
                                       const fs::path& destination, bool plots,
                                       const plot::FigureOptions& figure) {
  OutputFolder out(destination);  // the whole set appears at once on commit()
  out.protect_input(result.distributions_file);
  out.protect_input(result.case_file);
  const fs::path& folder = out.staging();
  const std::size_t n = static_cast<std::size_t>(result.samples.rows());
  const SensitivityTable table{result.inputs,  result.samples,       result.output_names,
                               result.outputs, result.distributions, result.rankings};
  write_csv(folder / "samples.csv", samples_table(table, ""));
  NumericTable bands;
  bands.columns = {"t_s"};
  for (const std::string& curve : result.curve_names)
    for (const char* p : {"p05", "p25", "p50", "p75", "p95", "mean"})
      bands.columns.push_back(curve + "_" + p);
  for (std::size_t k = 0; k < result.time_s.size(); ++k) {
    std::vector<double> row = {result.time_s[k]};
    for (const stats::PercentileBands& b : result.bands) {
      for (Eigen::Index q = 0; q < b.values.rows(); ++q)
        row.push_back(b.values(q, static_cast<Eigen::Index>(k)));
      row.push_back(b.mean[static_cast<Eigen::Index>(k)]);
    }
    bands.add_row(std::move(row));
  }
  write_csv(folder / "bands.csv", bands);

  YamlWriter y;
  y.comment(
      "jointload study forward-sensitivity: " + std::to_string(n) +
      " Monte Carlo samples of the forward knee model (studies/forward_sensitivity_study.hpp)");
  y.begin_map();
  y.key("case").value(portable_path(result.case_file));
  y.key("samples").value(n);
  y.key("distributions").value(portable_path(result.distributions_file));
  y.key("unperturbed").begin_map();
  for (std::size_t c = 0; c < result.output_names.size(); ++c)
    y.key(result.output_names[c]).value(result.nominal_outputs[c]);
  y.end_map();
  y.key("outputs").begin_map();
  write_output_rankings(y, table);
  y.end_map();
  y.end_map();
  {
    AtomicFile file(folder / "peaks.yaml");
    file.stream() << y.text();
    file.commit();
  }

  report::RunReport run_report("jointload study forward-sensitivity: Engin's 2-D knee");
  run_report.add_input(result.case_file, "forward case");
  run_report.add_input(result.distributions_file, "input distributions");
  run_report.add_parameter("samples", std::to_string(n));
  run_report.add_parameter("wall clock", format_number(result.seconds) + " s on " +
                                             std::to_string(result.threads) + " threads");
  const char* units[] = {"s", "deg", "N", "N", "N", "N", "N"};
  for (std::size_t c = 0; c < result.output_names.size(); ++c) {
    const std::string& name = result.output_names[c];
    run_report.add_key_number(
        name + " mean", result.distributions[c].summary.mean, units[c],
        "unperturbed case: " + format_significant(result.nominal_outputs[c], 4) + " " + units[c]);
    run_report.add_key_number(name + " sd", result.distributions[c].summary.sd, units[c]);
    run_report.add_note("Most influential inputs for " + name + " (R^2 of the regression " +
                        format_number(std::round(result.rankings[c].r_squared * 1000) / 1000) +
                        "): " + top_inputs_text(table, c, 5) + ".");
  }
  run_report.add_output(folder / "samples.csv", "inputs and outputs of every sample");
  run_report.add_output(folder / "bands.csv", "percentile bands of flexion and contact force");
  run_report.add_output(folder / "peaks.yaml", "output distributions and input rankings");
  if (plots) {
    plot::LineFigure figure_bands;
    figure_bands.title = "Forward knee response under input uncertainty";
    figure_bands.caption = "Median (line), 25-75 % and 5-95 % bands (shaded) over " +
                           std::to_string(n) + " Monte Carlo samples of the inputs in " +
                           fs::path(result.distributions_file).filename().string() +
                           ", up to the earliest end of any sample.";
    figure_bands.panel_columns = 2;
    add_band_panel(figure_bands, result.time_s, "Time t (s)", result.bands[0],
                   "Flexion angle (deg)", "flexion");
    add_band_panel(figure_bands, result.time_s, "Time t (s)", result.bands[1],
                   "Contact force N (N)", "contact force");
    run_report.add_figure(
        plot::write_figure(figure_bands, folder / "forward_sensitivity_bands", figure));
    for (const std::size_t c : {std::size_t{0}, std::size_t{2}})
      run_report.add_figure(plot::write_figure(tornado_figure(table, c, result.output_names[c]),
                                               folder / ("tornado_" + result.output_names[c]),
                                               figure));
  }
  run_report.write(folder);
  out.commit();
}

}  // namespace jointload::studies
