// `jointload study compare|rollback|sample`: the thesis's studies (Outten 2005 2.2, 3.1-3.3) on
// top of the inverse model. Each writes its tables, figures and report.md into -o OUTDIR; long
// runs print one progress line per finished inverse run on stderr and use every core (--threads);
// results never depend on the thread count.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "app/figure_options.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "common/table.hpp"
#include "lowerlimb/forward_case.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "studies/cohort_spm.hpp"
#include "studies/cohort_study.hpp"
#include "studies/forward_sensitivity_study.hpp"
#include "studies/rollback_study.hpp"
#include "studies/sample_study.hpp"
#include "studies/sensitivity_study.hpp"

namespace jointload::app {
namespace {

namespace fs = std::filesystem;

struct CommonOptions {
  std::string input;  // cohort or subject YAML; empty = bundled default
  std::string output;
  unsigned threads = 0;
  int frames = 101;
  bool plots = true;
  FigureCommandOptions figure;
  bool quiet = false;
};

void add_common(CLI::App& command, CommonOptions& o, bool threads, bool frames = true) {
  command
      .add_option("-o,--output", o.output,
                  "output folder (created; an earlier jointload result there is replaced as a "
                  "whole, any other non-empty folder is refused)")
      ->required();
  if (frames)
    command
        .add_option("--frames", o.frames,
                    "time samples per inverse run over t in [0, 1] (default " +
                        std::to_string(o.frames) + ")")
        ->check(CLI::Range(2, 100000));
  if (threads)
    command.add_option("--threads", o.threads,
                       "worker threads (default 0 = every core); results do not depend on it");
  command.add_flag("--plots,!--no-plots", o.plots,
                   "write the figures (PNG + SVG unless --figure-formats; default on)");
  add_figure_options(command, o.figure);
  command.add_flag("-q,--quiet", o.quiet,
                   "print nothing but warnings and errors (no progress lines)");
}

// true when `given` is empty (the bundled default is used) or names the same file as it.
bool is_bundled(const std::string& given, const std::string& bundled) {
  if (given.empty()) return true;
  std::error_code error;
  return fs::equivalent(given, bundled, error) && !error;
}

// "+6,+4,2,0,-4" -> numbers (mm). "none" or an empty text: no values.
std::vector<double> parse_mm_list(const std::string& text, const std::string& option) {
  std::vector<double> values;
  if (text.empty() || text == "none") return values;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double value = 0.0;
    if (!parse_double(item, value))
      throw InputError(option + " '" + text + "': '" + item +
                       "' is not a finite number (expected a comma-separated list in mm, e.g. "
                       "+6,+4,0,-4)");
    values.push_back(value);
  }
  if (text.back() == ',')
    throw InputError(option + " '" + text + "': empty item after the last comma");
  return values;
}

void print_warnings(const std::string& who, const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings)
    std::cerr << "jointload: warning: " << who << ": " << w << '\n';
}

std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f s", s);
  return buffer;
}

// ---- compare ----
struct CompareOptions : CommonOptions {
  std::string metric;
  bool spm = false;
  int spm_nodes = 101;
  double alpha = 0.05;
  std::size_t permutations = 10000;
  std::uint64_t seed = 1;
};

