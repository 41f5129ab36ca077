#include "report/inverse_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "report/references.hpp"

namespace jointload::report {
namespace {

namespace fs = std::filesystem;

bool has_column(const NumericTableView& loads, const std::string& name) {
  const std::vector<std::string>& columns = loads.columns();
  return std::find(columns.begin(), columns.end(), name) != columns.end();
}

std::size_t required_index(const NumericTableView& loads, const std::string& name) {
  const std::vector<std::string>& columns = loads.columns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end())
    throw std::invalid_argument("inverse loads table: missing column '" + name + "'");
  return static_cast<std::size_t>(it - columns.begin());
}

std::vector<double> required_column(const NumericTableView& loads, const std::string& name) {
  required_index(loads, name);
  return loads.column(name);
}

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Ligament bundle names of the table, from its "<bundle>_strain" columns, in table order.
std::vector<std::string> bundles(const NumericTableView& loads) {
  std::vector<std::string> out;
  for (const std::string& c : loads.columns())
    if (ends_with(c, "_strain")) out.push_back(c.substr(0, c.size() - 7));
  return out;
}

bool is_cruciate(const std::string& bundle) {
  return bundle.rfind("ACL", 0) == 0 || bundle.rfind("PCL", 0) == 0;
}

// "ACL_posterolateral" -> "ACL posterolateral" (an underscore would read as subscript markup).
std::string display_name(std::string bundle) {
  std::replace(bundle.begin(), bundle.end(), '_', ' ');
  return bundle;
}

struct Curve {
  std::string label;
  std::string column;
};

// A figure of the curves versus flexion (left panel) and versus time (right panel).
plot::LineFigure flexion_and_time_figure(const NumericTableView& loads, const std::string& title,
                                         const std::string& y_label, const std::string& caption,
                                         const std::vector<Curve>& curves) {
  const std::vector<double> flexion = required_column(loads, "flexion_deg");
  const std::vector<double> t = required_column(loads, "t");
  plot::LineFigure figure;
  figure.title = title;
  figure.caption = caption;
  figure.panel_columns = 2;
  figure.add_panel("Flexion angle (deg)", y_label, "versus flexion");
  figure.add_panel("Normalised time t (0 to 1)", y_label, "versus time");
  // References only once both panels exist (add_panel may reallocate).
  plot::Panel& by_flexion = figure.panels[0];
  plot::Panel& by_time = figure.panels[1];
  for (const Curve& c : curves) {
    const std::vector<double> y = required_column(loads, c.column);
    by_flexion.add_series(c.label, flexion, y);
    by_time.add_series(c.label, t, y);
  }
  by_flexion.zero_line = by_time.zero_line = true;
  by_time.legend = false;  // same series, same styles as the left panel
  return figure;
}

// Ligament forces are zero wherever a bundle is slack, often over most of the bend: the flexion
// panel then spans only the flexion where some bundle carries force (with a quarter of it again
// as margin, at least 10 deg), so the curves are not squeezed against the axis, and the caption
// says so. The time panel keeps the whole run.
plot::LineFigure ligament_force_figure(const NumericTableView& loads, const std::string& title,
                                       const std::string& y_label, std::string caption,
                                       const std::vector<Curve>& curves) {
  const std::size_t flexion = required_index(loads, "flexion_deg");
  std::vector<std::size_t> columns;
  for (const Curve& c : curves) columns.push_back(required_index(loads, c.column));
  double low = INFINITY, high = -INFINITY, taut_high = -INFINITY;
  for (std::size_t r = 0; r < loads.row_count(); ++r) {
    const double flexion_deg = loads.value(r, flexion);
    low = std::min(low, flexion_deg);
    high = std::max(high, flexion_deg);
    for (const std::size_t c : columns)
      if (loads.value(r, c) != 0.0) taut_high = std::max(taut_high, flexion_deg);
  }
  constexpr double kMinSpanDeg = 10.0;
  const bool zoom = taut_high >= low && high > low && taut_high - low < 0.5 * (high - low);
  if (zoom)
    caption += " Every bundle is slack (no force) beyond " + format_significant(taut_high, 3) +
               " deg of flexion; the flexion panel ends at the taut range plus a quarter.";
  plot::LineFigure figure = flexion_and_time_figure(loads, title, y_label, caption, curves);
  if (zoom)
    figure.panels[0].x_range = plot::AxisRange{
        low, std::min(high, std::max(low + kMinSpanDeg, taut_high + 0.25 * (taut_high - low)))};
  return figure;
}

struct Peak {
  double value = 0.0;  // signed value of largest magnitude
  double flexion_deg = 0.0;
};

// Read in place (a long run's columns are not copied for one number).
Peak peak_of(const NumericTableView& loads, const std::string& column) {
  const std::size_t y = required_index(loads, column);
  const std::size_t flexion = required_index(loads, "flexion_deg");
  Peak p;
  for (std::size_t i = 0; i < loads.row_count(); ++i) {
    const double value = loads.value(i, y);
    if (i == 0 || std::abs(value) > std::abs(p.value)) p = {value, loads.value(i, flexion)};
  }
  return p;
}

std::string at_flexion(double flexion_deg) {
  return "at " + std::to_string(static_cast<long>(std::lround(flexion_deg))) + " deg";
}

}  // namespace

