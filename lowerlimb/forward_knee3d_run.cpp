#include "lowerlimb/forward_knee3d_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/forward_dynamics.hpp"
#include "dynamics/forward_system.hpp"

namespace jointload::lowerlimb {
namespace {

constexpr int kN = 6;
constexpr int kM = 5 * kCondyleCount;
using System = dynamics::ForwardSystem<kN, kM>;
using State = numerics::NewmarkState<kN, kM>;
using Vector6 = Eigen::Matrix<double, kN, 1>;
constexpr double kDegree = M_PI / 180.0;
constexpr int kMaxEventsWithoutProgress = 20;

// Partial velocities of the tibia's mass centre and angular velocity (N components): the motion
// qd = e_r at rest.
struct Partials {
  std::array<Eigen::Vector3d, kN> v, w;
  Eigen::Matrix3d rotation;
  Eigen::Vector3d centre;
};
Partials partials(const dynamics::ForwardModel& model, const Vector6& q) {
  Partials p;
  dynamics::Kinematics<double> k;
  const Vector6 zero = Vector6::Zero();
  dynamics::body_kinematics<double>(model, q, zero, zero, k);
  p.rotation = k[0].rotation;
  p.centre = k[0].position;
  for (int r = 0; r < kN; ++r) {
    Vector6 unit = Vector6::Zero();
    unit[r] = 1.0;
    dynamics::body_kinematics<double>(model, q, unit, zero, k);
    p.v[r] = k[0].velocity;
    p.w[r] = k[0].angular_velocity;
  }
  return p;
}

// Generalized force of the pulse at (q, t).
Vector6 pulse_generalized_force(const Partials& p, const Knee3dPulse& pulse, double t) {
  const double s = pulse.shape.shape_at(t);
  const Eigen::Vector3d f = p.rotation * pulse.force_N * s, m = p.rotation * pulse.torque_Nm * s;
  Vector6 out;
  for (int r = 0; r < kN; ++r) out[r] = p.v[r].dot(f) + p.w[r].dot(m);
  return out;
}

// Contact point (N components, on the femur's surface) and the femur's outward normal of a
// contact at the state's patch coordinates.
struct ContactGeometry {
  Eigen::Vector3d femur_point, tibia_point_body, normal, femur_patch_point;
};
ContactGeometry contact_geometry(const dynamics::ForwardModel& model, const Vector6& q,
                                 const State::AlgebraicVector& x, int c) {
  dynamics::Kinematics<double> k;
  const Vector6 zero = Vector6::Zero();
  dynamics::body_kinematics<double>(model, q, zero, zero, k);
  dynamics::PatchPoint<double> a, b;
  dynamics::surface_contact(model.constraints()[c], k, x, a, b);
  ContactGeometry g;
  g.femur_point = a.point;
  g.normal = a.normal;
  g.tibia_point_body = k[0].rotation.transpose() * (b.point - k[0].position);
  return g;
}

// G row of contact c: n_A . v_r(C), C the tibia's material point at the contact.
Vector6 contact_row(const dynamics::ForwardModel& model, const Partials& p, const Vector6& q,
                    const State::AlgebraicVector& x, int c) {
  const ContactGeometry g = contact_geometry(model, q, x, c);
  const Eigen::Vector3d arm = g.femur_point - p.centre;
  Vector6 row;
  for (int r = 0; r < kN; ++r) row[r] = g.normal.dot(p.v[r] + p.w[r].cross(arm));
  return row;
}

std::string state_text(const State& s) {
  std::string out = "t = " + format_significant(s.t, 6) + " s, q = (";
  for (int i = 0; i < kN; ++i) out += (i ? ", " : "") + format_significant(s.q[i], 6);
  out += "), contact forces/gaps = (" + format_significant(s.lambda[0], 6) + ", " +
         format_significant(s.lambda[5], 6) + ")";
  return out;
}

}  // namespace

std::vector<std::string> forward3d_columns(const Knee3dModel& model) {
  std::vector<std::string> c = {
      "t_s",         "tibia_x_m",   "tibia_y_m",   "tibia_z_m", "euler_z_deg",
      "euler_x_deg", "euler_y_deg", "flexion_deg", "varus_deg", "internal_rotation_deg"};
  for (const char* name : kCondyleNames) {
    const std::string n = name;
    for (const char* s : {"_contact_N", "_gap_m", "_femur_x_m", "_femur_y_m", "_femur_z_m",
                          "_tibia_x_m", "_tibia_y_m", "_tibia_z_m"})
      c.push_back(n + s);
  }
  for (const Knee3dLigament& l : model.ligaments) c.push_back("lig_" + l.name + "_N");
  for (const char* s :
       {"kinetic_J", "elastic_J", "work_J", "energy_lost_J", "energy_balance_J", "iterations"})
    c.push_back(s);
  return c;
}

Knee3dRun run_forward3d(const Knee3dCase& knee_case) {
  validate(knee_case);
  numerics::validate(knee_case.newton);
  Knee3dRun run;
  run.model = knee_case.model;
  Knee3dModel& model = run.model;
  run.start_pose =
      solve_contact_pose(model, knee_case.start, knee_case.start_guess, knee_case.source);
  set_reference_lengths(model, knee_case.ligament_reference, run.start_pose.q,
                        knee_case.reference_pose.q);
  Knee3dSystem built = build_knee3d(model, knee_case.pulse);
  dynamics::ForwardModel& engine = built.model;
  const double dt = knee_case.dt_s;

  State state;
  state.q = run.start_pose.q;
  {
    Eigen::VectorXd q = state.q, qd = Eigen::VectorXd::Zero(kN), qdd(kN), x(kM);
    for (int c = 0; c < kCondyleCount; ++c) {
      x[5 * c] = 0.0;
      x.segment<4>(5 * c + 1) = run.start_pose.patch[c];
    }
    dynamics::consistent_start(engine, q, qd, 0.0, qdd, x);
    state.qdd = qdd;
    state.lambda = x;
  }
  std::array<bool, kCondyleCount> released{false, false};

  run.table.columns = forward3d_columns(model);
  Knee3dSummary& summary = run.summary;
  summary.start = anatomical_angles(model, state.q);
  summary.min_flexion_deg = summary.start.flexion_deg;
  summary.turning_time_s = std::numeric_limits<double>::quiet_NaN();
  summary.peak_ligament_N.assign(model.ligaments.size(), 0.0);
  for (int c = 0; c < kCondyleCount; ++c) {
    summary.peak_contact_N[c] = -std::numeric_limits<double>::infinity();
    summary.min_contact_N[c] = std::numeric_limits<double>::infinity();
  }
  const dynamics::Energy energy0 = dynamics::energy(engine, state.q, Eigen::VectorXd(state.qd));
  const double internal0 = energy0.kinetic + energy0.elastic;
  double work = 0.0, lost = 0.0;
  long total_iterations = 0, total_jacobians = 0;

  const auto record = [&](const State& s, int iterations) {
    const Knee3dAngles a = anatomical_angles(model, s.q);
    std::vector<double> row = {s.t,
                               s.q[0],
                               s.q[1],
                               s.q[2],
                               s.q[3] / kDegree,
                               s.q[4] / kDegree,
                               s.q[5] / kDegree,
                               a.flexion_deg,
                               a.varus_deg,
                               a.internal_rotation_deg};
    row.reserve(run.table.columns.size());
    for (int c = 0; c < kCondyleCount; ++c) {
      const double force = released[c] ? 0.0 : s.lambda[5 * c];
      const double gap = released[c] ? s.lambda[5 * c] : 0.0;
      const ContactGeometry g = contact_geometry(engine, s.q, s.lambda, c);
      row.insert(row.end(),
                 {force, gap, g.femur_point.x(), g.femur_point.y(), g.femur_point.z(),
                  g.tibia_point_body.x(), g.tibia_point_body.y(), g.tibia_point_body.z()});
      summary.peak_contact_N[c] = std::max(summary.peak_contact_N[c], force);
      summary.min_contact_N[c] = std::min(summary.min_contact_N[c], force);
      summary.max_gap_m = std::max(summary.max_gap_m, gap);
    }
    const std::vector<double> lengths = ligament_lengths(model, s.q);
    for (std::size_t i = 0; i < model.ligaments.size(); ++i) {
      const double tension =
          forces::ligament_tension(model.ligaments[i].law, lengths[i], 0.0).elastic;
      row.push_back(tension);
      summary.peak_ligament_N[i] = std::max(summary.peak_ligament_N[i], tension);
    }
    const dynamics::Energy e = dynamics::energy(engine, s.q, Eigen::VectorXd(s.qd));
    const double balance = e.kinetic + e.elastic - internal0 + lost - work;
    row.insert(row.end(),
               {e.kinetic, e.elastic, work, lost, balance, static_cast<double>(iterations)});
    run.table.rows.push_back(std::move(row));
    summary.end_time_s = s.t;
    summary.min_flexion_deg = std::min(summary.min_flexion_deg, a.flexion_deg);
    summary.max_abs_varus_deg = std::max(summary.max_abs_varus_deg, std::abs(a.varus_deg));
    summary.max_abs_internal_rotation_deg =
        std::max(summary.max_abs_internal_rotation_deg, std::abs(a.internal_rotation_deg));
    if (work > 0.0)
      summary.max_drift_pct = std::max(summary.max_drift_pct, 100.0 * std::abs(balance) / work);
    // Contact rows at the recorded state (they are solved to rounding; this says how well).
    Eigen::Matrix<double, kN + kM, 1> r;
    const Vector6 zero = Vector6::Zero();
    dynamics::kane_residual<double>(engine, s.q, zero, zero, s.lambda, s.t, r);
    for (int c = 0; c < kCondyleCount; ++c)
      for (int i = 0; i < 3; ++i)
        summary.max_constraint_residual_m =
            std::max(summary.max_constraint_residual_m, std::abs(r[kN + 5 * c + i]));
  };
  record(state, 0);

  System system(engine);
  system.coordinate_scale = 0.01;
  system.multiplier_scale = 10.0;
  system.generalized_force_scale = 1e-3;
  const numerics::NewmarkOptions& newton = knee_case.newton;
  numerics::NewmarkJacobianCache<kN, kM> cache;
  const auto refresh = [&] {
    system = System(engine);
    system.coordinate_scale = 0.01;
    system.multiplier_scale = 10.0;
    system.generalized_force_scale = 1e-3;
    cache = numerics::NewmarkJacobianCache<kN, kM>();
  };
  Vector6 force_before = pulse_generalized_force(partials(engine, state.q), knee_case.pulse, 0.0);
  const long max_steps = std::lround(knee_case.end_time_s / dt);
  long grid = 0;
  int events_in_a_row = 0;
  summary.stop = ForwardStop::EndTime;
  const auto fail = [&](const numerics::NewmarkStepReport<kN, kM>& r) {
    summary.stop = ForwardStop::SolverFailure;
    run.message = "forward3d: step to t = " + format_significant(r.failed_at, 6) +
                  " s failed: " + numerics::describe(r.status) + " (after " +
                  std::to_string(r.halvings) +
                  " step halvings); last converged state: " + state_text(r.last_converged);
  };
  // The smallest unilateral value (a closed contact's force, a released one's gap) and which.
  const auto lowest = [&](const State& s, int& which) {
    double low = std::numeric_limits<double>::infinity();
    which = -1;
    for (int c = 0; c < kCondyleCount; ++c)
      if (s.lambda[5 * c] < low) {
        low = s.lambda[5 * c];
        which = c;
      }
    return low;
  };
  // The flexion's first direction of motion (+1 flexing, -1 extending): the turning point is
  // where it reverses (the 2-D model's rule for its extending pulse).
  double direction = 0.0;
  const auto off_patch = [&](const State& s) -> std::string {
    for (int c = 0; c < kCondyleCount; ++c) {
      const auto& x = s.lambda;
      if (!model.femur_surfaces[c].in_patch(x[5 * c + 1], x[5 * c + 2]))
        return std::string(kCondyleNames[c]) +
               " contact left the femoral patch (x, z = " + format_significant(x[5 * c + 1], 4) +
               ", " + format_significant(x[5 * c + 2], 4) + " m)";
      if (!model.tibia_surfaces[c].in_patch(x[5 * c + 3], x[5 * c + 4]))
        return std::string(kCondyleNames[c]) +
               " contact left the tibial patch (x', z' = " + format_significant(x[5 * c + 3], 4) +
               ", " + format_significant(x[5 * c + 4], 4) + " m)";
    }
    return {};
  };
  while (grid < max_steps) {
    long target = grid + 1;
    if (target * dt - state.t < 1e-3 * dt && target < max_steps) ++target;
    const double h = static_cast<double>(target) * dt - state.t;
    State next = state;
    auto report = numerics::newmark_step(system, newton, next, h, &cache);
    if (!report.ok()) {
      fail(report);
      break;
    }
    next.t = static_cast<double>(target) * dt;
    bool event = false;
    int which = -1;
    if (knee_case.unilateral_contact && lowest(next, which) < 0.0) {
      // The contact whose force (closed) or gap (released) goes below 0 first: Illinois on the
      // step length for the zero of its value; at 0 already at the step's start (a contact
      // that would pull from rest), the event is at the start.
      const int c = which;
      const auto value = [&](const State& s) { return s.lambda[5 * c]; };
      double a = 0.0, fa = value(state), b = h, fb = value(next);
      int side = 0;
      bool located = false;
      if (!(fa > 1e-12 * (1.0 + std::abs(fb)))) {
        next = state;
        located = true;
      }
      for (int iteration = 0; iteration < 80 && !located; ++iteration) {
        const double m = (a * fb - b * fa) / (fb - fa);
        if (!(m > a && m < b)) break;
        State trial = state;
        const auto r = numerics::newmark_step(system, newton, trial, m, nullptr);
        if (!r.ok()) break;
        trial.t = state.t + m;
        const double fm = value(trial);
        report.iterations += r.iterations;
        next = trial;
        if (std::abs(fm) < 1e-9 || b - a < 1e-12 * dt) {
          located = fm <= 1e-9 || b - a < 1e-12 * dt;
          if (located) break;
        }
        if (fm < 0.0) {
          b = m;
          fb = fm;
          if (side == -1) fa *= 0.5;
          side = -1;
        } else {
          a = m;
          fa = fm;
          if (side == +1) fb *= 0.5;
          side = +1;
        }
      }
      if (!located) {
        summary.stop = ForwardStop::SolverFailure;
        run.message = "forward3d: could not locate the " + std::string(kCondyleNames[c]) +
                      " contact's lift-off or re-contact after " + state_text(state);
        break;
      }
      which = c;
      event = true;
    }
    const double flexion_step = anatomical_angles(model, next.q).flexion_deg -
                                anatomical_angles(model, state.q).flexion_deg;
    if (direction == 0.0 && flexion_step != 0.0) direction = flexion_step > 0.0 ? 1.0 : -1.0;
    if (knee_case.stop_rule == StopRule::TurningPoint &&
        next.t >= knee_case.turning_point_after_s - 1e-9 * dt && direction * flexion_step < 0.0) {
      summary.stop = ForwardStop::TurningPoint;
      summary.turning_time_s = state.t;
      break;
    }
    if (const std::string off = off_patch(next); !off.empty()) {
      summary.stop = ForwardStop::SolverFailure;
      run.message = "forward3d: at t = " + format_significant(next.t, 6) + " s the " + off +
                    " (the surface fit holds only there); last state inside: " + state_text(state);
      break;
    }
    const Vector6 force_after =
        pulse_generalized_force(partials(engine, next.q), knee_case.pulse, next.t);
    work += 0.5 * (force_before + force_after).dot(next.q - state.q);
    force_before = force_after;
    total_iterations += report.iterations;
    total_jacobians += report.jacobians;
    const bool advanced = next.t > state.t;
    if (advanced) {
      ++summary.steps;
      events_in_a_row = 0;
    }
    if (report.halvings > 0) ++summary.halved_steps;
    state = next;
    if (!event) grid = target;
    if (event) {
      if (++events_in_a_row > kMaxEventsWithoutProgress) {
        summary.stop = ForwardStop::SolverFailure;
        run.message = "forward3d: a contact opens and closes without time advancing (chatter) at " +
                      state_text(state);
        break;
      }
      const int c = which;
      Knee3dEvent e;
      e.t_s = state.t;
      e.condyle = kCondyleNames[c];
      if (!released[c]) {  // lift-off: force 0 here, accelerations carry over
        e.kind = "lift_off";
        released[c] = true;
        engine.set_released(c, true);
        state.lambda[5 * c] = 0.0;
        ++summary.lift_offs;
      } else {  // re-contact: plastic impact, then consistent accelerations and forces
        e.kind = "impact";
        const Partials p = partials(engine, state.q);
        const Eigen::MatrixXd mass = dynamics::mass_matrix(engine, Eigen::VectorXd(state.q));
        // The impulse keeps the normal velocity of every closed contact at 0 and stops the
        // closing one; a released contact touching at the same instant (gap under 1 nm,
        // approaching: e.g. the mirror-symmetric planar limit) closes with it.
        std::vector<int> rows = {c};
        const int other = 1 - c;
        bool other_closes = false;
        if (released[other] && std::abs(state.lambda[5 * other]) < 1e-9 &&
            contact_row(engine, p, state.q, state.lambda, other).dot(state.qd) < 0.0)
          other_closes = true;
        if (!released[other] || other_closes) rows.push_back(other);
        Eigen::MatrixXd g(rows.size(), kN);
        for (std::size_t i = 0; i < rows.size(); ++i)
          g.row(i) = contact_row(engine, p, state.q, state.lambda, rows[i]).transpose();
        const Eigen::VectorXd qd_before = state.qd;
        const Eigen::MatrixXd m_inv_gt = mass.ldlt().solve(g.transpose());
        const Eigen::VectorXd impulse = (g * m_inv_gt).ldlt().solve(-g * qd_before);
        const Eigen::VectorXd qd_after = qd_before + m_inv_gt * impulse;
        e.approach_m_per_s = -(g.row(0) * qd_before)(0);
        e.energy_lost_J =
            0.5 * qd_before.dot(mass * qd_before) - 0.5 * qd_after.dot(mass * qd_after);
        lost += e.energy_lost_J;
        summary.energy_lost_J = lost;
        ++summary.impacts;
        released[c] = false;
        engine.set_released(c, false);
        if (other_closes) {
          released[other] = false;
          engine.set_released(other, false);
        }
        state.qd = qd_after;
        Eigen::VectorXd q = state.q, qd = state.qd, qdd(kN), x = state.lambda;
        x[5 * c] = 0.0;
        if (other_closes) x[5 * other] = 0.0;
        dynamics::consistent_start(engine, q, qd, state.t, qdd, x);
        state.qdd = qdd;
        state.lambda = x;
        // A closed contact that would pull flies on from gap 0 (and the rest is solved again).
        bool changed = false;
        for (const int k : rows)
          if (!released[k] && x[5 * k] < 0.0) {
            released[k] = true;
            engine.set_released(k, true);
            x[5 * k] = 0.0;
            changed = true;
          }
        if (changed) {
          dynamics::consistent_start(engine, q, qd, state.t, qdd, x);
          state.qdd = qdd;
          state.lambda = x;
        }
      }
      state.lambda_rate.setZero();
      state.a.setConstant(std::numeric_limits<double>::quiet_NaN());
      run.events.push_back(e);
      refresh();
    }
    if (advanced) record(state, report.iterations);
  }
  summary.work_J = work;
  summary.mean_iterations =
      summary.steps > 0 ? static_cast<double>(total_iterations) / summary.steps : 0.0;
  summary.mean_jacobians =
      summary.steps > 0 ? static_cast<double>(total_jacobians) / summary.steps : 0.0;
  return run;
}

}  // namespace jointload::lowerlimb
