#include "lowerlimb/forward_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "lowerlimb/forward_knee_dynamics.hpp"
#include "lowerlimb/forward_knee_static.hpp"
#include "numerics/newmark.hpp"

namespace jointload::lowerlimb {
namespace {

using State = numerics::NewmarkState<3, 3>;

KneePose pose_of(const State& state) {
  KneePose pose;
  pose.x0 = state.q[0];
  pose.y0 = state.q[1];
  pose.alpha = state.q[2];
  pose.xc = state.lambda[0];
  pose.xpc = state.lambda[1];
  return pose;
}

// Per-step outputs of one converged state (one sin/cos, one length per spring).
struct StepOutputs {
  std::array<double, kLigamentCount> length{}, tension{};
  double internal_energy = 0.0;
};

StepOutputs step_outputs(const ForwardKneeModel& model, const State& state) {
  StepOutputs out;
  const double c = std::cos(state.q[2]), s = std::sin(state.q[2]);
  out.internal_energy = 0.5 * model.tibia_inertia_kgm2 * state.qd[2] * state.qd[2] +
                        0.5 * model.tibia_mass_kg * state.qd.head<2>().squaredNorm();
  for (int j = 0; j < kLigamentCount; ++j) {
    const LigamentSpring& spring = model.ligaments[j];
    const Eigen::Vector2d& rho = spring.tibia_insertion;
    const Eigen::Vector2d insertion(state.q[0] + c * rho.x() - s * rho.y(),
                                    state.q[1] + s * rho.x() + c * rho.y());
    out.length[j] = (spring.femur_origin - insertion).norm();
    const double stretch = out.length[j] - spring.slack_length_m;
    if (stretch > 0.0) {
      out.tension[j] = spring.stiffness_N_per_m2 * stretch * stretch;
      out.internal_energy += out.tension[j] * stretch / 3.0;
    }
  }
  return out;
}

std::string short_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", value);
  return buffer;
}

std::string describe_state(const State& state) {
  return "t = " + short_number(state.t) +
         " s, flexion = " + short_number(pose_of(state).flexion_deg()) +
         " deg, x0 = " + short_number(state.q[0]) + " m, y0 = " + short_number(state.q[1]) +
         " m, xc = " + short_number(state.lambda[0]) +
         " m, x'c = " + short_number(state.lambda[1]) + " m, N = " + short_number(state.lambda[2]) +
         " N";
}

constexpr int kMaxEventsWithoutProgress = 8;
constexpr double kMinEventStep = 1e-3;  // shortest event substep, in steps

// Root of lambda[2] (N in contact, the gap in flight) over the step length: from `from`
// (lambda[2] >= 0) the full step h ends at `end` with lambda[2] < 0. Illinois false position on
// the step length; on return `end` is the state at the crossing, on the admissible side
// (lambda[2] >= 0, at most a rounding-level tolerance from 0). False only on a solver failure.
bool locate_zero_crossing(const KneeContactSystem& system, const numerics::NewmarkOptions& newton,
                          const State& from, double h, State& end,
                          numerics::NewmarkStepReport<3, 3>& report) {
  const double tolerance = system.separated ? 1e-14 : 1e-10;  // m of gap, N of force
  // Substeps shorter than min_step are ill-conditioned (the Newmark accelerations ~ rounding /
  // tau^2): a crossing closer than that to the start is put at the start.
  const double min_step = kMinEventStep * h;
  State admissible = from;
  double a = 0.0, fa = from.lambda[2], b = h, fb = end.lambda[2];
  int side = 0;
  for (int iteration = 0; iteration < 100 && fa > tolerance && b - a > 1e-12 * h; ++iteration) {
    double tau = b - fb * (b - a) / (fb - fa);
    if (!(tau > a && tau < b)) tau = 0.5 * (a + b);
    if (a == 0.0) tau = std::max(tau, min_step);
    if (tau >= b) break;  // the crossing lies within min_step of the start
    State trial = from;
    const auto step = numerics::newmark_step(system, newton, trial, tau);
    report.iterations += step.iterations;
    if (!step.ok()) {
      report = step;
      return false;
    }
    trial.t = from.t + tau;
    const double f = trial.lambda[2];
    if (f < 0.0) {
      b = tau;
      fb = f;
      if (side == -1) fa *= 0.5;
      side = -1;
    } else {
      a = tau;
      fa = f;
      admissible = trial;
      if (side == +1) fb *= 0.5;
      side = +1;
    }
  }
  end = admissible;
  return true;
}

// Normal row G = (m_x, m_y, (T rho'_C) x m) of the contact at the closest points (xc, x'c):
// the gap rate is G qd and the contact force N m acts on the tibia as N G^T.
Eigen::Vector3d normal_row(const ForwardKneeModel& model, const Eigen::Vector3d& q, double xc,
                           double xpc) {
  const double p = model.femur_profile.slope(xc);
  const double inv_norm = 1.0 / std::sqrt(1.0 + p * p);
  const double mx = -p * inv_norm, my = inv_norm;
  const double c = std::cos(q[2]), s = std::sin(q[2]);
  const double f2 = model.tibia_profile.value(xpc);
  const double arm_x = c * xpc - s * f2, arm_y = s * xpc + c * f2;
  return Eigen::Vector3d(mx, my, arm_x * my - arm_y * mx);
}

// Closest points and gap (xc, x'c, g) at a fixed pose q: rows 3-5 of the separated system by
// Newton with the exact (Jet) Jacobian, from `lambda` as the first guess.
bool closest_points(const KneeContactSystem& flight, const Eigen::Vector3d& q, double t,
                    Eigen::Vector3d& lambda) {
  using Jet = ceres::Jet<double, 3>;
  Eigen::Matrix<Jet, 3, 1> qj, zero, lj;
  for (int i = 0; i < 3; ++i) {
    qj[i] = Jet(q[i]);
    zero[i] = Jet(0.0);
  }
  for (int iteration = 0; iteration < 30; ++iteration) {
    for (int i = 0; i < 3; ++i) lj[i] = Jet(lambda[i], i);
    Eigen::Matrix<Jet, 6, 1> r;
    flight.residual(qj, zero, zero, lj, t, r);
    Eigen::Vector3d f;
    Eigen::Matrix3d jacobian;
    for (int i = 0; i < 3; ++i) {
      f[i] = r[3 + i].a;
      jacobian.row(i) = r[3 + i].v.transpose();
    }
    const Eigen::Vector3d step = jacobian.partialPivLu().solve(-f);
    if (!step.allFinite()) return false;
    lambda += step;
    if (step.cwiseAbs().maxCoeff() < 1e-15) return true;
  }
  return true;  // at rounding: the last steps only shuffle the last bits
}

// Generalized applied and ligament forces F(q, t) (the contact excluded): minus rows 0-2 of the
// separated residual at zero acceleration.
Eigen::Vector3d free_forces(const KneeContactSystem& flight, const Eigen::Vector3d& q, double t,
                            const Eigen::Vector3d& lambda) {
  Eigen::Matrix<double, 6, 1> r;
  flight.residual(q, Eigen::Vector3d::Zero().eval(), Eigen::Vector3d::Zero().eval(), lambda, t, r);
  return -r.head<3>();
}

// Impact at the state (flight, gap ~ 0): applies the law's impulse to qd and fills the record.
// A plastic impact closes the contact when the consistent N >= 0 (then `closes`, qdd and
// lambda[2] = N are set); otherwise the state stays in flight (lambda[2] = gap). False when the
// contact geometry cannot be solved.
bool apply_impact(const KneeContactSystem& flight, const ImpactModel& law, State& state,
                  ImpactRecord& record, bool& closes) {
  const ForwardKneeModel& model = *flight.model;
  const Eigen::Vector3d mass(model.tibia_mass_kg, model.tibia_mass_kg, model.tibia_inertia_kgm2);
  const Eigen::Vector3d inverse_mass = mass.cwiseInverse();
  const Eigen::Vector3d row = normal_row(model, state.q, state.lambda[0], state.lambda[1]);
  const auto kinetic = [&](const Eigen::Vector3d& qd) {
    return 0.5 * qd.dot(mass.cwiseProduct(qd));
  };
  record.t_s = state.t;
  record.approach_speed_m_per_s = -row.dot(state.qd);
  record.effective_mass_kg = 1.0 / row.dot(inverse_mass.cwiseProduct(row));
  record.restitution = law.restitution_at(record.approach_speed_m_per_s);
  const double before = kinetic(state.qd);
  const double impulse =
      (1.0 + record.restitution) * record.effective_mass_kg * record.approach_speed_m_per_s;
  state.qd += inverse_mass.cwiseProduct(row) * impulse;
  record.rebound_speed_m_per_s = row.dot(state.qd);
  record.energy_lost_J = before - kinetic(state.qd);
  closes = false;
  if (record.restitution > 0.0) return true;  // rebounds: flight on, the forces do not change
  // Plastic: consistent accelerations of the closed contact, [M -G^T; G 0] (qdd, N) = (F, -h),
  // h = qd' H qd = d/ds (G(q + s qd) qd) at s = 0 by central differences.
  const double s = 1e-6;  // s; displacements ~1e-6 m: truncation ~1e-12, rounding ~1e-10 relative
  Eigen::Vector3d plus = state.lambda, minus = state.lambda;
  if (!closest_points(flight, state.q + s * state.qd, state.t, plus) ||
      !closest_points(flight, state.q - s * state.qd, state.t, minus))
    return false;
  const double curvature_term = (normal_row(model, state.q + s * state.qd, plus[0], plus[1]) -
                                 normal_row(model, state.q - s * state.qd, minus[0], minus[1]))
                                    .dot(state.qd) /
                                (2.0 * s);
  const Eigen::Vector3d force = free_forces(flight, state.q, state.t, state.lambda);
  // Schur complement: N = -(G M^-1 F + h) m_eff; qdd = M^-1 (F + N G^T).
  const double normal =
      -(row.dot(inverse_mass.cwiseProduct(force)) + curvature_term) * record.effective_mass_kg;
  if (!std::isfinite(normal)) return false;
  record.captured = normal >= 0.0;
  if (!record.captured) return true;  // touches with zero normal speed and separates again
  state.qdd = inverse_mass.cwiseProduct(force + normal * row);
  state.a.setConstant(std::numeric_limits<double>::quiet_NaN());  // generalized-alpha restarts
  state.lambda[2] = normal;
  closes = true;
  return true;
}

}  // namespace