double first_sign_change_flexion(const NumericTableView& loads, const std::string& column) {
  const std::size_t c = required_index(loads, column);
  const std::size_t f = required_index(loads, "flexion_deg");
  const std::size_t n = loads.row_count();
  std::size_t last_nonzero = n;
  for (std::size_t i = 0; i < n; ++i) {
    const double y = loads.value(i, c);
    if (y == 0.0) continue;
    if (last_nonzero < n && (y > 0.0) != (loads.value(last_nonzero, c) > 0.0)) {
      const double a = loads.value(last_nonzero, c), b = y;
      const double flexion_a = loads.value(last_nonzero, f), flexion_b = loads.value(i, f);
      return flexion_a + (flexion_b - flexion_a) * a / (a - b);
    }
    last_nonzero = i;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<plot::WrittenFigure> write_inverse_figures(const NumericTableView& loads,
                                                       const fs::path& folder,
                                                       const plot::FigureOptions& options) {
  ensure_directory(folder);
  std::vector<plot::WrittenFigure> written;
  auto add = [&](const plot::LineFigure& figure, const std::string& stem) {
    written.push_back(plot::write_figure(figure, folder / stem, options));
  };
  add(flexion_and_time_figure(
          loads, "Tibiofemoral contact forces (Outten Fig 3.4)", "Force (BW)",
          "+F_{TF-1}: posteriorly directed force on the femur by the tibia; +F_{TF-2}: axial "
          "compression along the tibial long axis; +F_{TF-3}: medially directed force on the "
          "femur.",
          {{"F_{TF-1} (AP)", "tf_ap_bw"},
           {"F_{TF-2} (axial)", "tf_axial_bw"},
           {"F_{TF-3} (ML)", "tf_ml_bw"}}),
      "fig3_4_tf_forces");
  if (has_column(loads, "tf_medial_bw")) {
    const std::vector<double> code = required_column(loads, "tf_lift_off");
    const long lifted = std::count_if(code.begin(), code.end(), [](double c) { return c != 0.0; });
    add(flexion_and_time_figure(
            loads, "Medial and lateral tibiofemoral compartment forces", "Force (BW)",
            "Two-point statics split of F_{TF-2} and T_{TF-1} (Schipplein & Andriacchi 1991): "
            "contacts at contact_medial_ml_mm / contact_lateral_ml_mm; + compressive. A negative "
            "value is where that contact would have to pull (lift-off): " +
                std::to_string(lifted) + " of " + std::to_string(code.size()) + " frames.",
            {{"medial", "tf_medial_bw"},
             {"lateral", "tf_lateral_bw"},
             {"F_{TF-2} (axial)", "tf_axial_bw"}}),
        "tf_compartments");
  }
  add(flexion_and_time_figure(
          loads, "Knee torques on the tibia by the femur (Outten Fig 3.5)", "Torque (BW m)",
          "+T_{TF-1}: valgus-inducing torque; +T_{TF-2}: torque inducing internal rotation of the "
          "tibia with respect to the femur. The flexion-extension torque is zero by assumption.",
          {{"T_{TF-1} (valgus)", "tf_torque_valgus_bwm"},
           {"T_{TF-2} (internal)", "tf_torque_internal_bwm"}}),
      "fig3_5_knee_torques");
  add(flexion_and_time_figure(
          loads, "Patellar forces (Outten Fig 3.6)", "Force (BW)",
          "F_{Q}: quadriceps, F_{PL}: patellar ligament (tension +); F_{PFn}: normal "
          "patellofemoral "
          "force (+ compressive); +F_{PFml}: medially directed force on the femur.",
          {{"F_{Q}", "quadriceps_bw"},
           {"F_{PL}", "patellar_ligament_bw"},
           {"F_{PFn}", "pf_normal_bw"},
           {"F_{PFml}", "pf_ml_bw"}}),
      "fig3_6_patellar_forces");
  add(flexion_and_time_figure(
          loads, "Hip joint forces on the femur by the pelvis (Outten Fig 3.7)", "Force (BW)",
          "Ground axes: +F_{H-1}: posteriorly directed; +F_{H-2}: downward (direction of gravity); "
          "+F_{H-3}: medially directed force on the femur.",
          {{"F_{H-1} (AP)", "hip_ap_bw"},
           {"F_{H-2} (SI)", "hip_si_bw"},
           {"F_{H-3} (ML)", "hip_ml_bw"}}),
      "fig3_7_hip_forces");
  add(flexion_and_time_figure(
          loads, "Hip torques on the femur by the pelvis (Outten Fig 3.8)", "Torque (BW m)",
          "Ground axes: +T_{H-1}: abducting the femur; +T_{H-2}: internally rotating the femur "
          "relative to the pelvis; +T_{H-3}: extending the femur relative to the pelvis.",
          {{"T_{H-1} (abduction)", "hip_torque_abduction_bwm"},
           {"T_{H-2} (internal)", "hip_torque_internal_bwm"},
           {"T_{H-3} (extension)", "hip_torque_extension_bwm"}}),
      "fig3_8_hip_torques");

  // Ligament forces in body weights like the other load figures (N when the run has no body
  // weight); the N values are loads.csv's <bundle>_N columns.
  const std::vector<std::string> all_bundles = bundles(loads);
  const bool ligaments_in_bw =
      !all_bundles.empty() && has_column(loads, all_bundles.front() + "_bw");
  const std::string force_label = ligaments_in_bw ? "Force (BW)" : "Force (N)";
  const std::string force_caption =
      std::string("Tension F = k eps^{2} for eps > 0, else 0") +
      (ligaments_in_bw ? ", in body weights (N: the _N columns of loads.csv)." : ".");
  std::vector<Curve> cruciate_strain, cruciate_force, collateral_strain, collateral_force;
  for (const std::string& b : all_bundles) {
    const std::string name = display_name(b);
    (is_cruciate(b) ? cruciate_strain : collateral_strain).push_back({name, b + "_strain"});
    // In BW like every other load figure (the _N columns are in loads.csv).
    (is_cruciate(b) ? cruciate_force : collateral_force)
        .push_back({name, b + (ligaments_in_bw ? "_bw" : "_N")});
  }
  const std::string strain_caption =
      "Strain eps = (L - L_{0}) / L_{0}; a bundle carries force only while eps > 0.";
  if (!cruciate_strain.empty()) {
    add(flexion_and_time_figure(loads, "Cruciate ligament strains (Outten Fig 3.9)", "Strain (-)",
                                strain_caption, cruciate_strain),
        "fig3_9_cruciate_strains");
    add(ligament_force_figure(loads, "Cruciate ligament forces (Outten Fig 3.10)", force_label,
                              force_caption, cruciate_force),
        "fig3_10_cruciate_forces");
  }
  if (!collateral_strain.empty()) {
    add(flexion_and_time_figure(loads, "Collateral ligament strains (Outten Fig 3.11)",
                                "Strain (-)", strain_caption, collateral_strain),
        "fig3_11_collateral_strains");
    add(ligament_force_figure(loads, "Collateral ligament forces (Outten Fig 3.12)", force_label,
                              force_caption, collateral_force),
        "fig3_12_collateral_forces");
  }

  plot::LineFigure ratios;
  ratios.title = "Extensor force ratios (Outten Figs 4.1, 4.2)";
  ratios.caption =
      "F_{PL}/F_{Q}: patellar ligament over quadriceps force; F_{PFn}/F_{Q}: normal patellofemoral "
      "over quadriceps force (compare Gill & O'Connor 1996).";
  plot::Panel& p = ratios.add_panel("Flexion angle (deg)", "Ratio (-)");
  const std::vector<double> flexion = required_column(loads, "flexion_deg");
  p.add_series("F_{PL}/F_{Q}", flexion, required_column(loads, "pl_to_quadriceps"));
  p.add_series("F_{PFn}/F_{Q}", flexion, required_column(loads, "pfn_to_quadriceps"));
  add(ratios, "fig4_extensor_ratios");
  return written;
}

void add_inverse_key_numbers(RunReport& report, const NumericTableView& loads, bool thesis) {
  const References outten = References::load("outten2005");
  const auto ref = [&](const std::string& path) {
    return thesis && outten.has(path) ? outten.text(path) : std::string();
  };
  auto peak_number = [&](const std::string& quantity, const std::string& column,
                         const std::string& unit) {
    if (!has_column(loads, column)) return;
    const Peak p = peak_of(loads, column);
    report.add_key_number(quantity + " (" + at_flexion(p.flexion_deg) + ")", p.value, unit,
                          ref("sample_normal.peak." + column));
  };
  auto sign_change = [&](const std::string& quantity, const std::string& column) {
    if (!has_column(loads, column)) return;
    const double flexion = first_sign_change_flexion(loads, column);
    if (std::isfinite(flexion))
      report.add_key_number(quantity, flexion, "deg",
                            ref("sample_normal.sign_change_deg." + column), 3);
    else
      report.add_note(quantity + ": no sign change over the run.");
  };
  peak_number("Peak axial TF force F_TF-2", "tf_axial_bw", "BW");
  peak_number("Peak AP TF force F_TF-1", "tf_ap_bw", "BW");
  sign_change("AP TF force sign change (flexion)", "tf_ap_bw");
  sign_change("ML TF force sign change (flexion)", "tf_ml_bw");
  peak_number("Peak valgus torque T_TF-1", "tf_torque_valgus_bwm", "BW m");
  sign_change("Valgus-to-varus change of T_TF-1 (flexion)", "tf_torque_valgus_bwm");
  peak_number("Peak internal torque T_TF-2", "tf_torque_internal_bwm", "BW m");
  peak_number("Peak quadriceps force F_Q", "quadriceps_bw", "BW");
  peak_number("Peak normal PF force F_PFn", "pf_normal_bw", "BW");
  peak_number("Peak patellar ligament force F_PL", "patellar_ligament_bw", "BW");
  sign_change("ML PF force sign change (flexion)", "pf_ml_bw");
  peak_number("Peak hip resultant force", "hip_resultant_bw", "BW");
  sign_change("ML hip force sign change (flexion)", "hip_ml_bw");
  peak_number("Peak hip torque T_H-1", "hip_torque_abduction_bwm", "BW m");
  peak_number("Peak hip torque T_H-2", "hip_torque_internal_bwm", "BW m");
  peak_number("Peak hip torque T_H-3", "hip_torque_extension_bwm", "BW m");
  peak_number("Peak posterolateral ACL force", "ACL_posterolateral_N", "N");
  peak_number("Peak posteromedial PCL force", "PCL_posteromedial_N", "N");
  peak_number("Peak LCL force", "LCL_N", "N");
  peak_number("Peak oblique MCL force", "MCL_oblique_N", "N");
  peak_number("Peak deep MCL force", "MCL_deep_N", "N");
}

}  // namespace jointload::report
