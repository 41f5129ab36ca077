#include "report/forward_outputs.hpp"

#include "common/output.hpp"

namespace jointload::report {

using namespace lowerlimb;

std::string summary_yaml(const ForwardCase& c, const ForwardRun& run) {
  const ForwardSummary& s = run.summary;
  const auto num = [](double v) {
    return std::isfinite(v) ? format_number(v) : std::string(".nan");
  };
  std::ostringstream out;
  out << "# jointload forward: Engin & Moeinzadeh (1982) 2-D knee model, one response\n";
  out << "case: \"" << c.source << "\"\n";
  out << "load: {shape: " << pulse_shape_name(c.pulse.shape)
      << ", amplitude_N: " << num(c.pulse.amplitude_N)
      << ", duration_s: " << num(c.pulse.duration_s) << ", moment_Nm: " << num(c.pulse.moment_Nm)
      << "}\n";
  out << "contact: "
      << (c.separation           ? "separating"
          : c.unilateral_contact ? "unilateral"
                                 : "bilateral")
      << "\n";
  out << "dt_s: " << num(c.dt_s) << "\n";
  out << "integrator: "
      << (c.integrator == Integrator::GeneralizedAlpha
              ? "{name: generalized_alpha, rho_infinity: " + num(c.rho_infinity) + "}"
          : c.integrator == Integrator::Hht ? "{name: hht, hht_alpha: " + num(c.hht_alpha) + "}"
                                            : std::string("{name: newmark}"))
      << "\n";
  out << "hyperextension_limit_deg: "
      << (std::isnan(c.hyperextension_limit_deg) ? std::string("null")
                                                 : num(c.hyperextension_limit_deg))
      << "\n";
  out << "tibia_profile_x2: " << num(c.model.tibia_profile.c[2]) << "\n";
  out << "stop: " << stop_name(s.stop) << "\n";
  if (!run.message.empty()) out << "message: \"" << run.message << "\"\n";
  out << "turning_time_s: " << num(s.turning_time_s) << "\n";
  out << "end_time_s: " << num(s.end_time_s) << "\n";
  out << "start_flexion_deg: " << num(s.start_flexion_deg) << "\n";
  out << "min_flexion_deg: " << num(s.min_flexion_deg) << "   # maximum extension reached\n";
  out << "peak_ligament_N: {";
  for (int j = 0; j < kLigamentCount; ++j)
    out << (j ? ", " : "") << kLigamentNames[j] << ": " << num(s.peak_ligament_N[j]);
  out << "}\n";
  out << "peak_contact_N: " << num(s.peak_contact_N) << "\n";
  out << "min_contact_N: " << num(s.min_contact_N) << "\n";
  out << "max_energy_drift_pct: " << num(s.max_drift_pct) << "\n";
  out << "mean_newton_iterations: " << num(s.mean_iterations)
      << "   # corrections per step, with a reused Newton matrix or a fresh one\n";
  out << "mean_jacobians: " << num(s.mean_jacobians) << "   # fresh Newton matrices per step\n";
  out << "steps: " << s.steps << "\n";
  out << "halved_steps: " << s.halved_steps << "\n";
  if (c.separation) {
    out << "impact_law: {law: " << impact_law_name(c.impact.law)
        << ", restitution: " << num(c.impact.restitution)
        << ", hunt_crossley_alpha_s_per_m: " << num(c.impact.hunt_crossley_alpha_s_per_m)
        << ", capture_speed_m_per_s: " << num(c.impact.capture_speed_m_per_s) << "}\n";
    out << "lift_offs: " << s.lift_offs << "\n";
    out << "flight_time_s: " << num(s.flight_time_s) << "\n";
    out << "max_gap_m: " << num(s.max_gap_m) << "\n";
    out << "energy_lost_J: " << num(s.energy_lost_J) << "\n";
    out << "impacts:";
    if (run.impacts.empty()) out << " []";
    out << "\n";
    for (const ImpactRecord& i : run.impacts)
      out << "  - {t_s: " << num(i.t_s)
          << ", approach_speed_m_per_s: " << num(i.approach_speed_m_per_s)
          << ", restitution: " << num(i.restitution)
          << ", effective_mass_kg: " << num(i.effective_mass_kg)
          << ", energy_lost_J: " << num(i.energy_lost_J)
          << ", captured: " << (i.captured ? "true" : "false") << "}\n";
  }
  return out.str();
}

void write_sweep_csv(const std::string& path, const ForwardSweep& sweep) {
  AtomicFile file(path);
  auto& out = file.stream();
  out << "shape,amplitude_N,duration_s,turning_time_s,end_time_s,min_flexion_deg,peak_lig_MC_N,"
         "peak_lig_LC_N,peak_lig_AC_N,peak_lig_PC_N,peak_contact_N,min_contact_N,"
         "mean_iterations,max_drift_pct,stop\n";
  for (std::size_t i = 0; i < sweep.entries.size(); ++i) {
    const auto& row = sweep.table.rows[i];
    out << pulse_shape_name(sweep.entries[i].shape);
    for (std::size_t k = 1; k < row.size(); ++k)
      out << ',' << (std::isfinite(row[k]) ? format_number(row[k]) : std::string("nan"));
    out << ',' << stop_name(sweep.entries[i].summary.stop) << '\n';
  }
  file.commit();
}

}  // namespace jointload::report