const char* stop_name(ForwardStop stop) {
  switch (stop) {
    case ForwardStop::TurningPoint:
      return "turning_point";
    case ForwardStop::EndTime:
      return "end_time";
    case ForwardStop::Hyperextension:
      return "hyperextension_limit";
    case ForwardStop::ContactWouldPull:
      return "contact_would_pull";
    case ForwardStop::SolverFailure:
      return "solver_failure";
  }
  return "unknown";
}

const std::vector<std::string>& forward_columns() {
  static const std::vector<std::string> columns = {"t_s",
                                                   "flexion_deg",
                                                   "x0_m",
                                                   "y0_m",
                                                   "x0_acc_mps2",
                                                   "y0_acc_mps2",
                                                   "alpha_acc_radps2",
                                                   "xc_m",
                                                   "xpc_m",
                                                   "contact_N",
                                                   "lig_MC_N",
                                                   "lig_LC_N",
                                                   "lig_AC_N",
                                                   "lig_PC_N",
                                                   "iterations",
                                                   "energy_internal_J",
                                                   "work_external_J"};
  return columns;
}

const std::vector<std::string>& forward_columns_with_separation() {
  static const std::vector<std::string> columns = [] {
    std::vector<std::string> c = forward_columns();
    c.push_back("gap_m");
    c.push_back("energy_lost_J");
    return c;
  }();
  return columns;
}

