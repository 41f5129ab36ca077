#include "report/forward3d_figures.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/error.hpp"

namespace jointload::report {
namespace {

std::vector<double> column(const NumericTable& table, const std::string& name, double scale = 1.0) {
  try {
    std::vector<double> values = table.column(name);
    for (double& v : values) v *= scale;
    return values;
  } catch (const InputError&) {
    throw std::invalid_argument("forward3d result table has no column '" + name + "'");
  }
}

constexpr const char* kTime = "Time (s)";

}  // namespace

std::vector<plot::WrittenFigure> write_forward3d_figures(const NumericTable& results,
                                                         const std::filesystem::path& folder,
                                                         const plot::FigureOptions& options) {
  if (results.rows.empty()) throw std::invalid_argument("forward3d result table has no rows");
  const std::vector<double> t = column(results, "t_s");
  std::vector<plot::WrittenFigure> written;

  plot::LineFigure motion;
  motion.title = "Six-degree-of-freedom motion of the tibia";
  motion.caption =
      "Left: the tibial centre of mass in the femur frame (x posterior, y distal, z medial), "
      "change from the start. Right: flexion, varus and internal rotation (body-fixed z-x-y "
      "angles of the tibia from the femur).";
  motion.panel_columns = 2;
  plot::Panel& translations = motion.add_panel(kTime, "Translation from the start (mm)");
  for (const char* axis : {"x", "y", "z"}) {
    std::vector<double> v = column(results, std::string("tibia_") + axis + "_m", 1e3);
    const double v0 = v.front();
    for (double& value : v) value -= v0;
    translations.add_series(std::string(axis) + "_{0}", t, v);
  }
  plot::Panel& angles = motion.add_panel(kTime, "Angle (°)");
  angles.add_series("flexion", t, column(results, "flexion_deg"));
  angles.add_series("varus", t, column(results, "varus_deg"));
  angles.add_series("internal rotation", t, column(results, "internal_rotation_deg"));
  written.push_back(plot::write_figure(motion, folder / "forward3d_motion", options));

  plot::LineFigure contact;
  contact.title = "Medial and lateral contact forces";
  contact.caption =
      "Normal force of each condyle on its plateau (rigid, frictionless). Bilateral contact: a "
      "negative force pulls; with unilateral contact a released condyle carries 0.";
  plot::Panel& pc = contact.add_panel(kTime, "Force (N)");
  pc.add_series("medial", t, column(results, "medial_contact_N"));
  pc.add_series("lateral", t, column(results, "lateral_contact_N"));
  pc.zero_line = true;
  written.push_back(plot::write_figure(contact, folder / "forward3d_contact_forces", options));

  plot::LineFigure ligaments;
  ligaments.title = "Ligament bundle forces";
  ligaments.caption = "Tension of every bundle, F = k eps^{2} for eps > 0 (Outten 2005).";
  plot::Panel& pl = ligaments.add_panel(kTime, "Force (N)");
  for (const std::string& name : results.columns)
    if (name.rfind("lig_", 0) == 0)
      pl.add_series(name.substr(4, name.size() - 6), t, column(results, name));
  written.push_back(plot::write_figure(ligaments, folder / "forward3d_ligament_forces", options));

  plot::LineFigure energy;
  energy.title = "Energy balance";
  energy.caption =
      "Internal: kinetic plus ligament strain energy, change from the start; external: work of "
      "the pulse (lower panel: internal + lost at impacts - external).";
  const std::vector<double> kinetic = column(results, "kinetic_J"),
                            elastic = column(results, "elastic_J"),
                            work = column(results, "work_J"),
                            balance = column(results, "energy_balance_J");
  std::vector<double> internal;
  for (std::size_t i = 0; i < t.size(); ++i)
    internal.push_back(kinetic[i] + elastic[i] - kinetic.front() - elastic.front());
  plot::Panel& pe = energy.add_panel(kTime, "Energy (J)");
  pe.add_series("internal", t, internal);
  pe.add_series("external work", t, work);
  plot::Panel& pd = energy.add_panel(kTime, "Balance (J)");
  pd.add_series("balance", t, balance);
  pd.zero_line = true;
  pd.legend = false;
  written.push_back(plot::write_figure(energy, folder / "forward3d_energy", options));
  return written;
}

void add_forward3d_key_numbers(RunReport& report, const lowerlimb::Knee3dRun& run) {
  const lowerlimb::Knee3dSummary& s = run.summary;
  report.add_key_number("Peak medial contact force", s.peak_contact_N[lowerlimb::kMedial], "N");
  report.add_key_number("Peak lateral contact force", s.peak_contact_N[lowerlimb::kLateral], "N");
  report.add_key_number("Minimum medial contact force", s.min_contact_N[lowerlimb::kMedial], "N",
                        "bilateral contact: negative pulls");
  report.add_key_number("Minimum lateral contact force", s.min_contact_N[lowerlimb::kLateral], "N",
                        "bilateral contact: negative pulls");
  for (std::size_t i = 0; i < run.model.ligaments.size(); ++i)
    report.add_key_number("Peak " + run.model.ligaments[i].name + " force", s.peak_ligament_N[i],
                          "N");
  report.add_key_number("Flexion at start", s.start.flexion_deg, "deg");
  report.add_key_number("Smallest flexion", s.min_flexion_deg, "deg", "negative: hyperextension");
  report.add_key_number("Largest |varus|", s.max_abs_varus_deg, "deg");
  report.add_key_number("Largest |internal rotation|", s.max_abs_internal_rotation_deg, "deg");
  report.add_key_number("Work of the pulse", s.work_J, "J");
  report.add_key_number("Largest energy balance error", s.max_drift_pct, "% of the work");
  report.add_key_number("Largest contact-equation residual", s.max_constraint_residual_m, "m");
  report.add_key_number("Duration", s.end_time_s, "s");
}

}  // namespace jointload::report
