#include "studies/sensitivity_study.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "common/parallel.hpp"
#include "common/portable_path.hpp"
#include "common/progress.hpp"
#include "common/yaml_writer.hpp"
#include "kinematics_input/channel.hpp"
#include "lowerlimb/inverse_model.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "model/solve.hpp"
#include "report/report.hpp"
#include "studies/cohort_study.hpp"
#include "studies/sensitivity_outputs.hpp"

namespace jointload::studies {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string>& curve_columns() {
  static const std::vector<std::string> names = {
      "tf_axial_bw",          "tf_medial_bw", "tf_lateral_bw",   "quadriceps_bw",
      "patellar_ligament_bw", "pf_normal_bw", "hip_resultant_bw"};
  return names;
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// true when the parameter or a map above it carries the unit suffix (quadriceps_angle_deg.at_t0).
bool in_units(const std::vector<std::string>& path, const std::string& suffix) {
  return std::any_of(path.begin(), path.end(),
                     [&](const std::string& key) { return ends_with(key, suffix); });
}

// What one input changes: a channel offset, or a parameter (path, optional list index) by rule.
struct Perturbation {
  enum class Kind { channel, add, scale } kind = Kind::add;
  kin::Channel channel = kin::Channel::TibiaRotN1;
  std::vector<std::string> path;
  int component = -1;   // list index, -1 for a scalar
  double factor = 1.0;  // x * factor is added (add) or the parameter times 1 + x * factor (scale)
};

std::vector<std::string> split_path(const std::string& name) {
  std::vector<std::string> parts;
  std::stringstream in(name);
  std::string part;
  while (std::getline(in, part, '.')) parts.push_back(part);
  return parts;
}

// The parameter at `path` in the subject's file (when it has it) or the bundled defaults.
// (yaml-cpp's Node assignment writes through to the node; reset() rebinds.)
YAML::Node find_parameter(const std::vector<YAML::Node>& documents,
                          const std::vector<std::string>& path) {
  for (const YAML::Node& document : documents) {
    YAML::Node node;
    node.reset(document);
    bool found = true;
    for (const std::string& key : path) {
      if (!node.IsMap() || !node[key]) {
        found = false;
        break;
      }
      const YAML::Node child = node[key];
      node.reset(child);
    }
    if (found) return node;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

double number_of(const YAML::Node& node) {
  double value = 0.0;
  parse_double(node.as<std::string>(), value);
  return value;
}

Perturbation perturbation_for(const stats::InputDistribution& input,
                              const std::vector<YAML::Node>& documents, const std::string& file) {
  const std::string where = file + ": input '" + input.name + "' (" + input.units + "): ";
  Perturbation p;
  if (kin::channel_from_column(input.name, p.channel)) {
    const std::string unit = kin::is_angle(p.channel) ? "deg" : "mm";
    if (input.units != unit)
      throw InputError(where + "a registration channel in " + unit + ": units must be " + unit);
    p.kind = Perturbation::Kind::channel;
    return p;
  }
  p.path = split_path(input.name);
  std::string key = p.path.empty() ? "" : p.path.back();
  if (p.path.size() > 1 && !key.empty() &&
      std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    p.component = std::stoi(key);
    p.path.pop_back();
    key = p.path.back();
  }
  const YAML::Node node = find_parameter(documents, p.path);
  const bool scalar = node.IsDefined() && node.IsScalar();
  const bool listed = node.IsDefined() && node.IsSequence() && p.component >= 0 &&
                      p.component < static_cast<int>(node.size()) &&
                      node[static_cast<std::size_t>(p.component)].IsScalar();
  if (!(p.component < 0 ? scalar : listed))
    throw InputError(where +
                     "names neither a registration channel nor a numeric parameter of the model "
                     "(e.g. patella_tilt_deg, ligaments.ACL_anteromedial.stiffness_N, "
                     "ligaments.MCL_deep.femoral_m.2)");
  if (input.units == "percent") {
    p.kind = key == "extension_ratio" ? Perturbation::Kind::add : Perturbation::Kind::scale;
    p.factor = 0.01;
  } else if (input.units == "mm") {
    if (!in_units(p.path, "_m"))
      throw InputError(where + "mm perturbs a parameter in metres (a name ending in _m)");
    p.factor = 1e-3;
  } else if (!in_units(p.path, "_" + input.units)) {
    throw InputError(where + "units must be mm (for _m), percent, or the parameter's own unit");
  }
  return p;
}

struct Plan {
  std::vector<Perturbation> perturbations;
  std::vector<YAML::Node> documents;  // subject's parameter file (if any), then the defaults
};

// The sample's parameter changes as a tree of maps with number or list leaves.
struct ParameterTree {
  std::map<std::string, ParameterTree> children;
  bool leaf = false, list = false;
  std::vector<double> values;
};

void emit(std::ostringstream& out, const ParameterTree& tree) {
  if (tree.leaf) {
    if (!tree.list) {
      out << format_number(tree.values.front());
      return;
    }
    out << '[';
    for (std::size_t i = 0; i < tree.values.size(); ++i)
      out << (i ? ", " : "") << format_number(tree.values[i]);
    out << ']';
    return;
  }
  out << '{';
  bool first = true;
  for (const auto& [key, child] : tree.children) {
    out << (first ? "" : ", ") << key << ": ";
    emit(out, child);
    first = false;
  }
  out << '}';
}

// The sample's parameter changes as YAML text (maps nest; a changed list is written whole).
std::string generated_parameters(const Plan& plan, const std::vector<double>& x) {
  ParameterTree root;
  for (std::size_t j = 0; j < plan.perturbations.size(); ++j) {
    const Perturbation& p = plan.perturbations[j];
    if (p.kind == Perturbation::Kind::channel) continue;
    ParameterTree* node = &root;
    for (const std::string& key : p.path) node = &node->children[key];
    if (!node->leaf) {
      const YAML::Node base = find_parameter(plan.documents, p.path);
      node->leaf = true;
      node->list = base.IsSequence();
      if (node->list)
        for (std::size_t k = 0; k < base.size(); ++k) node->values.push_back(number_of(base[k]));
      else
        node->values.push_back(number_of(base));
    }
    double& value = node->values[p.component >= 0 ? static_cast<std::size_t>(p.component) : 0];
    value = p.kind == Perturbation::Kind::scale ? value * (1.0 + x[j] * p.factor)
                                                : value + x[j] * p.factor;
  }
  if (root.children.empty()) return "";
  std::ostringstream out;
  emit(out, root);
  return out.str();
}

}  // namespace

std::string default_distributions_path() {
  return (data_dir() / "sensitivity" / "outten2005_inputs.yaml").string();
}

SensitivityResult run_sensitivity_study(const std::string& subject_yaml,
                                        const SensitivityOptions& options) {
  if (options.samples < 3) throw InputError("--samples: need at least 3 samples");
  SensitivityResult result;
  const lowerlimb::LoadedSubject loaded =
      lowerlimb::load_subject(subject_yaml, options.parameters_override);
  result.subject = loaded.subject;
  result.distributions_file =
      options.distributions.empty() ? default_distributions_path() : options.distributions;
  result.inputs = stats::read_input_distributions(result.distributions_file);
  if (result.inputs.empty())
    throw InputError(result.distributions_file + ": 'inputs': no inputs to perturb");
  Plan plan;
  if (!loaded.subject.parameters_path.empty())
    plan.documents.push_back(YAML::LoadFile(loaded.subject.parameters_path));
  plan.documents.push_back(YAML::LoadFile(lowerlimb::default_parameters_path()));
  for (const stats::InputDistribution& input : result.inputs)
    plan.perturbations.push_back(
        perturbation_for(input, plan.documents, result.distributions_file));
  if (result.inputs.size() + 1 >= options.samples)
    throw InputError("--samples: " + std::to_string(options.samples) + " samples cannot rank " +
                     std::to_string(result.inputs.size()) + " inputs (need more than inputs + 1)");
  result.samples =
      stats::sample_inputs(result.inputs, options.samples, options.seed, options.threads);

  const std::vector<std::string>& names = curve_columns();
  result.curve_names = names;
  const std::size_t n = options.samples, frames = static_cast<std::size_t>(options.frames);
  result.curves.assign(names.size(), Eigen::MatrixXd(static_cast<Eigen::Index>(n),
                                                     static_cast<Eigen::Index>(frames)));
  std::vector<std::vector<double>> flexion(n);
  result.threads = worker_count(options.threads, n);
  const Stopwatch watch;
  parallel_for(n, options.threads, [&](std::size_t i) {
    const Eigen::Index row = static_cast<Eigen::Index>(i);
    std::vector<double> x(result.inputs.size());
    for (std::size_t j = 0; j < x.size(); ++j)
      x[j] = result.samples(row, static_cast<Eigen::Index>(j));
    try {
      kin::FittedKinematics kinematics = loaded.kinematics;
      for (std::size_t j = 0; j < x.size(); ++j) {
        const Perturbation& p = plan.perturbations[j];
        if (p.kind != Perturbation::Kind::channel) continue;
        const kin::ChannelPolynomial& poly = kinematics.polynomial(p.channel);
        std::vector<double> c(poly.coefficients.begin(),
                              poly.coefficients.begin() + poly.degree + 1);
        c[0] += x[j];
        kinematics.set_polynomial(p.channel, c);
      }
      lowerlimb::InverseRunOptions run_options;
      run_options.frames = options.frames;
      const lowerlimb::InverseRun run =
          lowerlimb::run_inverse(lowerlimb::build_inverse_model(loaded.subject, kinematics, "",
                                                                generated_parameters(plan, x)),
                                 run_options);
      for (std::size_t c = 0; c < names.size(); ++c) {
        const std::vector<double> y = run.result.column(names[c]);
        for (std::size_t f = 0; f < frames; ++f)
          result.curves[c](row, static_cast<Eigen::Index>(f)) = y[f];
      }
      flexion[i] = run.result.column("flexion_deg");
    } catch (const std::runtime_error& e) {
      throw InputError("sample " + std::to_string(i) + ": " + e.what());
    }
  });
  result.seconds = watch.seconds();
  result.flexion_deg = flexion.front();
  result.peaks.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(names.size()));
  for (std::size_t c = 0; c < names.size(); ++c) {
    result.peaks.col(static_cast<Eigen::Index>(c)) = result.curves[c].rowwise().maxCoeff();
    result.bands.push_back(stats::percentile_bands(result.curves[c]));
    const Eigen::VectorXd peak = result.peaks.col(static_cast<Eigen::Index>(c));
    result.peak_distributions.push_back(
        stats::scalar_distribution(std::vector<double>(peak.data(), peak.data() + peak.size())));
    result.rankings.push_back(stats::standardized_regression(result.samples, peak));
  }
  return result;
}

void write_sensitivity_outputs(const SensitivityResult& result, const fs::path& destination,
                               bool plots, const plot::FigureOptions& figure) {
  OutputFolder out(destination);  // the whole set appears at once on commit()
  out.protect_input(result.distributions_file);
  out.protect_input(result.subject.source_file);
  const fs::path& folder = out.staging();
  const std::size_t n = static_cast<std::size_t>(result.samples.rows());
  const SensitivityTable table{
      result.inputs,  result.samples, result.curve_names, result.peaks, result.peak_distributions,
      result.rankings};
  YamlWriter y;
  y.comment("jointload study sensitivity: " + result.subject.name + ", " + std::to_string(n) +
            " Monte Carlo samples (studies/sensitivity_study.hpp)");
  y.begin_map();
  y.key("subject").value(result.subject.name);
  y.key("samples").value(n);
  y.key("distributions").value(portable_path(result.distributions_file));
  y.key("peaks").begin_map();
  write_output_rankings(y, table);
  y.end_map();
  y.end_map();
  write_csv(folder / "samples.csv", samples_table(table, "peak_"));
  {
    AtomicFile file(folder / "peaks.yaml");
    file.stream() << y.text();
    file.commit();
  }

  report::RunReport run_report("jointload study sensitivity: " + result.subject.name);
  run_report.add_input(result.distributions_file, "input distributions");
  run_report.add_parameter("samples", std::to_string(n));
  run_report.add_parameter("wall clock", format_number(result.seconds) + " s on " +
                                             std::to_string(result.threads) + " threads");
  for (std::size_t c = 0; c < result.curve_names.size(); ++c) {
    const std::string& name = result.curve_names[c];
    run_report.add_key_number("peak " + name + " mean", result.peak_distributions[c].summary.mean,
                              "BW");
    run_report.add_key_number("peak " + name + " sd", result.peak_distributions[c].summary.sd,
                              "BW");
    run_report.add_note("Most influential inputs for peak " + name + " (R^2 of the regression " +
                        format_number(std::round(result.rankings[c].r_squared * 1000) / 1000) +
                        "): " + top_inputs_text(table, c, 5) + ".");
  }
  run_report.add_output(folder / "samples.csv", "inputs and peaks of every sample");
  run_report.add_output(folder / "peaks.yaml", "peak distributions and input rankings");
  if (plots) {
    const auto index_of = [&](const std::string& name) {
      return static_cast<std::size_t>(
          std::find(result.curve_names.begin(), result.curve_names.end(), name) -
          result.curve_names.begin());
    };
    plot::LineFigure bands;
    bands.title = "Load curves under input uncertainty: " + result.subject.name;
    bands.caption = "Median (line), 25-75 % and 5-95 % bands (shaded) over " + std::to_string(n) +
                    " Monte Carlo samples of the inputs in " +
                    fs::path(result.distributions_file).filename().string() + ".";
    bands.panel_columns = 2;
    for (const std::string& name : {std::string("tf_axial_bw"), std::string("quadriceps_bw"),
                                    std::string("tf_medial_bw"), std::string("tf_lateral_bw")})
      add_band_panel(bands, result.flexion_deg, "Flexion angle (deg)", result.bands[index_of(name)],
                     metric_label(name), name);
    run_report.add_figure(plot::write_figure(bands, folder / "sensitivity_bands", figure));
    for (const std::string& name : {std::string("tf_axial_bw"), std::string("quadriceps_bw")})
      run_report.add_figure(
          plot::write_figure(tornado_figure(table, index_of(name), "peak " + name),
                             folder / ("tornado_" + name), figure));
  }
  run_report.write(folder);
  out.commit();
}

}  // namespace jointload::studies