void run_compare(const CompareOptions& o) {
  OutputFolder::require_usable(o.output);  // before the runs, not after
  const plot::FigureOptions figure = figure_options(o.figure);
  const std::string path = o.input.empty() ? studies::default_cohort_path() : o.input;
  const studies::Cohort cohort = studies::read_cohort(path);
  studies::CohortOptions options;
  options.metric = o.metric;
  options.threads = o.threads;
  options.frames = o.frames;
  options.progress = o.quiet ? nullptr : &std::cerr;
  const studies::CohortResult result = studies::run_cohort_study(cohort, options);
  for (const auto& s : result.subjects) print_warnings(s.name, s.warnings);
  studies::CohortOutputOptions out;
  out.plots = o.plots;
  out.figure = figure;
  out.thesis_reference =
      is_bundled(o.input, studies::default_cohort_path()) && result.metric == "tf_axial_bw";
  std::optional<studies::CohortSpm> spm;
  if (o.spm) {
    studies::CohortSpmOptions spm_options;
    spm_options.nodes = o.spm_nodes;
    spm_options.alpha = o.alpha;
    spm_options.permutations = o.permutations;
    spm_options.seed = o.seed;
    spm_options.threads = o.threads;
    spm = studies::run_cohort_spm(result, spm_options);
    out.spm = &*spm;
  }
  studies::write_cohort_outputs(result, o.output, out);
  if (o.quiet) return;
  std::cout << "jointload study compare: " << result.subjects.size() << " subjects in "
            << result.cohort.groups.size() << " groups, " << seconds_text(result.seconds) << " on "
            << result.threads << " thread" << (result.threads == 1 ? "" : "s") << " -> " << o.output
            << '\n';
  for (std::size_t g = 0; g < result.comparison.names.size(); ++g)
    std::cout << "  " << result.comparison.names[g] << ": mean max " << result.metric << " "
              << format_number(result.comparison.groups[g].mean) << '\n';
  if (result.comparison.two_groups)
    std::cout << "  Welch p = " << format_number(result.comparison.two_groups->welch.p) << '\n';
  if (!spm) return;
  const auto span_text = [&](const stats::Cluster& c, double p) {
    const studies::ClusterSpan span = studies::cluster_span(spm->curves.x, c);
    return format_number(span.start_deg) + " to " + format_number(span.end_deg) +
           " deg, p = " + format_number(p);
  };
  std::cout << "  SPM " << spm->rft.field.test << " over " << format_number(spm->curves.x.front())
            << "-" << format_number(spm->curves.x.back()) << " deg: RFT threshold "
            << format_number(spm->rft.threshold) << ", permutation threshold "
            << format_number(spm->permutation.threshold) << '\n';
  for (const auto& c : spm->rft.clusters)
    std::cout << "    RFT cluster " << span_text(c, c.p) << '\n';
  for (const auto& c : spm->permutation.clusters)
    std::cout << "    permutation cluster " << span_text(c, c.p) << '\n';
}

// ---- rollback ----
struct RollbackCliOptions : CommonOptions {
  std::string translations = "+6,+4,+2,0,-4,-6";
  std::string femur_shifts = "-4,-2,+2,+4";
  std::string parameters;
};

std::string default_rollback_subject() {
  return (data_dir() / "subjects" / "sample_tka.yaml").string();
}

void run_rollback(const RollbackCliOptions& o) {
  OutputFolder::require_usable(o.output);
  const plot::FigureOptions figure = figure_options(o.figure);
  studies::RollbackOptions options;
  options.translations_mm = parse_mm_list(o.translations, "--translations");
  options.femur_shifts_mm = parse_mm_list(o.femur_shifts, "--femur-shift");
  options.threads = o.threads;
  options.frames = o.frames;
  options.parameters_override = o.parameters;
  options.progress = o.quiet ? nullptr : &std::cerr;
  const std::string path = o.input.empty() ? default_rollback_subject() : o.input;
  const studies::RollbackResult result = studies::run_rollback_study(path, options);
  for (const auto& c : result.cases) print_warnings(result.subject.name, c.warnings);
  studies::RollbackOutputOptions out;
  out.plots = o.plots;
  out.figure = figure;
  out.thesis_reference = is_bundled(o.input, default_rollback_subject()) && o.parameters.empty();
  studies::write_rollback_outputs(result, o.output, out);
  if (o.quiet) return;
  std::cout << "jointload study rollback: " << result.subject.name << ", " << result.cases.size()
            << " runs, " << seconds_text(result.seconds) << " on " << result.threads << " thread"
            << (result.threads == 1 ? "" : "s") << " -> " << o.output << '\n'
            << "  in vivo: translation " << format_number(result.in_vivo().value_mm)
            << " mm, max tf_axial_bw " << format_number(result.in_vivo().tf_axial.value)
            << ", max quadriceps_bw " << format_number(result.in_vivo().quadriceps.value) << '\n';
}

