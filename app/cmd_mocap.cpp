// `jointload mocap TRIAL.c3d --subject SUBJECT.yaml -o OUT [--measured FORCES.csv]` (or TRIAL.trc
// --grf GRF.mot): a gait-lab trial end to end — markers and force plates in, knee loads out
// (lowerlimb/mocap_trial.hpp, lowerlimb/mocap_run.hpp, data/models/mocap_knee.yaml), optionally
// against a measured implant force (report/mocap_comparison.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.hpp"
#include "app/figure_options.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "kinematics_input/mocap_subject.hpp"
#include "kinematics_input/trial_file.hpp"
#include "lowerlimb/mocap_run.hpp"
#include "lowerlimb/mocap_trial.hpp"
#include "plot/figures.hpp"
#include "report/mocap_comparison.hpp"
#include "report/report.hpp"
#include "report/run_outputs.hpp"

namespace jointload::app {
namespace {

// `value` with `significant` digits (messages and the terminal summary).
std::string digits(double value, int significant) { return format_significant(value, significant); }

struct MocapOptions {
  std::string trial, grf, subject, output, measured, parameters, flexors;
  double cutoff_hz = 0.0;   // 0: the subject's (default 6 Hz)
  double threshold_N = -1;  // < 0: the subject's (default 20 N)
  double ankle_share = -1;  // < 0: the parameters' (0: Morrison's single group)
  bool no_filter = false;
  bool quiet = false;
  FigureCommandOptions figure;
};

std::vector<double> scaled(std::vector<double> v, double k) {
  for (double& x : v) x *= k;
  return v;
}

void run(const MocapOptions& o) {
  if (o.cutoff_hz < 0.0) throw InputError(location("", 0, "--cutoff") + "must be > 0 Hz");
  OutputFolder out(o.output);
  const plot::FigureOptions figures = figure_options(o.figure);
  for (const std::string& f : {o.trial, o.grf, o.subject, o.measured, o.parameters})
    if (!f.empty()) out.protect_input(f);

  const kin::MocapSubject subject = kin::read_mocap_subject(o.subject);
  std::optional<report::MeasuredForce> measured;
  if (!o.measured.empty()) measured = report::read_measured_force(o.measured);
  lowerlimb::MocapTrialOptions trial_options;
  trial_options.filter = !o.no_filter;
  if (o.cutoff_hz > 0.0) trial_options.cutoff_hz = o.cutoff_hz;
  if (o.threshold_N >= 0.0) trial_options.threshold_N = o.threshold_N;
  auto trial = std::make_shared<lowerlimb::MocapTrialData>(
      lowerlimb::prepare_mocap_trial(kin::read_trial(o.trial, o.grf), subject, trial_options));
  lowerlimb::MocapModelOptions model_options;
  model_options.parameters = o.parameters;
  model_options.flexors = o.flexors;
  model_options.gastrocnemius_ankle_share = o.ankle_share;
  const lowerlimb::MocapRun run = lowerlimb::run_mocap_model(trial, subject.sex, model_options);
  const model::RunResult& result = run.result;
  const double bw = run.body_weight_N;
  if (!o.quiet)
    for (const std::string& w : result.warnings) std::cerr << "jointload: warning: " << w << '\n';

  const std::vector<double> t = result.column("t");
  const std::vector<double> axial = result.column("tf_axial_N");
  const std::vector<double> group = result.column("muscle_group");
  int carried[4] = {0, 0, 0, 0};
  for (const double g : group) ++carried[std::clamp(static_cast<int>(g), 0, 3)];
  int gastrocnemius_from_ankle = 0;
  for (const double f : result.column("gastrocnemius_from_ankle_N"))
    gastrocnemius_from_ankle += f > 0.0;

  // Measured overlay, per stance of the leg: the total, and medial/lateral where the file has
  // them (against the model's two-contact split).
  std::vector<report::ForceAgreement> agreement;
  struct Compartment {
    std::string name;
    std::vector<double> predicted, measured;
    std::vector<report::ForceAgreement> agreement;
  };
  std::vector<Compartment> compartments;
  std::vector<double> meas;
  if (measured) {
    meas = report::measured_at(*measured, t);
    for (const kin::Stance& s : trial->stances)
      agreement.push_back(
          report::compare_force(t, axial, meas, s.start_s, s.end_s, bw, measured->source));
    if (!measured->medial_N.empty())
      compartments.push_back({"medial",
                              result.column("tf_medial_N"),
                              report::measured_at(*measured, measured->medial_N, t),
                              {}});
    if (!measured->lateral_N.empty())
      compartments.push_back({"lateral",
                              result.column("tf_lateral_N"),
                              report::measured_at(*measured, measured->lateral_N, t),
                              {}});
    for (Compartment& c : compartments)
      for (const kin::Stance& s : trial->stances)
        c.agreement.push_back(report::compare_force(t, c.predicted, c.measured, s.start_s, s.end_s,
                                                    bw, measured->source));
  }

  report::RunOutputInfo info;
  info.heading = "jointload mocap: peak of every loads.csv column (" + run.model->title + ")";
  info.sto_name = "jointload mocap " + subject.name;
  info.time_column = "t";
  info.located_by = {"t"};
  info.header = {
      {"trial", o.trial}, {"subject", subject.name}, {"side", kin::to_string(subject.side)}};
  info.numbers = {{"body_weight_N", bw},
                  {"frames_quadriceps", double(carried[1])},
                  {"frames_hamstrings", double(carried[2])},
                  {"frames_gastrocnemius", double(carried[3])},
                  {"frames_gastrocnemius_from_ankle", double(gastrocnemius_from_ankle)}};
  for (std::size_t i = 0; i < agreement.size(); ++i) {
    const std::string p = "stance" + std::to_string(i + 1) + "_";
    const report::ForceAgreement& a = agreement[i];
    info.numbers.push_back({p + "start_s", a.start_s});
    info.numbers.push_back({p + "end_s", a.end_s});
    info.numbers.push_back({p + "rms_error_bw", a.rms_error_bw});
    info.numbers.push_back({p + "peak_predicted_bw", a.peak_predicted_bw});
    info.numbers.push_back({p + "peak_measured_bw", a.peak_measured_bw});
    info.numbers.push_back({p + "peak_error_percent", a.peak_error_percent});
    info.numbers.push_back({p + "r_squared", a.r_squared});
  }
  for (const Compartment& c : compartments)
    for (std::size_t i = 0; i < c.agreement.size(); ++i) {
      const std::string p = "stance" + std::to_string(i + 1) + "_" + c.name + "_";
      info.numbers.push_back({p + "rms_error_bw", c.agreement[i].rms_error_bw});
      info.numbers.push_back({p + "peak_error_percent", c.agreement[i].peak_error_percent});
      info.numbers.push_back({p + "r_squared", c.agreement[i].r_squared});
    }
  report::write_run_outputs(result, info, out.staging());

  report::RunReport rr("jointload mocap: " + subject.name + ", " + o.trial);
  rr.add_input(o.trial, "motion-capture trial");
  if (!o.grf.empty()) rr.add_input(o.grf, "ground reaction (.mot)");
  rr.add_input(o.subject, "gait-lab subject");
  for (const std::string& f : run.model->files) rr.add_input(f, "model");
  if (measured) rr.add_input(o.measured, "measured knee force");
  rr.add_parameter("subject", subject.name + ", " + kin::to_string(subject.sex) + ", " +
                                  format_number(subject.mass_kg) + " kg, " +
                                  kin::to_string(subject.side) + " leg");
  rr.add_parameter("body weight", format_number(bw) + " N");
  rr.add_parameter("analysed frames", std::to_string(result.frames) +
                                          " (t = " + format_number(t.front()) + " to " +
                                          format_number(t.back()) + " s, trial clock)");
  rr.add_parameter("femur, tibia length",
                   format_number(trial->segment_model.femur_length_m) + " m, " +
                       format_number(trial->segment_model.tibia_length_m) + " m");
  rr.add_parameter("frames carried by quadriceps, hamstrings, gastrocnemius",
                   std::to_string(carried[1]) + ", " + std::to_string(carried[2]) + ", " +
                       std::to_string(carried[3]) +
                       " (gastrocnemius as a share of the ankle "
                       "moment besides: " +
                       std::to_string(gastrocnemius_from_ankle) + ")");
  rr.add_parameter("gastrocnemius share of the ankle moment",
                   o.ankle_share > 0.0
                       ? format_number(o.ankle_share) + " (known gastrocnemius load in stance)"
                       : std::string("off unless set in --parameters (Morrison's single group)"));
  rr.add_parameter("largest condition estimate", format_number(result.max_condition_estimate));
  rr.add_note(
      "What was estimated and how. Segment poses from rigid cluster fits; joint centres and "
      "anatomical frames as listed below; segment masses, mass centres and inertias of thigh and "
      "shank from de Leva (1996) Table 4 for the subject's sex and mass, scaled to the femur and "
      "tibia lengths between the estimated joint centres; the foot massless, so the measured "
      "ground reaction (at the centre of pressure, with the free moment) reaches the tibia at the "
      "ankle centre; gravity along the lab's vertical. Per frame, the net knee moment about the "
      "tibiofemoral contact (2 cm below the knee centre on the tibial axis) chooses the muscles "
      "that carry it (Morrison 1970): extending, the patellar ligament and quadriceps through a "
      "massless patella whose ligament angle and tilt come from van Eijden et al. (1985) curves "
      "against flexion (population curves, not measured here) and whose quadriceps line runs to "
      "Outten's (2005) quadriceps origin scaled to the femur; flexing, the hamstrings, or the "
      "gastrocnemius when the ankle moment plantarflexes in stance, on Delp et al. (1990) gait2392 "
      "lines scaled to the bones, the group's tension shared by maximum isometric force. Unknowns "
      "as Outten's model: hip force and torque, tibiofemoral force (AP, axial, ML) and torques "
      "(valgus, internal rotation; none about the flexion axis), and the muscle tension. No "
      "ligaments, no medial/lateral split: the axial force is the total on the tibial plateau.");
  if (o.ankle_share > 0.0)
    rr.add_note("Gastrocnemius from the ankle (--gastrocnemius-ankle-share " +
                format_number(o.ankle_share) +
                "): in stance, when the ankle moment plantarflexes, the gastrocnemius carries "
                "that share of it on its own lines, as a known load; the knee moment left after "
                "its contribution picks the quadriceps or the hamstrings by its sign.");
  rr.add_note(
      "Medial and lateral forces: two condylar contacts (intercondylar_distance_m of the "
      "parameters apart, symmetric about the contact point) carry the axial force and the "
      "valgus-varus torque; a negative value means that compartment would lift off.");
  for (const std::string& note : trial->notes) rr.add_note(note);
  for (std::size_t i = 0; i < agreement.size(); ++i) {
    const report::ForceAgreement& a = agreement[i];
    const std::string s = "Stance " + std::to_string(i + 1) + " (t = " + digits(a.start_s, 4) +
                          " to " + digits(a.end_s, 4) + " s, " + std::to_string(a.frames) +
                          " frames): ";
    rr.add_key_number(s + "RMS error of the axial TF force", a.rms_error_bw, "BW",
                      "Kingston & Acker 2020: about 0.5 BW in walking");
    rr.add_key_number(s + "peak predicted", a.peak_predicted_bw, "BW");
    rr.add_key_number(s + "peak measured", a.peak_measured_bw, "BW");
    rr.add_key_number(s + "peak error", a.peak_error_percent, "%");
    rr.add_key_number(s + "R^2 (squared Pearson correlation)", a.r_squared, "");
  }
  for (const Compartment& c : compartments)
    for (std::size_t i = 0; i < c.agreement.size(); ++i) {
      const report::ForceAgreement& a = c.agreement[i];
      const std::string s =
          "Stance " + std::to_string(i + 1) + ", " + c.name + " compartment (two-contact split): ";
      rr.add_key_number(s + "RMS error", a.rms_error_bw, "BW");
      rr.add_key_number(s + "peak error", a.peak_error_percent, "%");
      rr.add_key_number(s + "R^2", a.r_squared, "");
    }
  for (const std::string& w : result.warnings) rr.add_note("Warning: " + w);

  // Figures.
  {
    plot::LineFigure fig;
    fig.title =
        measured ? "Axial tibiofemoral force: predicted and measured" : "Axial tibiofemoral force";
    fig.caption =
        "Predicted: compression along the tibial long axis (jointload mocap, " + subject.name +
        "). " + (measured ? "Measured: " + o.measured + " (total axial force). " : "") +
        "Shaded: stance of the " + kin::to_string(subject.side) + " foot on a force plate.";
    plot::Panel& p = fig.add_panel("Time (s)", "Force (BW)");
    p.add_series("predicted", t, scaled(axial, 1.0 / bw));
    if (measured) p.add_series("measured", t, scaled(meas, 1.0 / bw));
    for (const kin::Stance& s : trial->stances) p.add_shaded_interval(s.start_s, s.end_s);
    p.zero_line = true;
    rr.add_figure(plot::write_figure(fig, out.staging() / "tf_axial_vs_time", figures));
  }
  {
    plot::LineFigure fig;
    fig.title = "Muscle tensions of Morrison's reduction";
    fig.caption = "The group that carries the net knee moment in each frame (the others are 0).";
    plot::Panel& p = fig.add_panel("Time (s)", "Force (BW)");
    for (const char* c : {"patellar_ligament_N", "quadriceps_N", "hamstrings_N", "gastrocnemius_N"})
      p.add_series(std::string(c).substr(0, std::string(c).size() - 2), t,
                   scaled(result.column(c), 1.0 / bw));
    for (const kin::Stance& s : trial->stances) p.add_shaded_interval(s.start_s, s.end_s);
    rr.add_figure(plot::write_figure(fig, out.staging() / "muscle_forces_vs_time", figures));
  }
  {
    plot::LineFigure fig;
    fig.title = "Knee angles (Grood & Suntay)";
    fig.caption = "+ flexion, + adduction (varus), + internal rotation of the tibia.";
    plot::Panel& p = fig.add_panel("Time (s)", "Angle (deg)");
    p.add_series("flexion", t, result.column("flexion_deg"));
    p.add_series("adduction", t, result.column("knee_adduction_deg"));
    p.add_series("internal rotation", t, result.column("knee_internal_rotation_deg"));
    for (const kin::Stance& s : trial->stances) p.add_shaded_interval(s.start_s, s.end_s);
    rr.add_figure(plot::write_figure(fig, out.staging() / "knee_angles_vs_time", figures));
  }
  if (!compartments.empty()) {
    plot::LineFigure fig;
    fig.title = "Medial and lateral tibiofemoral force: predicted and measured";
    fig.caption =
        "Predicted: the axial force shared by two condylar contacts that also carry the "
        "valgus-varus torque (intercondylar distance from the parameters). Shaded: "
        "stance.";
    for (const Compartment& c : compartments) {
      plot::Panel& p = fig.add_panel("Time (s)", "Force (BW)", c.name);
      p.add_series("predicted", t, scaled(c.predicted, 1.0 / bw));
      p.add_series("measured", t, scaled(c.measured, 1.0 / bw));
      for (const kin::Stance& s : trial->stances) p.add_shaded_interval(s.start_s, s.end_s);
      p.zero_line = true;
    }
    rr.add_figure(plot::write_figure(fig, out.staging() / "tf_compartments_vs_time", figures));
  }
  if (measured) {
    NumericTable table;
    table.columns = {"t", "tf_axial_N", "measured_total_N"};
    for (const Compartment& c : compartments) {
      table.columns.push_back("tf_" + c.name + "_N");
      table.columns.push_back("measured_" + c.name + "_N");
    }
    table.columns.push_back("in_stance");
    for (std::size_t i = 0; i < t.size(); ++i) {
      bool in = false;
      for (const kin::Stance& s : trial->stances) in = in || (t[i] >= s.start_s && t[i] <= s.end_s);
      std::vector<double> row = {t[i], axial[i], meas[i]};
      for (const Compartment& c : compartments) {
        row.push_back(c.predicted[i]);
        row.push_back(c.measured[i]);
      }
      row.push_back(in ? 1.0 : 0.0);
      table.rows.push_back(row);
    }
    write_csv(out.staging() / "measured_comparison.csv", table);
    rr.add_output(out.staging() / "measured_comparison.csv",
                  "predicted axial force beside the measured one at each analysed frame (measured "
                  "interpolated linearly; NaN outside its span)");
  }
  rr.add_output(out.staging() / "loads.csv", "every output column per analysed frame");
  rr.add_output(out.staging() / "loads.sto", "the same as an OpenSim storage file");
  rr.add_output(out.staging() / "summary.yaml",
                "each column's unit, frame and sign convention, its peaks, and the validation "
                "numbers");
  rr.write(out.staging());
  out.commit();
  if (o.quiet) return;
  std::cout << "jointload mocap: " << subject.name << ", " << result.frames << " frames -> "
            << out.destination().string() << '\n';
  for (std::size_t i = 0; i < agreement.size(); ++i)
    std::cout << "  stance " << i + 1 << " (" << digits(agreement[i].start_s, 4) << "-"
              << digits(agreement[i].end_s, 4) << " s): RMS error "
              << digits(agreement[i].rms_error_bw, 3) << " BW, peak "
              << digits(agreement[i].peak_predicted_bw, 3) << " vs "
              << digits(agreement[i].peak_measured_bw, 3) << " BW ("
              << digits(agreement[i].peak_error_percent, 3) << " %), R^2 "
              << digits(agreement[i].r_squared, 3) << '\n';
}

void setup(CLI::App& command) {
  auto o = std::make_shared<MocapOptions>();
  command
      .add_option("trial", o->trial,
                  "motion-capture trial: a C3D file (markers and force plates), or an OpenSim "
                  ".trc with --grf")
      ->required();
  command.add_option("--grf", o->grf, "OpenSim ground-reaction .mot to go with a .trc trial");
  command
      .add_option("--subject", o->subject,
                  "gait-lab subject YAML (mass, height, sex, side, markers per segment, joint "
                  "centre methods; kinematics_input/mocap_subject.hpp; e.g. "
                  "data/subjects/grand_challenge_jw.yaml)")
      ->required();
  command
      .add_option("-o,--output", o->output,
                  "output folder: loads.csv, loads.sto, summary.yaml, figures, report.md (created "
                  "whole or not at all)")
      ->required();
  command.add_option("--measured", o->measured,
                     "measured knee force CSV (time_s, total_N[, medial_N, lateral_N]; the "
                     "`jointload etibia` format) to compare the axial force with over each stance");
  command.add_option("--cutoff", o->cutoff_hz,
                     "low-pass cut-off [Hz] for markers AND force plates (default: the subject's, "
                     "else 6)");
  command.add_flag("--no-filter", o->no_filter, "no low-pass filtering of markers or plates");
  command.add_option("--threshold", o->threshold_N,
                     "contact threshold [N] of the vertical ground reaction (default: the "
                     "subject's, else 20)");
  command
      .add_option("--flexors", o->flexors,
                  "which flexors carry a flexing knee moment: morrison (default: gastrocnemius "
                  "when the ankle plantarflexes in stance, else hamstrings), hamstrings, "
                  "gastrocnemius")
      ->check(CLI::IsMember({"morrison", "hamstrings", "gastrocnemius"}));
  command
      .add_option("--gastrocnemius-ankle-share", o->ankle_share,
                  "in stance with a plantarflexing ankle, the gastrocnemius carries this share "
                  "of the ankle moment and the rest of the knee moment picks quadriceps or "
                  "hamstrings (0 = off, Morrison's single group, the default; 0.387 = its share "
                  "of the triceps surae by gait2392 maximum force)")
      ->check(CLI::Range(0.0, 1.0));
  command.add_option("--parameters", o->parameters,
                     "parameter YAML layered over data/parameters/mocap_knee.yaml");
  command.add_flag("-q,--quiet", o->quiet, "print nothing but warnings and errors");
  add_figure_options(command, o->figure);
  command.callback([o] { run(*o); });
}

const bool registered = register_command(
    "mocap",
    "gait-lab trial (C3D, or .trc + GRF .mot) to knee loads, optionally against a measured force",
    12, &setup);

}  // namespace
}  // namespace jointload::app
