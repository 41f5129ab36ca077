#include "report/forward_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "common/error.hpp"

namespace jointload::report {

namespace {

struct ForwardColumns {
  std::vector<double> t, flexion, xc_mm, xpc_mm, contact, energy_internal, work_external;
  std::vector<std::vector<double>> ligaments;  // MC, LC, AC, PC
};

const char* const kLigamentNames[] = {"MC", "LC", "AC", "PC"};

std::vector<double> column(const NumericTable& table, const std::string& name, double scale = 1.0) {
  try {
    std::vector<double> values = table.column(name);
    for (double& v : values) v *= scale;
    return values;
  } catch (const InputError&) {
    throw std::invalid_argument("forward result table has no column '" + name + "'");
  }
}

ForwardColumns read_columns(const NumericTable& results) {
  if (results.rows.empty()) throw std::invalid_argument("forward result table has no rows");
  ForwardColumns c;
  c.t = column(results, "t_s");
  c.flexion = column(results, "flexion_deg");
  c.xc_mm = column(results, "xc_m", 1e3);
  c.xpc_mm = column(results, "xpc_m", 1e3);
  c.contact = column(results, "contact_N");
  for (const char* name : kLigamentNames)
    c.ligaments.push_back(column(results, std::string("lig_") + name + "_N"));
  c.energy_internal = column(results, "energy_internal_J");
  c.work_external = column(results, "work_external_J");
  return c;
}

constexpr const char* kTime = "Time (s)";
constexpr const char* kFlexion = "Flexion angle (°)";

double peak(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double lowest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

std::vector<plot::WrittenFigure> write_forward_figures(const NumericTable& results,
                                                       const std::filesystem::path& folder,
                                                       const plot::FigureOptions& options) {
  const ForwardColumns c = read_columns(results);
  std::vector<plot::WrittenFigure> written;

  plot::LineFigure ligaments;
  ligaments.title = "Ligament forces";
  ligaments.caption =
      "Tension in the four ligament springs, F = k (L - l)^{2} for L > l (l: length at t = 0). "
      "MC, LC: medial, lateral collateral; AC, PC: anterior, posterior cruciate.";
  ligaments.panel_columns = 2;
  for (const auto& [x, x_label] : {std::pair(&c.t, kTime), std::pair(&c.flexion, kFlexion)}) {
    plot::Panel& p = ligaments.add_panel(x_label, "Force (N)");
    for (std::size_t k = 0; k < c.ligaments.size(); ++k)
      p.add_series(kLigamentNames[k], *x, c.ligaments[k]);
  }
  written.push_back(plot::write_figure(ligaments, folder / "forward_ligament_forces", options));

  plot::LineFigure contact;
  contact.title = "Tibiofemoral contact force";
  contact.caption =
      "Normal contact force N on the tibia along the femoral surface normal. The contact is "
      "bilateral as in the report: N < 0 means the surfaces pull on each other.";
  contact.panel_columns = 2;
  for (const auto& [x, x_label] : {std::pair(&c.t, kTime), std::pair(&c.flexion, kFlexion)}) {
    plot::Panel& p = contact.add_panel(x_label, "Force (N)");
    p.add_series("N", *x, c.contact);
    p.zero_line = true;
    p.legend = false;
  }
  written.push_back(plot::write_figure(contact, folder / "forward_contact_force", options));

  plot::LineFigure points;
  points.title = "Contact points";
  points.caption =
      "x_{c}: contact point on the femoral profile, along the fixed femoral x axis; x'_{c}: "
      "contact "
      "point on the tibial plateau, along the tibial x' axis (origin at the tibial centre of "
      "mass). A change of slope marks the change from sliding to rolling. Flexion = α - 180°.";
  plot::Panel& pp = points.add_panel(kFlexion, "Contact point (mm)");
  pp.add_series("x_{c} (femur)", c.flexion, c.xc_mm);
  pp.add_series("x'_{c} (tibia)", c.flexion, c.xpc_mm);
  written.push_back(plot::write_figure(points, folder / "forward_contact_points", options));

  plot::LineFigure energy;
  energy.title = "Energy balance";
  energy.caption =
      "Internal: ligament strain energy k (L - l)^{3}/3 plus kinetic energy of the tibia; "
      "external: work of the applied force. They should agree (lower panel: the difference).";
  plot::Panel& pe = energy.add_panel(kTime, "Energy (J)");
  pe.add_series("internal", c.t, c.energy_internal);
  pe.add_series("external work", c.t, c.work_external);
  std::vector<double> difference;
  for (std::size_t i = 0; i < c.t.size(); ++i)
    difference.push_back(c.energy_internal[i] - c.work_external[i]);
  plot::Panel& pd = energy.add_panel(kTime, "Internal - external (J)");
  pd.add_series("difference", c.t, difference);
  pd.zero_line = true;
  pd.legend = false;
  written.push_back(plot::write_figure(energy, folder / "forward_energy", options));
  return written;
}

void add_forward_key_numbers(RunReport& report, const NumericTable& results) {
  const ForwardColumns c = read_columns(results);
  for (std::size_t k = 0; k < c.ligaments.size(); ++k)
    report.add_key_number(std::string("Peak ") + kLigamentNames[k] + " force", peak(c.ligaments[k]),
                          "N", k == 2 ? "E&M 1982: AC carries much more than the collaterals" : "");
  report.add_key_number("Minimum contact force", lowest(c.contact), "N",
                        "bilateral contact; may dip below 0 before the springs engage");
  report.add_key_number("Peak contact force", peak(c.contact), "N",
                        "E&M 1982: comparable to the ligament forces");
  report.add_key_number("Flexion at start", c.flexion.front(), "deg", "E&M 1982: 54.79 deg");
  report.add_key_number("Smallest flexion", lowest(c.flexion), "deg",
                        "negative: hyperextension (report allows up to 6 deg)");
  double mismatch = 0.0;
  for (std::size_t i = 0; i < c.t.size(); ++i)
    mismatch = std::max(mismatch, std::abs(c.energy_internal[i] - c.work_external[i]));
  report.add_key_number("Largest |internal - external| energy", mismatch, "J",
                        "E&M 1982 Figs 51-54: agree except late in the motion");
  report.add_key_number("Duration", c.t.back() - c.t.front(), "s");
}

plot::WrittenFigure write_sweep_figure(const lowerlimb::ForwardSweep& sweep,
                                       const std::filesystem::path& folder,
                                       const plot::FigureOptions& options) {
  if (sweep.entries.empty()) throw std::invalid_argument("forward sweep figure: no pulses");
  plot::LineFigure figure;
  figure.title = "Turning time of the pulse responses";
  figure.caption =
      "Time of maximum extension (the turning point of the flexion angle) after a pulse of the "
      "given amplitude, one line per pulse duration; Engin & Moeinzadeh (1982) Figs 49-52. A gap: "
      "that pulse ended by another stop rule.";
  figure.panel_columns = 2;
  for (const lowerlimb::PulseShape shape :
       {lowerlimb::PulseShape::Rectangular, lowerlimb::PulseShape::DecayingSine}) {
    std::vector<double> durations;
    for (const auto& e : sweep.entries)
      if (e.shape == shape &&
          std::find(durations.begin(), durations.end(), e.duration_s) == durations.end())
        durations.push_back(e.duration_s);
    if (durations.empty()) continue;
    std::sort(durations.begin(), durations.end());
    plot::Panel& panel =
        figure.add_panel("Pulse amplitude (N)", "Turning time (s)",
                         shape == lowerlimb::PulseShape::Rectangular ? "Rectangular pulses"
                                                                     : "Decaying-sine pulses");
    for (const double duration : durations) {
      std::vector<std::pair<double, double>> points;
      for (const auto& e : sweep.entries)
        if (e.shape == shape && e.duration_s == duration)
          points.emplace_back(e.amplitude_N, e.summary.turning_time_s);  // NaN: no turning point
      std::sort(points.begin(), points.end());
      std::vector<double> x, y;
      for (const auto& [a, t] : points) {
        x.push_back(a);
        y.push_back(t);
      }
      plot::SeriesStyle style;
      style.markers = true;
      panel.add_series(format_significant(duration, 3) + " s pulse", x, y, style);
    }
  }
  return plot::write_figure(figure, folder / "forward_sweep_turning_times", options);
}

}  // namespace jointload::report