// ---- sample ----
struct SampleCliOptions : CommonOptions {
  std::string parameters;
};

void run_sample(const SampleCliOptions& o) {
  OutputFolder::require_usable(o.output);
  const plot::FigureOptions figure = figure_options(o.figure);
  const std::string path = o.input.empty() ? lowerlimb::default_subject_path() : o.input;
  const studies::SampleStudy study = studies::run_sample_study(path, o.frames, o.parameters);
  print_warnings(study.subject.name, study.run.result.warnings);
  studies::SampleOutputOptions out;
  out.plots = o.plots;
  out.figure = figure;
  out.thesis_reference =
      is_bundled(o.input, lowerlimb::default_subject_path()) && o.parameters.empty();
  studies::write_sample_outputs(study, o.output, out);
  if (o.quiet) return;
  std::cout << "jointload study sample: " << study.subject.name << ", " << study.run.result.frames
            << " frames, " << seconds_text(study.seconds) << " -> " << o.output << '\n';
}

// ---- sensitivity ----
struct SensitivityCliOptions : CommonOptions {
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  std::string distributions;
  std::string parameters;
};

// "  LABEL: mean M, sd S; R^2 R; top inputs: a (src), b (src), ..." for one study output.
void print_ranking(const std::string& label, const stats::ScalarDistribution& d,
                   const stats::RegressionRanking& r,
                   const std::vector<stats::InputDistribution>& inputs, std::size_t top) {
  std::cout << "  " << label << ": mean " << format_significant(d.summary.mean, 5) << ", sd "
            << format_significant(d.summary.sd, 3) << "; R^2 " << format_significant(r.r_squared, 3)
            << "; top inputs:";
  for (std::size_t k = 0; k < std::min(top, r.order.size()); ++k)
    std::cout << (k ? "," : "") << ' ' << inputs[r.order[k]].name << " ("
              << format_significant(r.src[r.order[k]], 3) << ")";
  std::cout << '\n';
}

void run_sensitivity(const SensitivityCliOptions& o) {
  OutputFolder::require_usable(o.output);
  const plot::FigureOptions figure = figure_options(o.figure);
  studies::SensitivityOptions options;
  options.samples = o.samples;
  options.seed = o.seed;
  options.threads = o.threads;
  options.frames = o.frames;
  options.distributions = o.distributions;
  options.parameters_override = o.parameters;
  const std::string path = o.input.empty() ? lowerlimb::default_subject_path() : o.input;
  const studies::SensitivityResult result = studies::run_sensitivity_study(path, options);
  studies::write_sensitivity_outputs(result, o.output, o.plots, figure);
  if (o.quiet) return;
  std::cout << "jointload study sensitivity: " << result.subject.name << ", "
            << result.samples.rows() << " samples of " << result.inputs.size() << " inputs, "
            << seconds_text(result.seconds) << " on " << result.threads << " thread"
            << (result.threads == 1 ? "" : "s") << " -> " << o.output << '\n';
  for (const std::string& name : {std::string("tf_axial_bw"), std::string("quadriceps_bw")}) {
    const std::size_t c = static_cast<std::size_t>(
        std::find(result.curve_names.begin(), result.curve_names.end(), name) -
        result.curve_names.begin());
    print_ranking("peak " + name, result.peak_distributions[c], result.rankings[c], result.inputs,
                  5);
  }
}

// ---- forward-sensitivity ----
struct ForwardSensitivityCliOptions : CommonOptions {
  std::size_t samples = 1000;
  std::uint64_t seed = 1;
  std::string distributions;
  int nodes = 101;
};