ForwardRun run_forward(const ForwardCase& forward_case) {
  validate(forward_case);
  numerics::validate(forward_case.newton);
  ForwardKneeModel model = forward_case.model;
  const KneePose given = initial_pose(model, forward_case.initial_xc_m, forward_case.initial_xpc_m);
  set_slack_lengths(model, given);
  // Pre-strained ligaments: start from their static equilibrium nearest the given pose
  // (forward_knee_static.hpp); the report's zero strain keeps the given pose, N = 0.
  const bool prestrained =
      std::any_of(model.ligaments.begin(), model.ligaments.end(),
                  [](const LigamentSpring& s) { return s.initial_strain != 0; });
  const StaticStart settled = prestrained ? static_equilibrium(model, given, forward_case.source)
                                          : StaticStart{given, 0.0, 0, 0.0};
  const KneePose& start = settled.pose;
  const LoadPulse& pulse = forward_case.pulse;
  const KneeContactSystem in_contact{&model, &pulse, false};
  const KneeContactSystem in_flight{&model, &pulse, true};
  const numerics::NewmarkOptions& newton = forward_case.newton;
  const bool separating = forward_case.unilateral_contact && forward_case.separation;
  const double dt = forward_case.dt_s;

  State state;
  state.q << start.x0, start.y0, start.alpha;
  // At rest, P(0) = 0: springs slack (N = 0) or in static equilibrium (N from it); qdd = 0.
  state.lambda << start.xc, start.xpc, settled.contact_N;
  bool separated = false;

  ForwardRun run;
  run.table.columns = separating ? forward_columns_with_separation() : forward_columns();
  run.ligament_lengths.columns = {"t_s", "len_MC_m", "len_LC_m", "len_AC_m", "len_PC_m"};
  const long max_steps = std::lround(forward_case.end_time_s / dt);
  const std::size_t expected_rows = static_cast<std::size_t>(std::min<long>(max_steps, 200000)) + 1;
  run.table.rows.reserve(expected_rows);
  if (forward_case.record_ligament_lengths) run.ligament_lengths.rows.reserve(expected_rows);

  ForwardSummary& summary = run.summary;
  summary.start_flexion_deg = start.flexion_deg();
  summary.min_flexion_deg = summary.start_flexion_deg;
  summary.peak_contact_N = -std::numeric_limits<double>::infinity();
  summary.min_contact_N = std::numeric_limits<double>::infinity();
  summary.turning_time_s = std::numeric_limits<double>::quiet_NaN();

  double work = 0.0, lost = 0.0;
  // Energy balance from the start: the pre-strained ligaments store energy at t = 0.
  const double initial_energy = step_outputs(model, state).internal_energy;
  long total_iterations = 0, total_jacobians = 0;
  const auto record = [&](const State& s, int iterations) {
    const StepOutputs o = step_outputs(model, s);
    const auto& tension = o.tension;
    const double energy = o.internal_energy;
    const double flexion = pose_of(s).flexion_deg();
    const double contact = separated ? 0.0 : s.lambda[2];
    run.table.rows.push_back({s.t, flexion, s.q[0], s.q[1], s.qdd[0], s.qdd[1], s.qdd[2],
                              s.lambda[0], s.lambda[1], contact, tension[kMC], tension[kLC],
                              tension[kAC], tension[kPC], static_cast<double>(iterations), energy,
                              work});
    if (separating) {
      run.table.rows.back().push_back(separated ? s.lambda[2] : 0.0);
      run.table.rows.back().push_back(lost);
    }
    if (forward_case.record_ligament_lengths)
      run.ligament_lengths.rows.push_back(
          {s.t, o.length[kMC], o.length[kLC], o.length[kAC], o.length[kPC]});
    summary.end_time_s = s.t;
    summary.min_flexion_deg = std::min(summary.min_flexion_deg, flexion);
    for (int j = 0; j < kLigamentCount; ++j)
      summary.peak_ligament_N[j] = std::max(summary.peak_ligament_N[j], tension[j]);
    summary.peak_contact_N = std::max(summary.peak_contact_N, contact);
    summary.min_contact_N = std::min(summary.min_contact_N, contact);
    if (separated) summary.max_gap_m = std::max(summary.max_gap_m, s.lambda[2]);
    if (work > 0.0)
      summary.max_drift_pct = std::max(
          summary.max_drift_pct, 100.0 * std::abs(energy - initial_energy + lost - work) / work);
  };
  record(state, 0);

  summary.stop = ForwardStop::EndTime;
  numerics::NewmarkJacobianCache<3, 3> contact_cache, flight_cache;  // one Newton matrix each
  Eigen::Vector2d force_before = pulse.force(state.t, state.q[2]);
  long grid = 0;            // index of the last grid time reached
  int events_in_a_row = 0;  // events without the time advancing (chatter guard)
  while (grid < max_steps) {
    // Next grid time; a remainder under 1e-3 dt after an event joins the following step.
    long target_index = grid + 1;
    if (target_index * dt - state.t < kMinEventStep * dt && target_index < max_steps)
      ++target_index;
    const double h = static_cast<double>(target_index) * dt - state.t;
    const KneeContactSystem& system = separated ? in_flight : in_contact;
    State next = state;
    auto report =
        numerics::newmark_step(system, newton, next, h, separated ? &flight_cache : &contact_cache);
    const auto fail = [&](const numerics::NewmarkStepReport<3, 3>& r) {
      summary.stop = ForwardStop::SolverFailure;
      run.message = "forward: step to t = " + short_number(r.failed_at) +
                    " s failed: " + numerics::describe(r.status) + " (after " +
                    std::to_string(r.halvings) +
                    " step halvings); last converged state: " + describe_state(r.last_converged);
    };
    if (!report.ok()) {
      fail(report);
      break;
    }
    next.t = static_cast<double>(target_index) * dt;  // no accumulated round-off in the grid
    bool event = false;
    if (forward_case.unilateral_contact && next.lambda[2] < 0.0) {
      if (!separating) {
        summary.stop = ForwardStop::ContactWouldPull;
        run.message =
            "forward: the contact would have to pull (unilateral contact): " +
            describe_state(next) + "; last admissible state: " + describe_state(state) +
            "; the report's model is bilateral (contact: bilateral); contact: separating lets the "
            "tibia fly free and re-contact";
        break;
      }
      // Lift-off (N = 0) or impact (g = 0) inside this step: shorten the step to it.
      numerics::NewmarkStepReport<3, 3> located;
      if (!locate_zero_crossing(system, newton, state, h, next, located)) {
        fail(located);
        break;
      }
      report.iterations += located.iterations;
      event = true;
    }
    if (forward_case.stop_rule == StopRule::TurningPoint &&
        next.t >= forward_case.turning_point_after_s - 1e-9 * dt && next.q[2] > state.q[2]) {
      summary.stop = ForwardStop::TurningPoint;
      summary.turning_time_s = state.t;
      break;
    }
    // The force at the step's start is the last step's end force (one sincos a step).
    const Eigen::Vector2d force_after = pulse.force(next.t, next.q[2]);
    work += 0.5 * (force_before + force_after).dot(next.q.head<2>() - state.q.head<2>()) +
            0.5 * (pulse.moment(state.t) + pulse.moment(next.t)) * (next.q[2] - state.q[2]);
    force_before = force_after;
    total_iterations += report.iterations;
    total_jacobians += report.jacobians;
    const bool advanced = next.t > state.t;  // an event at the step's start adds no row
    if (advanced) {
      ++summary.steps;
      events_in_a_row = 0;
    }
    if (report.halvings > 0) ++summary.halved_steps;
    if (separated) summary.flight_time_s += next.t - state.t;
    state = next;
    if (advanced) record(state, report.iterations);
    if (!event) grid = target_index;
    if (pose_of(state).flexion_deg() < -forward_case.hyperextension_limit_deg) {  // NaN: never
      summary.stop = ForwardStop::Hyperextension;
      break;
    }
    if (!event) continue;
    if (++events_in_a_row > kMaxEventsWithoutProgress) {
      summary.stop = ForwardStop::SolverFailure;
      run.message = "forward: the contact opens and closes without time advancing (chatter) at " +
                    describe_state(state);
      break;
    }
    if (!separated) {  // lift-off: N = 0 here, so the accelerations carry over unchanged
      ++summary.lift_offs;
      separated = true;
      state.lambda[2] = 0.0;  // the gap
      state.lambda_rate.setZero();
      continue;
    }
    ImpactRecord impact;
    bool closes = false;
    if (!apply_impact(in_flight, forward_case.impact, state, impact, closes)) {
      summary.stop = ForwardStop::SolverFailure;
      run.message =
          "forward: no consistent contact state after the impact at " + describe_state(state);
      break;
    }
    state.lambda_rate.setZero();
    ++summary.impacts;
    lost += impact.energy_lost_J;
    summary.energy_lost_J = lost;
    run.impacts.push_back(impact);
    separated = !closes;
  }
  summary.mean_iterations =
      summary.steps > 0 ? static_cast<double>(total_iterations) / summary.steps : 0.0;
  summary.mean_jacobians =
      summary.steps > 0 ? static_cast<double>(total_jacobians) / summary.steps : 0.0;
  return run;
}

