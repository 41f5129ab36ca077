// `jointload elbow [MODEL.yaml] --specimen 1|2|3 -o OUT`: Rahman 2013's multibody elbow in the
// dynamic tester (upperlimb/elbow_run.hpp) for one specimen -> OUT/elbow.csv, elbow.sto (OpenSim),
// figures, report.md. Everything is computed before any file is written; the files are staged and
// put in place as one set (common/output_folder.hpp).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "app/figure_options.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "plot/figures.hpp"
#include "report/report.hpp"
#include "stats/statistics.hpp"
#include "upperlimb/elbow_description.hpp"
#include "upperlimb/elbow_model.hpp"
#include "upperlimb/elbow_run.hpp"

namespace jointload::app {
namespace {

constexpr double kDeg = 180.0 / M_PI;

struct ElbowOptions {
  std::string model_path;
  std::string out_dir;
  int specimen = 1;
  bool no_wrapping = false;
  bool linear_ligaments = false;
  bool plots = true;
  bool quiet = false;
  bool variants = false;
  FigureCommandOptions figure;
};

const std::vector<std::string> kKinematicColumns = {"ulna_x_mm",
                                                    "ulna_y_mm",
                                                    "ulna_z_mm",
                                                    "ulna_internal_external_deg",
                                                    "ulna_adduction_abduction_deg",
                                                    "ulna_flexion_deg",
                                                    "radius_x_mm",
                                                    "radius_y_mm",
                                                    "radius_z_mm",
                                                    "radius_internal_external_deg",
                                                    "radius_adduction_abduction_deg",
                                                    "radius_flexion_deg"};

std::string column_name(const std::string& element) {
  std::string out;
  for (char c : element) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += c;
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out + "_N";
}

NumericTable result_table(const upperlimb::ElbowModel& model, const upperlimb::ElbowRun& run) {
  NumericTable t;
  t.columns = {"t_s", "top_ram_mm", "bottom_ram_rotation_deg"};
  t.columns.insert(t.columns.end(), kKinematicColumns.begin(), kKinematicColumns.end());
  t.columns.push_back("top_ram_force_N");
  t.columns.push_back("bottom_ram_torque_N_m");
  for (const upperlimb::ElbowElement& e : model.elements) t.columns.push_back(column_name(e.name));
  for (const char* c :
       {"kinetic_J", "gravity_J", "stored_J", "dissipated_J", "ram_work_J", "books_error_J"})
    t.columns.push_back(c);
  for (const upperlimb::ElbowSample& s : run.samples) {
    std::vector<double> row = {s.t,
                               s.ram_m * 1e3,
                               s.rotation_rad * kDeg,
                               s.ulna_translation.x() * 1e3,
                               s.ulna_translation.y() * 1e3,
                               s.ulna_translation.z() * 1e3,
                               s.ulna_angles.x() * kDeg,
                               s.ulna_angles.y() * kDeg,
                               s.ulna_angles.z() * kDeg,
                               s.radius_translation.x() * 1e3,
                               s.radius_translation.y() * 1e3,
                               s.radius_translation.z() * 1e3,
                               s.radius_angles.x() * kDeg,
                               s.radius_angles.y() * kDeg,
                               s.radius_angles.z() * kDeg,
                               s.ram_force_N,
                               s.ram_torque_N_m};
    for (double v : s.element_N) row.push_back(v);
    for (double v :
         {s.kinetic_J, s.gravity_J, s.stored_J, s.dissipated_J, s.ram_work_J, s.books_error_J()})
      row.push_back(v);
    t.add_row(std::move(row));
  }
  return t;
}

std::vector<plot::WrittenFigure> write_figures(const upperlimb::ElbowModel& model,
                                               const NumericTable& t,
                                               const std::filesystem::path& out,
                                               const plot::FigureOptions& format) {
  std::vector<plot::WrittenFigure> written;
  const std::vector<double> time = t.column("t_s");
  const std::string specimen = "specimen " + std::to_string(model.specimen);
  plot::LineFigure kin;
  kin.title = "Rahman 2013 elbow in the tester, " + specimen + " (" + model.variant.label() + ")";
  kin.caption =
      "Ulna and radius relative to the humerus (Rahman 3.2 frames; body-fixed 1-2-3 angles: "
      "internal-external, adduction-abduction, flexion). Dashed: Table 3.2 flexion range. "
      "Reconstructed geometry (see the model file).";
  kin.panel_columns = 2;
  {
    plot::Panel& flex = kin.add_panel("Time (s)", "Angle (deg)", "Flexion");
    flex.add_series("ulna", time, t.column("ulna_flexion_deg"));
    flex.add_series("radius", time, t.column("radius_flexion_deg"));
    flex.add_horizontal_line(model.flexion_min * kDeg, "Table 3.2 min");
    flex.add_horizontal_line(model.flexion_max * kDeg, "Table 3.2 max");
  }
  {
    plot::Panel& rot = kin.add_panel("Time (s)", "Angle (deg)", "I-E and AD-AB");
    rot.add_series("ulna I-E", time, t.column("ulna_internal_external_deg"));
    rot.add_series("ulna AD-AB", time, t.column("ulna_adduction_abduction_deg"));
    rot.add_series("radius I-E", time, t.column("radius_internal_external_deg"));
    rot.add_series("radius AD-AB", time, t.column("radius_adduction_abduction_deg"));
  }
  {
    plot::Panel& tr = kin.add_panel("Time (s)", "Translation (mm)", "Ulna origin in humerus axes");
    tr.add_series("x", time, t.column("ulna_x_mm"));
    tr.add_series("y", time, t.column("ulna_y_mm"));
    tr.add_series("z", time, t.column("ulna_z_mm"));
  }
  plot::Panel& rr = kin.add_panel("Time (s)", "Translation (mm)", "Radius origin in humerus axes");
  rr.add_series("x", time, t.column("radius_x_mm"));
  rr.add_series("y", time, t.column("radius_y_mm"));
  rr.add_series("z", time, t.column("radius_z_mm"));
  written.push_back(plot::write_figure(kin, out / "elbow_kinematics", format));

  plot::LineFigure forces;
  forces.title = "Elbow forces, " + specimen;
  forces.caption =
      "Triceps tension (Rahman: peak about 33 N), ligament bundle tensions and the "
      "normal forces of the cartilage contacts.";
  forces.panel_columns = 1;
  {
    plot::Panel& tri = forces.add_panel("Time (s)", "Force (N)", "Triceps and rams");
    tri.add_series("triceps", time, t.column("triceps_N"));
    tri.add_series("top ram", time, t.column("top_ram_force_N"));
    tri.zero_line = true;
  }
  {
    plot::Panel& lig = forces.add_panel("Time (s)", "Force (N)", "Ligament bundles");
    for (const upperlimb::ElbowElement& e : model.elements)
      if (e.role == upperlimb::ElementRole::kLigament)
        lig.add_series(e.name, time, t.column(column_name(e.name)));
    lig.legend = false;
  }
  {  // (add_panel may move earlier panels: fill each before the next is added)
    plot::Panel& con = forces.add_panel("Time (s)", "Force (N)", "Cartilage contacts");
    for (const upperlimb::ElbowElement& e : model.elements)
      if (e.role == upperlimb::ElementRole::kCartilageContact)
        con.add_series(e.name.substr(0, e.name.find(" (")), time, t.column(column_name(e.name)));
  }
  written.push_back(plot::write_figure(forces, out / "elbow_forces", format));

  plot::LineFigure energy;
  energy.title = "Energy books, " + specimen;
  energy.caption =
      "Since the start of the ram motion: work of the rams = kinetic + gravity + "
      "stored (ligaments, springs, contacts) + dissipated (damping).";
  plot::Panel& e = energy.add_panel("Time (s)", "Energy (J)");
  e.add_series("ram work", time, t.column("ram_work_J"));
  e.add_series("kinetic", time, t.column("kinetic_J"));
  e.add_series("gravity", time, t.column("gravity_J"));
  e.add_series("stored", time, t.column("stored_J"));
  e.add_series("dissipated", time, t.column("dissipated_J"));
  e.add_series("books error", time, t.column("books_error_J"));
  e.zero_line = true;
  written.push_back(plot::write_figure(energy, out / "elbow_energy", format));
  return written;
}

// --variants: Rahman's model variants (wrapping on/off, toe region on/off) for the three
// specimens. Rahman ran a one-way ANOVA on the RMS errors of the variants against the experiment;
// without the experimental traces the response here is each kinematic component's peak-to-peak
// range over the cycle (12 components x 3 specimens per variant, pooled as Rahman pooled his RMS
// errors), and the RMS difference of each variant from the full model is written as the effect
// size.
void run_variants(const ElbowOptions& o, const std::string& model_path,
                  const upperlimb::ElbowDescription& description) {
  OutputFolder folder(o.out_dir);
  folder.protect_input(model_path);
  const std::filesystem::path& out = folder.staging();
  const std::vector<upperlimb::ElbowVariant> variants = {
      {true, true}, {false, true}, {true, false}, {false, false}};
  NumericTable table;
  table.columns = {"variant", "specimen", "component", "range", "rms_difference_from_full"};
  stats::Groups ranges(variants.size());
  std::vector<double> worst_difference(variants.size(), 0.0);
  std::vector<std::string> failures;
  for (int specimen = 1; specimen <= 3; ++specimen) {
    std::vector<std::optional<NumericTable>> tables;
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const upperlimb::ElbowModel model =
          upperlimb::build_elbow_model(description, specimen, variants[v]);
      try {  // a run that does not converge is reported and left out, not hidden
        tables.push_back(result_table(model, upperlimb::run_elbow_protocol(model)));
      } catch (const NumericalError& e) {
        tables.emplace_back();
        failures.push_back(e.what());
      }
      if (!o.quiet)
        std::cerr << "elbow --variants: specimen " << specimen << ", " << variants[v].label()
                  << (tables.back() ? " done" : " FAILED") << "\n";
    }
    if (!tables[0]) continue;  // no full model to compare with
    for (std::size_t v = 0; v < variants.size(); ++v) {
      if (!tables[v]) continue;
      for (std::size_t c = 0; c < kKinematicColumns.size(); ++c) {
        const std::vector<double> x = tables[v]->column(kKinematicColumns[c]);
        const std::vector<double> full = tables[0]->column(kKinematicColumns[c]);
        const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
        double sum = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) sum += (x[i] - full[i]) * (x[i] - full[i]);
        const double rms = std::sqrt(sum / static_cast<double>(x.size()));
        ranges[v].push_back(*hi - *lo);
        worst_difference[v] = std::max(worst_difference[v], rms);
        table.add_row({static_cast<double>(v), static_cast<double>(specimen),
                       static_cast<double>(c), *hi - *lo, rms});
      }
    }
  }
  for (const auto& group : ranges)
    if (group.empty())
      throw NumericalError("elbow --variants: a variant failed for every specimen");
  require_finite(table, "elbow variants");
  write_csv(out / "variants.csv", table);
  const stats::FTest wrapping = stats::one_way_anova({ranges[0], ranges[1]});
  const stats::FTest toe = stats::one_way_anova({ranges[0], ranges[2]});
  const stats::FTest all = stats::one_way_anova(ranges);
  report::RunReport rr("jointload elbow --variants: wrapping and toe region (Rahman 2013 ANOVA)");
  rr.add_input(model_path, "elbow model description (reconstructed geometry)");
  for (std::size_t v = 0; v < variants.size(); ++v)
    rr.add_parameter("variant " + std::to_string(v), variants[v].label());
  rr.add_key_number("ANOVA wrapping on vs off: p", wrapping.p, "",
                    "Rahman: p > 0.05 (not significant)");
  rr.add_key_number("ANOVA toe region vs linear: p", toe.p, "", "Rahman: p > 0.05");
  rr.add_key_number("ANOVA all four variants: p", all.p, "");
  for (std::size_t v = 1; v < variants.size(); ++v)
    rr.add_key_number("Largest RMS difference from the full model, " + variants[v].label(),
                      worst_difference[v], "mm or deg");
  rr.add_note(
      "Response: the peak-to-peak range of each of the 12 kinematic components (ulna and radius "
      "translations in mm and 1-2-3 rotations in deg) over the cycle, 3 specimens, pooled per "
      "variant (Rahman pooled RMS errors against the experiment, whose traces are not available "
      "here). variants.csv: variant (index above), specimen, component (index into: " +
      [] {
        std::string names;
        for (const std::string& c : kKinematicColumns) names += (names.empty() ? "" : ", ") + c;
        return names;
      }() +
      "), range, RMS difference from the full model over the cycle.");
  for (const std::string& f : failures)
    rr.add_note("Did not converge (left out of the ANOVA): " + f);
  rr.add_output(out / "variants.csv", "ranges and differences per variant, specimen, component");
  rr.write(out);
  folder.commit();
  if (!o.quiet)
    std::cout << "ANOVA p: wrapping " << format_significant(wrapping.p, 4) << ", toe region "
              << format_significant(toe.p, 4) << ", all variants " << format_significant(all.p, 4)
              << '\n';
}