void run_forward_sensitivity(const ForwardSensitivityCliOptions& o) {
  OutputFolder::require_usable(o.output);
  const plot::FigureOptions figure = figure_options(o.figure);
  studies::ForwardSensitivityOptions options;
  options.samples = o.samples;
  options.seed = o.seed;
  options.threads = o.threads;
  options.nodes = o.nodes;
  options.distributions = o.distributions;
  const std::string path = o.input.empty() ? lowerlimb::default_forward_case_path() : o.input;
  const studies::ForwardSensitivityResult result =
      studies::run_forward_sensitivity_study(path, options);
  studies::write_forward_sensitivity_outputs(result, o.output, o.plots, figure);
  if (o.quiet) return;
  std::cout << "jointload study forward-sensitivity: " << result.samples.rows() << " samples of "
            << result.inputs.size() << " inputs, " << seconds_text(result.seconds) << " on "
            << result.threads << " thread" << (result.threads == 1 ? "" : "s") << " -> " << o.output
            << '\n';
  for (std::size_t c = 0; c < result.output_names.size(); ++c)
    print_ranking(result.output_names[c], result.distributions[c], result.rankings[c],
                  result.inputs, 3);
}

void setup(CLI::App& command) {
  command.require_subcommand(1);

  auto compare = std::make_shared<CompareOptions>();
  CLI::App* c = command.add_subcommand(
      "compare", "normal-vs-TKA style group comparison of a metric (Outten 2005 3.2, Fig 3.13)");
  c->add_option("cohort", compare->input,
                "cohort YAML (default: the bundled Outten 2005 normal vs TKA cohort)");
  c->add_option("--metric", compare->metric,
                "loads column whose maximum per subject is compared (default: the cohort's, "
                "tf_axial_bw)");
  c->add_flag("--spm", compare->spm,
              "also compare whole curves: SPM two-sample t (ANOVA F for 3+ groups) with random "
              "field theory over a common flexion grid, checked by a permutation test");
  c->add_option("--spm-nodes", compare->spm_nodes, "nodes of the common flexion grid (default 101)")
      ->check(CLI::Range(2, 100000));
  c->add_option("--alpha", compare->alpha, "SPM family-wise error rate (default 0.05)")
      ->check(CLI::Range(1e-6, 0.5));
  c->add_option("--permutations", compare->permutations,
                "permutation test: at most this many relabellings; all when there are fewer "
                "(default 10000)")
      ->check(CLI::Range(100, 100000000));
  c->add_option("--seed", compare->seed, "permutation test seed (default 1)");
  add_common(*c, *compare, true);
  c->footer(
      "Writes subjects.csv, stats.yaml (jointload stats keys), cohort_box and cohort_curves "
      "figures\nand report.md; with --spm also curves_METRIC.csv (subject x node matrix), "
      "spm.yaml and\nthe spm_METRIC and spm_METRIC_permutation figures.");
  c->callback([compare] { run_compare(*compare); });

  auto rollback = std::make_shared<RollbackCliOptions>();
  CLI::App* r = command.add_subcommand(
      "rollback", "femoral rollback what-if sweep (Outten 2005 2.2.2 / 3.3, Table 3.1)");
  r->add_option("subject", rollback->input,
                "subject YAML with a registration table (default: the bundled sample TKA subject)");
  r->add_option("--translations", rollback->translations,
                "overall contact AP translations, 100 minus 0 deg, mm, + anterior (default "
                "+6,+4,+2,0,-4,-6); write --translations=-4,... for a list starting with '-'");
  r->add_option("--femur-shift", rollback->femur_shifts,
                "posterior femur shifts (femur_pos AP) in mm, + posterior, or none (default "
                "-4,-2,+2,+4)");
  r->add_option("--parameters", rollback->parameters,
                "parameter YAML deep-merged over the bundled defaults");
  add_common(*r, *rollback, true);
  r->footer(
      "Writes rollback.csv (Table 3.1 equivalent), femur_shift.csv, Figs 2.14 and 3.14-3.16, the\n"
      "load curves per translation and report.md.");
  r->callback([rollback] { run_rollback(*rollback); });

  auto sample = std::make_shared<SampleCliOptions>();
  CLI::App* s = command.add_subcommand(
      "sample", "every load of one subject with Figs 3.4-3.12 (Outten 2005 3.1)");
  s->add_option("subject", sample->input,
                "subject YAML (default: the bundled sample normal subject)");
  s->add_option("--parameters", sample->parameters,
                "parameter YAML deep-merged over the bundled defaults");
  add_common(*s, *sample, false);
  s->footer("Writes loads.csv, loads.sto, summary.yaml, the figures and report.md.");
  s->callback([sample] { run_sample(*sample); });

  auto sensitivity = std::make_shared<SensitivityCliOptions>();
  sensitivity->frames = 51;
  CLI::App* m = command.add_subcommand(
      "sensitivity",
      "Monte Carlo sensitivity of the inverse model to attachments, stiffnesses, reference "
      "strains, contacts, patellar angles and segment parameters");
  m->add_option("subject", sensitivity->input,
                "subject YAML (default: the bundled sample normal subject)");
  m->add_option("--samples", sensitivity->samples, "Monte Carlo samples (default 1000)")
      ->check(CLI::Range(3, 10000000));
  m->add_option(
      "--distributions", sensitivity->distributions,
      "input distributions YAML (default: the bundled data/sensitivity/outten2005_inputs.yaml, "
      "whose header describes the format, the input names and their units)");
  m->add_option("--seed", sensitivity->seed,
                "random seed (default 1); same result for any --threads");
  m->add_option("--parameters", sensitivity->parameters,
                "parameter YAML deep-merged over the bundled defaults");
  add_common(*m, *sensitivity, true);
  m->footer(
      "Writes samples.csv, peaks.yaml (peak distributions, standardised\n"
      "regression ranking of the inputs), sensitivity_bands and tornado_* figures and report.md.");
  m->callback([sensitivity] { run_sensitivity(*sensitivity); });

  auto forward = std::make_shared<ForwardSensitivityCliOptions>();
  CLI::App* f = command.add_subcommand(
      "forward-sensitivity",
      "Monte Carlo sensitivity of Engin's 2-D forward knee model to ligament attachments, initial "
      "strains and stiffnesses (the report's p. 133)");
  f->add_option("case", forward->input,
                "forward case YAML (default: the bundled data/forward/default_case.yaml)");
  f->add_option("--samples", forward->samples, "Monte Carlo samples (default 1000)")
      ->check(CLI::Range(3, 10000000));
  f->add_option("--distributions", forward->distributions,
                "input distributions YAML (default: the bundled "
                "data/sensitivity/engin1982_forward_inputs.yaml, whose header describes the "
                "format). Names are the case's fields: model.ligaments.L.tibia.0|1 and "
                ".femur.0|1 (mm), model.ligaments.L.initial_strain (percentage points), "
                "model.ligaments.L.stiffness_N_per_m2, model.tibia_mass_kg, "
                "model.tibia_inertia_kgm2, load.amplitude_N, load.duration_s (percent), "
                "initial_contact.femur_x_m|tibia_x_m (mm); L = MC, LC, AC, PC");
  f->add_option("--seed", forward->seed, "random seed (default 1); same result for any --threads");
  f->add_option("--nodes", forward->nodes,
                "time nodes of the percentile bands, from 0 to the earliest end of any sample "
                "(default 101)")
      ->check(CLI::Range(2, 100000));
  add_common(*f, *forward, true, false);
  f->footer(
      "Writes samples.csv (inputs and outputs per sample: turning time, maximum extension, peak\n"
      "contact and ligament forces), bands.csv, peaks.yaml (distributions, standardised\n"
      "regression ranking of the inputs), forward_sensitivity_bands and tornado_* figures and\n"
      "report.md.");
  f->callback([forward] { run_forward_sensitivity(*forward); });
}

const bool registered = register_command(
    "study",
    "studies: normal vs TKA comparison, rollback what-if sweep, sample-subject report, Monte Carlo "
    "sensitivity of the inverse and the forward model",
    50, &setup);

}  // namespace
}  // namespace jointload::app