const std::vector<std::string>& sweep_columns() {
  static const std::vector<std::string> columns = {
      "shape_code",      "amplitude_N",   "duration_s",      "turning_time_s", "end_time_s",
      "min_flexion_deg", "peak_lig_MC_N", "peak_lig_LC_N",   "peak_lig_AC_N",  "peak_lig_PC_N",
      "peak_contact_N",  "min_contact_N", "mean_iterations", "max_drift_pct"};
  return columns;
}

ForwardSweep run_sweep(const ForwardCase& base, int threads,
                       const std::function<void(const SweepEntry&, int, int)>& progress) {
  ForwardSweep sweep;
  for (PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine})
    for (double amplitude : {20.0, 60.0, 100.0, 140.0, 180.0})
      for (double duration : {0.05, 0.10, 0.15})
        sweep.entries.push_back({shape, amplitude, duration, {}, {}});
  const int total = static_cast<int>(sweep.entries.size());
  std::mutex lock;
  int done = 0;
  const auto work = [&](int first, int stride) {
    for (int i = first; i < total; i += stride) {
      SweepEntry& entry = sweep.entries[i];
      ForwardCase c = base;
      c.pulse.shape = entry.shape;
      c.pulse.amplitude_N = entry.amplitude_N;
      c.pulse.duration_s = entry.duration_s;
      const ForwardRun run = run_forward(c);
      entry.summary = run.summary;
      entry.message = run.message;
      const std::lock_guard<std::mutex> guard(lock);
      ++done;
      if (progress) progress(entry, done, total);
    }
  };
  const int workers = std::clamp(threads, 1, total);
  if (workers == 1) {
    work(0, 1);
  } else {
    std::vector<std::thread> pool;
    for (int w = 0; w < workers; ++w) pool.emplace_back(work, w, workers);
    for (auto& thread : pool) thread.join();
  }
  sweep.table.columns = sweep_columns();
  for (const auto& e : sweep.entries) {
    const ForwardSummary& s = e.summary;
    sweep.table.add_row({e.shape == PulseShape::Rectangular ? 0.0 : 1.0, e.amplitude_N,
                         e.duration_s, s.turning_time_s, s.end_time_s, s.min_flexion_deg,
                         s.peak_ligament_N[kMC], s.peak_ligament_N[kLC], s.peak_ligament_N[kAC],
                         s.peak_ligament_N[kPC], s.peak_contact_N, s.min_contact_N,
                         s.mean_iterations, s.max_drift_pct});
  }
  return sweep;
}

}  // namespace jointload::lowerlimb
