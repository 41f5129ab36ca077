#include "upperlimb/elbow_run.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "dynamics/equations.hpp"
#include "dynamics/forward_dynamics.hpp"
#include "dynamics/forward_system.hpp"
#include "numerics/newmark.hpp"

namespace jointload::upperlimb {

namespace {

using Vector = Eigen::VectorXd;

struct BoneFrame {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d origin;
};

BoneFrame frame(const dynamics::Kinematics<double>& k, kane::BodyId body,
                const Eigen::Vector3d& origin_from_g) {
  const auto& b = k[body.index];
  return {b.rotation, b.position + b.rotation * origin_from_g};
}

}  // namespace

ElbowRun run_elbow_protocol(const ElbowModel& em) {
  constexpr int N = kElbowCoordinates, M = kElbowAlgebraic;
  const dynamics::ForwardModel& m = em.model;
  dynamics::ForwardSystem<N, M> system(m);
  system.coordinate_scale = 0.01;
  system.multiplier_scale = 10.0;
  system.generalized_force_scale = 1.0;
  numerics::NewmarkOptions options;
  options.increment_tolerance = 1e-9;
  options.max_halvings = 12;  // kinks of the laws (slack-taut, contact onset) may need short steps
  numerics::NewmarkState<N, M> s;
  Vector q = Vector::Zero(N), qd = Vector::Zero(N), qdd, lambda;
  dynamics::accelerations(m, q, qd, 0.0, qdd, lambda);
  s.qdd = qdd;
  s.lambda = lambda;
  numerics::NewmarkJacobianCache<N, M> cache;
  ElbowRun run;
  for (int i = 0; i < static_cast<int>(em.elements.size()); ++i)
    if (em.elements[i].role == ElementRole::kTriceps) run.triceps_element = i;

  const double dt = em.time_step_s;
  const int settle_steps = static_cast<int>(std::ceil(em.settle_s / dt - 1e-9));
  const int period_steps = static_cast<int>(std::lround(em.period_s / dt));
  const double start_t = settle_steps * dt;
  if (settle_steps * dt > em.settle_s + 1e-12 || std::abs(period_steps * dt - em.period_s) > 1e-9)
    throw InputError("elbow: tester.time_step_s must divide settle_s and the period");

  dynamics::Energy e0;
  double last_drive_power = 0.0, last_dissipation = 0.0, work = 0.0, dissipated = 0.0;
  const auto record = [&](double t, const Vector& qv, const Vector& qdv, const Vector& lv) {
    dynamics::Kinematics<double> k;
    dynamics::body_kinematics<double>(m, qv, qdv, Vector(Vector::Zero(N)), k);
    const BoneFrame h = frame(k, em.humerus, em.humerus_origin);
    const BoneFrame u = frame(k, em.ulna, em.ulna_origin);
    const BoneFrame r = frame(k, em.radius, em.radius_origin);
    ElbowSample sample;
    sample.t = t - start_t;
    sample.ram_m = qv[kRamCoordinate];
    sample.rotation_rad = qv[kRotationCoordinate];
    sample.ulna_translation = h.rotation.transpose() * (u.origin - h.origin);
    sample.radius_translation = h.rotation.transpose() * (r.origin - h.origin);
    sample.ulna_angles = body_xyz_angles(h.rotation.transpose() * u.rotation);
    sample.radius_angles = body_xyz_angles(h.rotation.transpose() * r.rotation);
    sample.ram_force_N = lv[0];
    sample.ram_torque_N_m = lv[1];
    const std::vector<dynamics::ElementLoads> loads = dynamics::element_loads(m, qv, qdv, t);
    double stored = 0.0, power = 0.0;
    for (const auto& l : loads) {
      sample.element_N.push_back(l.magnitude_N);
      stored += l.stored_energy_J;
      power += l.dissipated_power_W;
    }
    const dynamics::Energy e = dynamics::energy(m, qv, qdv);
    const double drive_power = dynamics::drive_power(m, qdv, lv);
    if (run.samples.empty()) {
      e0 = e;
      e0.elastic = stored;
    } else {
      work += 0.5 * (drive_power + last_drive_power) * dt;
      run.ram_throughput_J += 0.5 * (std::abs(drive_power) + std::abs(last_drive_power)) * dt;
      dissipated += 0.5 * (power + last_dissipation) * dt;
    }
    last_drive_power = drive_power;
    last_dissipation = power;
    sample.kinetic_J = e.kinetic - e0.kinetic;
    sample.gravity_J = e.gravity - e0.gravity;
    sample.stored_J = stored - e0.elastic;
    sample.dissipated_J = dissipated;
    sample.ram_work_J = work;
    run.worst_books_error_J = std::max(run.worst_books_error_J, std::abs(sample.books_error_J()));
    run.samples.push_back(std::move(sample));
  };

  for (int step = 1; step <= settle_steps + period_steps; ++step) {
    const auto report = numerics::newmark_step(system, options, s, dt, &cache);
    if (!report.ok())
      throw NumericalError("elbow: specimen " + std::to_string(em.specimen) + " (" +
                           em.variant.label() +
                           "): the step to t = " + std::to_string(report.failed_at - start_t) +
                           " s did not converge: " + numerics::describe(report.status));
    run.newton_iterations += report.iterations;
    run.fresh_jacobians += report.jacobians;
    ++run.steps;
    if (step >= settle_steps) record(s.t, s.q, s.qd, s.lambda);
  }
  return run;
}

}  // namespace jointload::upperlimb