void run(const ElbowOptions& o) {
  const std::string model_path = o.model_path.empty()
                                     ? (data_dir() / "models" / "elbow_rahman2013.yaml").string()
                                     : o.model_path;
  const upperlimb::ElbowDescription description = upperlimb::read_elbow_description(model_path);
  const plot::FigureOptions format = figure_options(o.figure);  // checked before the run
  if (o.variants) {
    run_variants(o, model_path, description);
    return;
  }
  upperlimb::ElbowVariant variant;
  variant.wrapping = !o.no_wrapping;
  variant.toe_region = !o.linear_ligaments;
  const upperlimb::ElbowModel model =
      upperlimb::build_elbow_model(description, o.specimen, variant);
  OutputFolder folder(o.out_dir);
  folder.protect_input(model_path);
  const std::filesystem::path& out = folder.staging();
  const upperlimb::ElbowRun result = upperlimb::run_elbow_protocol(model);
  const NumericTable table = result_table(model, result);
  require_finite(table, "elbow");
  write_csv_and_sto(out / "elbow.csv", out / "elbow.sto", table, "jointload elbow", "t_s", true);

  const std::vector<double> flexion = table.column("ulna_flexion_deg");
  const std::vector<double> triceps = table.column("triceps_N");
  const auto [fmin, fmax] = std::minmax_element(flexion.begin(), flexion.end());
  const double triceps_peak = *std::max_element(triceps.begin(), triceps.end());
  const double work = table.rows.back()[table.columns.size() - 2];
  report::RunReport rr("jointload elbow: Rahman 2013 multibody elbow, specimen " +
                       std::to_string(o.specimen) + " (" + variant.label() + ")");
  rr.add_input(model_path, "elbow model description (reconstructed geometry)");
  rr.add_parameter("specimen", std::to_string(o.specimen));
  rr.add_parameter("variant", variant.label());
  rr.add_parameter("time_step_s", format_number(model.time_step_s));
  rr.add_parameter("period_s", format_number(model.period_s));
  rr.add_key_number("Initial flexion", flexion.front(), "deg",
                    "Table 3.2: " + format_significant(model.initial_flexion * kDeg, 4) + " deg");
  rr.add_key_number("Minimum flexion", *fmin, "deg",
                    "Table 3.2: " + format_significant(model.flexion_min * kDeg, 4) + " deg");
  rr.add_key_number("Maximum flexion", *fmax, "deg",
                    "Table 3.2: " + format_significant(model.flexion_max * kDeg, 4) + " deg");
  rr.add_key_number("Peak triceps force", triceps_peak, "N",
                    "Rahman Fig. 4.13: about 33 N (specimen 1)");
  rr.add_key_number("Work of the rams over the cycle", work, "J");
  rr.add_key_number("Largest energy-books error", result.worst_books_error_J, "J",
                    "of " + format_significant(result.ram_throughput_J, 4) +
                        " J ram energy throughput (integral of |power|)");
  rr.add_key_number("Books error / throughput",
                    100.0 * result.worst_books_error_J / result.ram_throughput_J, "%",
                    "target: within 0.5 %");
  rr.add_note(
      "Geometry reconstructed (no bone shapes or attachment coordinates in the documents): see "
      "the header of the model file. With Rahman's 0.2 N/mm triceps spring and the triceps "
      "excursion of this geometry, the triceps force stays far below Rahman's ~33 N unless the "
      "model file gives it an initial tension (triceps.initial_tension_N).");
  if (o.plots)
    for (const auto& f : write_figures(model, table, out, format)) rr.add_figure(f);
  rr.add_output(out / "elbow.csv", "kinematics, forces and energy books per time step");
  rr.add_output(out / "elbow.sto", "the same table for OpenSim");
  rr.write(out);
  folder.commit();
  if (!o.quiet) std::cout << (folder.destination() / "elbow.csv").string() << '\n';
}

