#include "studies/rollback_study.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "common/parallel.hpp"
#include "common/progress.hpp"
#include "kinematics_input/fitted_kinematics.hpp"
#include "kinematics_input/opensim_storage.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "report/references.hpp"
#include "report/report.hpp"
#include "studies/sample_study.hpp"

namespace jointload::studies {
namespace {

namespace fs = std::filesystem;
using kin::Channel;

constexpr double kDegToRad = M_PI / 180.0;

std::vector<double>& column_of(kin::RegistrationTable& table, Channel c) {
  return table.channel[kin::index(c)];
}

std::string mm_text(double value) {
  std::ostringstream out;
  out.setf(std::ios::showpos);
  out.precision(3);
  out << value;
  return out.str() + " mm";
}

std::string fixed(double value, int decimals, bool sign = false) {
  return format_fixed(value, decimals, sign);
}

// Mean fitted contact AP (mm) at a flexion angle (deg).
double fitted_contact_mm(const kin::FittedKinematics& kinematics, double flexion_deg) {
  std::array<kin::FlexionDerivatives, kin::kChannelCount> values;
  kinematics.evaluate_at_flexion(flexion_deg * kDegToRad, values);
  return 0.5e3 * (values[kin::index(Channel::ContactMedialAp)].value +
                  values[kin::index(Channel::ContactLateralAp)].value);
}

double percent_change(double value, double reference) {
  return 100.0 * (value - reference) / reference;
}

// Every channel with the default fit options (as FittedKinematics::from_subject), except the two
// contact channels: fixed degree min(n - 2, 10) (see the header).
kin::FittedKinematics refit(const kin::RegistrationTable& table, double max_flexion_deg) {
  kin::FittedKinematics kinematics =
      kin::FittedKinematics::from_registration(table, max_flexion_deg);
  const int degree = contact_fit_degree(table.frames());
  if (degree < 1) return kinematics;
  kin::FitOptions contact;
  contact.rule = kin::DegreeRule::Fixed;
  contact.degree = degree;
  const kin::FittedKinematics contact_fit =
      kin::FittedKinematics::from_registration(table, max_flexion_deg, contact);
  for (const Channel c : {Channel::ContactMedialAp, Channel::ContactLateralAp}) {
    const kin::ChannelPolynomial& p = contact_fit.polynomial(c);
    kinematics.set_polynomial(
        c, std::vector<double>(p.coefficients.begin(), p.coefficients.begin() + p.degree + 1));
  }
  return kinematics;
}

void require_finite(const std::vector<double>& values, const std::string& option) {
  for (const double v : values)
    if (!std::isfinite(v)) throw InputError(option + ": every value must be a finite number (mm)");
}

}  // namespace

int contact_fit_degree(std::size_t images) {
  const long degree = static_cast<long>(images) - 2;
  return static_cast<int>(std::min<long>(std::max<long>(degree, 0), kin::kMaxPolynomialDegree));
}

double average_contact_ap_mm(const kin::RegistrationTable& table, std::size_t row) {
  return 0.5 * (table.values(Channel::ContactMedialAp).at(row) +
                table.values(Channel::ContactLateralAp).at(row));
}

double overall_contact_translation_mm(const kin::RegistrationTable& table) {
  return average_contact_ap_mm(table, table.frames() - 1) - average_contact_ap_mm(table, 0);
}

ContactEdit edit_contact_translation(const kin::RegistrationTable& table,
                                     double overall_translation_mm) {
  const std::size_t n = table.frames();
  if (n < 3)
    throw InputError(table.source +
                     ": the rollback edit needs at least 3 images (it edits the last two "
                     "increments); got " +
                     std::to_string(n));
  if (!std::isfinite(overall_translation_mm))
    throw InputError("rollback: the overall translation must be a finite number (mm)");
  const std::size_t first = 0, anchor = n - 3, mid = n - 2, last = n - 1;
  const double a_first = average_contact_ap_mm(table, first);
  const double a_anchor = average_contact_ap_mm(table, anchor);
  const double a_mid = average_contact_ap_mm(table, mid);
  const double a_last = average_contact_ap_mm(table, last);

  ContactEdit edit;
  edit.table = table;
  edit.original_translation_mm = a_last - a_first;
  const double span = a_last - a_anchor;
  if (std::abs(span) > 1e-9) {
    edit.proportion = (a_mid - a_anchor) / span;
  } else {
    const std::vector<double>& f = table.flexion_deg;
    edit.proportion = (f[mid] - f[anchor]) / (f[last] - f[anchor]);
    edit.flexion_proportion_used = true;
  }
  const double new_last = a_first + overall_translation_mm;
  const double new_mid = a_anchor + edit.proportion * (new_last - a_anchor);
  const double shift_mid = new_mid - a_mid;
  const double shift_last = new_last - a_last;
  for (const Channel c : {Channel::ContactMedialAp, Channel::ContactLateralAp}) {
    std::vector<double>& v = column_of(edit.table, c);
    v[mid] += shift_mid;
    v[last] += shift_last;
  }
  return edit;
}

kin::RegistrationTable shift_femur_posterior(const kin::RegistrationTable& table, double shift_mm,
                                             const lowerlimb::Mirror& mirror) {
  kin::RegistrationTable shifted = table;
  // Canonical posterior = +Tib1; the image component is m1 times the canonical one (m1 = +-1).
  const double image_shift = mirror.component_sign(0) * shift_mm;
  for (double& x : column_of(shifted, Channel::FemurPosX)) x += image_shift;
  return shifted;
}

std::vector<ThesisRollbackRow> outten2005_table_3_1() {
  std::vector<ThesisRollbackRow> rows;
  for (const std::vector<double>& r :
       report::References::load("outten2005").rows("rollback.table_3_1")) {
    if (r.size() != 5)
      throw InputError(
          "data/references/outten2005.yaml: 'rollback.table_3_1': "
          "each row needs 5 numbers");
    rows.push_back({r[0], r[1], r[2], r[3], r[4]});
  }
  return rows;
}

RollbackResult run_rollback_study(const std::string& subject_yaml, const RollbackOptions& options) {
  require_finite(options.translations_mm, "--translations");
  require_finite(options.femur_shifts_mm, "--femur-shift");
  const lowerlimb::LoadedSubject loaded =
      lowerlimb::load_subject(subject_yaml, options.parameters_override);
  const kin::Subject& subject = loaded.subject;
  if (subject.registration_path.empty())
    throw InputError(location(subject.source_file, 0, "registration") +
                     "the rollback study edits the registration table's contact rows; this "
                     "subject gives fitted kinematics (`fitted:`) instead");
  const kin::RegistrationTable original = kin::read_kinematics_table(subject.registration_path);
  const lowerlimb::Mirror mirror = lowerlimb::mirror_for(subject.side, subject.facing);

  RollbackResult result;
  result.subject = subject;
  result.input_files = report::subject_input_files(subject);
  RollbackCase in_vivo;
  in_vivo.kind = WhatIf::InVivo;
  in_vivo.value_mm = overall_contact_translation_mm(original);
  result.cases.push_back(in_vivo);
  for (const double t : options.translations_mm) {
    RollbackCase c;
    c.kind = WhatIf::ContactTranslation;
    c.value_mm = t;
    result.cases.push_back(c);
  }
  for (const double s : options.femur_shifts_mm) {
    RollbackCase c;
    c.kind = WhatIf::FemurShift;
    c.value_mm = s;
    result.cases.push_back(c);
  }

  const std::size_t count = result.cases.size();
  result.threads = worker_count(options.threads, count);
  Progress progress("jointload study rollback", count, options.progress);
  const Stopwatch total;
  const double first_flexion = original.flexion_deg.front();
  const double last_flexion = original.flexion_deg.back();
  parallel_for(count, options.threads, [&](std::size_t i) {
    RollbackCase& c = result.cases[i];
    const Stopwatch watch;
    kin::RegistrationTable table = original;
    std::string label = "in vivo";
    if (c.kind == WhatIf::ContactTranslation) {
      table = edit_contact_translation(original, c.value_mm).table;
      label = "contact translation " + mm_text(c.value_mm);
    } else if (c.kind == WhatIf::FemurShift) {
      table = shift_femur_posterior(original, c.value_mm, mirror);
      label = "femur shift " + mm_text(c.value_mm);
    }
    const kin::FittedKinematics kinematics = refit(table, subject.max_flexion_deg);
    lowerlimb::InverseRunOptions run_options;
    run_options.frames = options.frames;
    const lowerlimb::InverseRun run = lowerlimb::run_inverse(subject, kinematics, run_options);
    const NumericTable loads = run.result.table();
    const double inf = std::numeric_limits<double>::infinity();
    c.tf_axial = max_over_flexion_range(loads, "tf_axial_bw", -inf, inf);
    c.quadriceps = max_over_flexion_range(loads, "quadriceps_bw", -inf, inf);
    c.hip_resultant = max_over_flexion_range(loads, "hip_resultant_bw", -inf, inf);
    c.fitted_translation_mm =
        fitted_contact_mm(kinematics, last_flexion) - fitted_contact_mm(kinematics, first_flexion);
    c.image_flexion_deg = table.flexion_deg;
    for (std::size_t r = 0; r < table.frames(); ++r)
      c.image_contact_ap_mm.push_back(average_contact_ap_mm(table, r));
    c.flexion_deg = loads.column("flexion_deg");
    c.t = loads.column("t");
    c.contact_ap_mm = loads.column("contact_ap_mm");
    c.tf_axial_bw = loads.column("tf_axial_bw");
    c.quadriceps_bw = loads.column("quadriceps_bw");
    c.warnings = run.result.warnings;
    progress.done(label, watch.seconds());
  });
  result.seconds = total.seconds();
  const RollbackCase& reference = result.cases.front();
  for (RollbackCase& c : result.cases) {
    c.tf_axial_change_pct = percent_change(c.tf_axial.value, reference.tf_axial.value);
    c.quadriceps_change_pct = percent_change(c.quadriceps.value, reference.quadriceps.value);
    c.hip_resultant_change_pct =
        percent_change(c.hip_resultant.value, reference.hip_resultant.value);
  }
  return result;
}

namespace {

// Cases of one kind (the in vivo case included as the reference point), by decreasing value.
std::vector<const RollbackCase*> sorted_cases(const RollbackResult& result, WhatIf kind) {
  std::vector<const RollbackCase*> out;
  for (const RollbackCase& c : result.cases)
    if (c.kind == kind || c.kind == WhatIf::InVivo) out.push_back(&c);
  std::stable_sort(out.begin(), out.end(), [kind](const RollbackCase* a, const RollbackCase* b) {
    const double va = a->kind == WhatIf::InVivo && kind == WhatIf::FemurShift ? 0.0 : a->value_mm;
    const double vb = b->kind == WhatIf::InVivo && kind == WhatIf::FemurShift ? 0.0 : b->value_mm;
    return va > vb;
  });
  return out;
}

NumericTable case_table(const std::vector<const RollbackCase*>& cases, const std::string& axis,
                        WhatIf kind) {
  NumericTable table;
  table.columns = {axis,
                   "in_vivo",
                   "fitted_translation_mm",
                   "max_tf_axial_bw",
                   "tf_axial_change_pct",
                   "flexion_at_max_tf_axial_deg",
                   "max_quadriceps_bw",
                   "quadriceps_change_pct",
                   "flexion_at_max_quadriceps_deg",
                   "max_hip_resultant_bw",
                   "hip_resultant_change_pct"};
  for (const RollbackCase* c : cases) {
    const bool in_vivo = c->kind == WhatIf::InVivo;
    const double axis_value = in_vivo && kind == WhatIf::FemurShift ? 0.0 : c->value_mm;
    table.add_row({axis_value, in_vivo ? 1.0 : 0.0, c->fitted_translation_mm, c->tf_axial.value,
                   c->tf_axial_change_pct, c->tf_axial.flexion_deg, c->quadriceps.value,
                   c->quadriceps_change_pct, c->quadriceps.flexion_deg, c->hip_resultant.value,
                   c->hip_resultant_change_pct});
  }
  return table;
}

std::string case_label(const RollbackCase& c) {
  if (c.kind == WhatIf::InVivo) return "in vivo (" + fixed(c.value_mm, 2, true) + " mm)";
  return fixed(c.value_mm, 1, true) + " mm";
}

plot::LineFigure max_load_figure(const std::vector<const RollbackCase*>& cases, bool quadriceps,
                                 const std::string& x_label, bool thesis, const std::string& title,
                                 const std::string& caption) {
  plot::LineFigure figure;
  figure.title = title;
  figure.caption = caption;
  plot::Panel& panel =
      figure.add_panel(x_label, quadriceps ? "Maximum quadriceps force (BW)"
                                           : "Maximum axial TF contact force (BW)");
  std::vector<double> x, y;
  for (auto it = cases.rbegin(); it != cases.rend(); ++it) {
    const RollbackCase& c = **it;
    x.push_back(c.value_mm);
    y.push_back(quadriceps ? c.quadriceps.value : c.tf_axial.value);
  }
  plot::SeriesStyle style;
  style.markers = true;
  panel.add_series("jointload", x, y, style);
  if (thesis) {
    std::vector<double> tx, ty;
    const std::vector<ThesisRollbackRow> table_3_1 = outten2005_table_3_1();
    for (auto it = table_3_1.rbegin(); it != table_3_1.rend(); ++it) {
      tx.push_back(it->translation_mm);
      ty.push_back(quadriceps ? it->quadriceps_bw : it->tf_bw);
    }
    panel.add_series("Outten 2005, Table 3.1", tx, ty, style);
  }
  return figure;
}

}  // namespace

void write_rollback_outputs(const RollbackResult& result, const fs::path& destination,
                            const RollbackOutputOptions& options) {
  OutputFolder out(destination);  // the whole set appears at once on commit()
  for (const std::string& f : result.input_files) out.protect_input(f);
  const fs::path& folder = out.staging();
  const std::vector<const RollbackCase*> translations =
      sorted_cases(result, WhatIf::ContactTranslation);
  const std::vector<const RollbackCase*> shifts = sorted_cases(result, WhatIf::FemurShift);
  const bool have_shifts = shifts.size() > 1;
  const NumericTable rollback =
      case_table(translations, "translation_mm", WhatIf::ContactTranslation);
  const NumericTable femur = case_table(shifts, "femur_shift_mm", WhatIf::FemurShift);
  const RollbackCase& in_vivo = result.in_vivo();

  report::RunReport run_report("jointload study rollback: " + result.subject.name);
  for (const std::string& f : result.input_files) run_report.add_input(f);
  std::string values;
  for (const RollbackCase& c : result.cases)
    if (c.kind == WhatIf::ContactTranslation)
      values += (values.empty() ? "" : ", ") + mm_text(c.value_mm);
  run_report.add_parameter("overall contact translations", values.empty() ? "none" : values);
  values.clear();
  for (const RollbackCase& c : result.cases)
    if (c.kind == WhatIf::FemurShift) values += (values.empty() ? "" : ", ") + mm_text(c.value_mm);
  run_report.add_parameter("posterior femur shifts", values.empty() ? "none" : values);
  run_report.add_parameter("frames per run", std::to_string(in_vivo.t.size()));
  if (!result.subject.provenance.empty())
    run_report.add_note("Provenance: " + result.subject.provenance);
  const bool thesis = options.thesis_reference;
  const report::References outten = report::References::load("outten2005");
  const auto ref = [&](const char* path) { return thesis ? outten.text(path) : std::string(); };
  run_report.add_key_number("In vivo overall contact translation (100 - 0 deg)", in_vivo.value_mm,
                            "mm", ref("rollback.in_vivo.translation_mm"));
  run_report.add_key_number("In vivo max axial TF force", in_vivo.tf_axial.value, "BW",
                            ref("rollback.in_vivo.tf_axial_bw"));
  run_report.add_key_number("In vivo max quadriceps force", in_vivo.quadriceps.value, "BW",
                            ref("rollback.in_vivo.quadriceps_bw"));

  // Table 3.1 side by side (thesis columns only where the translation is one of the thesis's).
  std::ostringstream table;
  table << "Table 3.1 equivalent (maximum loads over the bend; % change from the in vivo pattern)"
        << (thesis ? ", with Outten 2005 Table 3.1 beside:" : ":") << "\n\n"
        << "| translation (mm) | fitted (mm) | max TF axial (BW) | % | max quadriceps (BW) | % |"
        << (thesis ? " Outten TF (BW) | Outten % | Outten quadriceps (BW) | Outten % |" : "")
        << "\n| ---: | ---: | ---: | ---: | ---: | ---: |"
        << (thesis ? " ---: | ---: | ---: | ---: |" : "") << "\n";
  const std::vector<ThesisRollbackRow> table_3_1 =
      thesis ? outten2005_table_3_1() : std::vector<ThesisRollbackRow>{};
  for (const RollbackCase* c : translations) {
    table << "| "
          << (c->kind == WhatIf::InVivo ? fixed(c->value_mm, 2, true) + " (in vivo)"
                                        : fixed(c->value_mm, 1, true))
          << " | " << fixed(c->fitted_translation_mm, 2, true) << " | "
          << fixed(c->tf_axial.value, 3) << " | " << fixed(c->tf_axial_change_pct, 2, true) << " | "
          << fixed(c->quadriceps.value, 3) << " | " << fixed(c->quadriceps_change_pct, 2, true)
          << " |";
    if (thesis) {
      const ThesisRollbackRow* match = nullptr;
      for (const ThesisRollbackRow& row : table_3_1)
        if ((c->kind == WhatIf::InVivo && row.tf_pct == 0.0) ||
            (c->kind != WhatIf::InVivo && std::abs(row.translation_mm - c->value_mm) < 1e-9 &&
             row.tf_pct != 0.0))
          match = &row;
      if (match)
        table << ' ' << fixed(match->tf_bw, 2) << " | " << fixed(match->tf_pct, 2, true) << " | "
              << fixed(match->quadriceps_bw, 2) << " | " << fixed(match->quadriceps_pct, 2, true)
              << " |";
      else
        table << " | | | |";
    }
    table << "\n";
  }
  run_report.add_note(table.str());
  if (have_shifts) {
    std::ostringstream shift_table;
    shift_table
        << "Posterior femur shift (femur_pos AP, the whole bend; contact unchanged):\n\n"
        << "| femur shift (mm, + posterior) | max TF axial (BW) | % | max quadriceps (BW) "
           "| % | max hip resultant (BW) | % |\n| ---: | ---: | ---: | ---: | ---: | ---: | "
           "---: |\n";
    for (const RollbackCase* c : shifts)
      shift_table << "| "
                  << (c->kind == WhatIf::InVivo ? "0 (in vivo)" : fixed(c->value_mm, 1, true))
                  << " | " << fixed(c->tf_axial.value, 3) << " | "
                  << fixed(c->tf_axial_change_pct, 4, true) << " | "
                  << fixed(c->quadriceps.value, 3) << " | "
                  << fixed(c->quadriceps_change_pct, 4, true) << " | "
                  << fixed(c->hip_resultant.value, 3) << " | "
                  << fixed(c->hip_resultant_change_pct, 4, true) << " |\n";
    shift_table
        << "\nThe knee unknowns come from the tibia's equations, where the femur enters only "
           "through the ligament forces: a femur shift moves the knee loads only while "
           "ligaments are taut, and the hip loads through the femur's moment arms.\n";
    run_report.add_note(shift_table.str());
  }
  for (const RollbackCase& c : result.cases)
    for (const std::string& w : c.warnings)
      run_report.add_note("Warning (" + case_label(c) + "): " + w);
  run_report.add_note(
      "Edit (studies/rollback_study.hpp): the mean contact's last-image position is set to the "
      "first image's plus the overall translation; the second-last image keeps the original's "
      "proportional distance between the third-last and the last; medial and lateral contacts move "
      "by the same amount. Every case (the in vivo one too) is refitted the same way: default fit "
      "options for every channel, except the contact channels, fitted with the fixed degree "
      "min(images - 2, 10) so the curves follow the edited images; 'fitted' is the fitted mean "
      "contact's translation over the same flexion span.");

  write_csv(folder / "rollback.csv", rollback);
  run_report.add_output(folder / "rollback.csv",
                        "Table 3.1 equivalent (in_vivo = 1 marks the original)");
  if (have_shifts) {
    write_csv(folder / "femur_shift.csv", femur);
    run_report.add_output(folder / "femur_shift.csv", "maximum loads per posterior femur shift");
  }

  if (options.plots) {
    const std::string ap_caption =
        "Mean of the medial and lateral contacts; 0 = tibial plateau midpoint, + anterior. Overall "
        "translation = position at the last image minus full extension. Points: images (edited); "
        "curves: the refitted polynomials.";
    plot::LineFigure patterns;
    patterns.title = "Mean femorotibial contact AP patterns (Outten Fig 2.14)";
    patterns.caption = ap_caption;
    plot::Panel& p = patterns.add_panel("Flexion angle (deg)", "Contact AP position (mm)");
    int style = 0;
    for (const RollbackCase* c : translations) {
      plot::SeriesStyle line;
      line.style_index = style;
      p.add_series(case_label(*c), c->flexion_deg, c->contact_ap_mm, line);
      plot::SeriesStyle points;
      points.line = false;
      points.markers = true;
      points.style_index = style++;
      p.add_series("", c->image_flexion_deg, c->image_contact_ap_mm, points);
    }
    run_report.add_figure(
        plot::write_figure(patterns, folder / "fig2_14_contact_patterns", options.figure));

    plot::LineFigure loads;
    loads.title = "In vivo axial TF contact and quadriceps forces (Outten Fig 3.14)";
    loads.caption = "+F_{TF-2}: compression along the tibial long axis; F_{Q}: quadriceps tension.";
    loads.panel_columns = 2;
    plot::Panel& lf = loads.add_panel("Flexion angle (deg)", "Force (BW)", "versus flexion");
    lf.add_series("F_{TF-2} (axial)", in_vivo.flexion_deg, in_vivo.tf_axial_bw);
    lf.add_series("F_{Q}", in_vivo.flexion_deg, in_vivo.quadriceps_bw);
    plot::Panel& lt = loads.add_panel("Normalised time t (0 to 1)", "Force (BW)", "versus time");
    lt.add_series("F_{TF-2} (axial)", in_vivo.t, in_vivo.tf_axial_bw);
    lt.add_series("F_{Q}", in_vivo.t, in_vivo.quadriceps_bw);
    lt.legend = false;
    run_report.add_figure(
        plot::write_figure(loads, folder / "fig3_14_in_vivo_loads", options.figure));

    const std::string x_label = "Overall contact AP translation (mm, + anterior)";
    const std::string max_caption =
        "Translation = mean contact position at the last image minus full extension; + anterior "
        "translation, - rollback. Maximum over the whole deep knee bend.";
    run_report.add_figure(plot::write_figure(
        max_load_figure(
            translations, false, x_label, thesis,
            "Maximum axial TF contact force versus contact translation (Outten Fig 3.15)",
            max_caption),
        folder / "fig3_15_max_tf_vs_translation", options.figure));
    run_report.add_figure(plot::write_figure(
        max_load_figure(translations, true, x_label, thesis,
                        "Maximum quadriceps force versus contact translation (Outten Fig 3.16)",
                        max_caption),
        folder / "fig3_16_max_quadriceps_vs_translation", options.figure));

    plot::LineFigure curves;
    curves.title = "Load curves per contact translation";
    curves.caption =
        "+F_{TF-2}: axial compression; F_{Q}: quadriceps tension. Legend: overall contact AP "
        "translation in mm (last image minus full extension, + anterior).";
    curves.panel_columns = 2;
    curves.add_panel("Flexion angle (deg)", "Axial TF contact force (BW)", "F_{TF-2}");
    curves.add_panel("Flexion angle (deg)", "Quadriceps force (BW)", "F_{Q}");
    plot::Panel& ct = curves.panels[0];  // references once both exist (add_panel may reallocate)
    plot::Panel& cq = curves.panels[1];
    double tf_low = INFINITY, tf_high = -INFINITY;
    for (const RollbackCase* c : translations) {
      // Short legend entries ("+6", "-1.85 in vivo"): the legend has to fit in one panel.
      const std::string label = (c->value_mm > 0 ? "+" : "") + format_number(c->value_mm) +
                                (c->kind == WhatIf::InVivo ? " in vivo" : "");
      ct.add_series(label, c->flexion_deg, c->tf_axial_bw);
      cq.add_series(label, c->flexion_deg, c->quadriceps_bw);
      for (const double v : c->tf_axial_bw) {
        tf_low = std::min(tf_low, v);
        tf_high = std::max(tf_high, v);
      }
    }
    if (tf_high > tf_low)  // head room above the curves for the legend
      ct.y_range =
          plot::AxisRange{tf_low - 0.05 * (tf_high - tf_low), tf_high + 0.5 * (tf_high - tf_low)};
    cq.legend = false;
    run_report.add_figure(
        plot::write_figure(curves, folder / "rollback_load_curves", options.figure));

    if (have_shifts) {
      plot::LineFigure shift_figure;
      shift_figure.title = "Maximum loads versus posterior femur shift";
      shift_figure.caption =
          "Femur moved posteriorly on the tibia by the shift throughout the bend (femur_pos AP); "
          "contact pattern unchanged; 0 = in vivo.";
      shift_figure.panel_columns = 3;
      const std::string sx = "Posterior femur shift (mm)";
      shift_figure.add_panel(sx, "Maximum axial TF contact force (BW)", "F_{TF-2}");
      shift_figure.add_panel(sx, "Maximum quadriceps force (BW)", "F_{Q}");
      shift_figure.add_panel(sx, "Maximum hip resultant force (BW)", "|F_{H}|");
      std::vector<double> x, yt, yq, yh;
      for (auto it = shifts.rbegin(); it != shifts.rend(); ++it) {
        x.push_back((*it)->kind == WhatIf::InVivo ? 0.0 : (*it)->value_mm);
        yt.push_back((*it)->tf_axial.value);
        yq.push_back((*it)->quadriceps.value);
        yh.push_back((*it)->hip_resultant.value);
      }
      plot::SeriesStyle markers;
      markers.markers = true;
      const std::vector<double>* ys[3] = {&yt, &yq, &yh};
      for (std::size_t k = 0; k < 3; ++k) {
        plot::Panel& panel = shift_figure.panels[k];
        panel.add_series("jointload", x, *ys[k], markers);
        panel.legend = false;
        // A null result (the knee loads while no ligament is taut change by 1e-9 of their value)
        // stays flat: the y axis spans at least kMinSpanOfPeak of the largest value, so a change
        // of a few percent looks as small as it is and rounding noise is invisible.
        constexpr double kMinSpanOfPeak = 0.25;
        double largest = 0.0;
        for (const double v : *ys[k]) largest = std::max(largest, std::abs(v));
        panel.min_y_span = kMinSpanOfPeak * largest;
      }
      run_report.add_figure(
          plot::write_figure(shift_figure, folder / "femur_shift_max_loads", options.figure));
    }
  }
  run_report.write(folder);
  out.commit();
}

}  // namespace jointload::studies