void setup(CLI::App& command) {
  auto options = std::make_shared<ElbowOptions>();
  command.add_option("model", options->model_path,
                     "elbow model YAML (default: the bundled data/models/elbow_rahman2013.yaml, "
                     "reconstructed geometry)");
  command
      .add_option("--specimen", options->specimen,
                  "cadaver specimen 1, 2 or 3 (Table 3.3 ligaments, Table 3.2 start flexion)")
      ->check(CLI::Range(1, 3));
  command
      .add_option("-o,--output", options->out_dir,
                  "output folder: elbow.csv, elbow.sto (OpenSim), figures, report.md (created; "
                  "an earlier jointload result there is replaced as a whole)")
      ->required();
  command.add_flag("--no-wrapping", options->no_wrapping,
                   "straight ligament paths (Rahman's non-wrapping variant)");
  command.add_flag("--linear-ligaments", options->linear_ligaments,
                   "no toe region: eps_l = 3e-11 (Rahman's linear-ligament variant)");
  command.add_flag("--plots,!--no-plots", options->plots,
                   "write the figures (PNG + SVG unless --figure-formats, numbers as CSV; default "
                   "on)");
  add_figure_options(command, options->figure);
  command.add_flag("--variants", options->variants,
                   "run the four variants (wrapping on/off x toe region on/off) for all three "
                   "specimens and the one-way ANOVA of Rahman 4 -> OUT/variants.csv, report.md");
  command.add_flag("-q,--quiet", options->quiet, "print nothing but errors");
  command.callback([options] { run(*options); });
}

const bool registered = register_command(
    "elbow", "Rahman 2013 multibody elbow in the dynamic tester (forward dynamics, one ram cycle)",
    45, &setup);

}  // namespace
}  // namespace jointload::app
