#include "dynamics/simulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dynamics/equations.hpp"
#include "numerics/newmark.hpp"

namespace jointload::dynamics {
namespace {

using Vector = Eigen::VectorXd;

// The model's residual in a system of N >= n coordinates and M >= m algebraic unknowns (the top of
// this file's header): rows 0..n-1 and N..N+m-1 are kane_residual's, the rest pin the unused
// unknowns to zero.
template <int N, int M>
struct PaddedSystem {
  static constexpr int kDynamic = N;
  static constexpr int kAlgebraic = M;
  const ForwardModel* model = nullptr;
  int n = 0, m = 0;
  double coordinate_scale = 1.0, multiplier_scale = 1.0, generalized_force_scale = 1.0;

  template <class T>
  void residual(const Eigen::Matrix<T, N, 1>& q, const Eigen::Matrix<T, N, 1>& qd,
                const Eigen::Matrix<T, N, 1>& qdd, const Eigen::Matrix<T, M, 1>& x, double t,
                Eigen::Matrix<T, N + M, 1>& r) const {
    Eigen::Matrix<T, N + M, 1> inner;
    kane_residual<T>(*model, q, qd, qdd, x, t, inner);
    for (int i = 0; i < N; ++i) r[i] = i < n ? inner[i] : q[i];
    for (int j = 0; j < M; ++j) r[N + j] = j < m ? inner[n + j] : x[j];
  }
  Eigen::Matrix<double, N + M, 1> unknown_scale() const {
    Eigen::Matrix<double, N + M, 1> s;
    s.template head<N>().setConstant(coordinate_scale);
    for (int j = 0; j < M; ++j)
      s[N + j] = j < m && model->is_multiplier(j) ? multiplier_scale : coordinate_scale;
    return s;
  }
  Eigen::Matrix<double, N + M, 1> residual_scale() const {
    Eigen::Matrix<double, N + M, 1> s;
    s.template head<N>().setConstant(generalized_force_scale);
    s.template tail<M>().setConstant(1e-300);  // constraints: always solved to rounding
    return s;
  }
};

std::string state_text(const Vector& q) {
  std::ostringstream s;
  s.precision(6);
  s << "q = [";
  for (int i = 0; i < q.size(); ++i) s << (i ? ", " : "") << q[i];
  s << "]";
  return s.str();
}

double dissipated_power(const ForwardModel& model, const Vector& q, const Vector& qd, double t) {
  double p = element_books(model, q, qd, t).dissipated_power_W;
  for (const CoordinateSpring& s : model.coordinate_springs())
    p += s.damping * qd[s.coordinate] * qd[s.coordinate];
  return p;
}

template <int N, int M>
Simulation run(const ForwardModel& model, const Vector& q0, const Vector& qd0,
               const Vector& algebraic0, const SimulationSettings& settings) {
  const int n = model.coordinate_count(), m = model.algebraic_count();
  PaddedSystem<N, M> system;
  system.model = &model;
  system.n = n;
  system.m = m;
  system.coordinate_scale = settings.coordinate_scale;
  system.multiplier_scale = settings.multiplier_scale;
  system.generalized_force_scale = settings.generalized_force_scale;
  numerics::NewmarkOptions options;
  options.increment_tolerance = settings.increment_tolerance;
  options.max_halvings = settings.max_halvings;
  if (settings.integrator == Integrator::GeneralizedAlpha)
    options = numerics::generalized_alpha(settings.rho_infinity, options);

  bool surface = false;
  for (const Constraint& c : model.constraints())
    surface = surface || c.kind == ConstraintKind::SurfaceContact;
  Vector qdd, x = algebraic0.size() == m ? algebraic0 : Vector(Vector::Zero(m));
  if (surface) {
    consistent_start(model, q0, qd0, 0.0, qdd, x);
  } else {
    Vector lambda;
    accelerations(model, q0, qd0, 0.0, qdd, lambda);
    x = lambda;
  }

  numerics::NewmarkState<N, M> s;
  s.q.head(n) = q0;
  s.qd.head(n) = qd0;
  s.qdd.head(n) = qdd;
  s.lambda.head(m) = x;

  Simulation out;
  out.padded_coordinates = N;
  out.padded_algebraic = M;
  double last_work_power = 0.0, last_dissipation = 0.0;
  const auto record = [&](int iterations) {
    SimulationSample sample;
    sample.t = s.t;
    sample.q = s.q.head(n);
    sample.qd = s.qd.head(n);
    sample.qdd = s.qdd.head(n);
    sample.algebraic = s.lambda.head(m);
    sample.energy = energy(model, sample.q, sample.qd);
    sample.iterations = iterations;
    const double work_power = applied_power(model, sample.q, sample.qd, s.t) +
                              drive_power(model, sample.qd, sample.algebraic);
    const double dissipation = dissipated_power(model, sample.q, sample.qd, s.t);
    if (!out.samples.empty()) {
      const SimulationSample& last = out.samples.back();
      const double h = sample.t - last.t;
      sample.work_J = last.work_J + 0.5 * h * (work_power + last_work_power);
      sample.dissipated_J = last.dissipated_J + 0.5 * h * (dissipation + last_dissipation);
    }
    last_work_power = work_power;
    last_dissipation = dissipation;
    out.samples.push_back(std::move(sample));
  };
  record(0);
  const int steps = static_cast<int>(std::floor(settings.duration_s / settings.dt_s + 1e-9));
  out.samples.reserve(static_cast<std::size_t>(steps) + 1);
  for (int k = 1; k <= steps; ++k) {
    const auto report = numerics::newmark_step(system, options, s, settings.dt_s);
    if (!report.ok()) {
      std::ostringstream why;
      why << "the step to t = " << report.failed_at << " s did not converge ("
          << numerics::describe(report.status) << ", " << to_string(settings.integrator)
          << ", dt = " << settings.dt_s << " s, halved " << settings.max_halvings
          << " times); last converged state at t = " << report.last_converged.t
          << " s: " << state_text(report.last_converged.q.head(n));
      out.failure = why.str();
      break;
    }
    s.t = k * settings.dt_s;  // no drift of the time grid from repeated addition
    if (report.halvings > 0) ++out.halved_steps;
    record(report.iterations);
  }
  return out;
}

}  // namespace

const char* to_string(Integrator integrator) {
  return integrator == Integrator::Newmark ? "newmark" : "generalized-alpha";
}

void validate(const SimulationSettings& s) {
  if (!(s.dt_s > 0.0) || !std::isfinite(s.dt_s))
    throw std::invalid_argument("dt must be a finite time > 0 s");
  if (!(s.duration_s >= s.dt_s) || !std::isfinite(s.duration_s))
    throw std::invalid_argument("duration must be finite and at least one time step");
  if (s.duration_s / s.dt_s > 1e7)
    throw std::invalid_argument("duration / dt is more than 1e7 steps");
  if (!(s.rho_infinity >= 0.0 && s.rho_infinity <= 1.0))
    throw std::invalid_argument("rho_infinity must lie in [0, 1]");
  if (!(s.increment_tolerance > 0.0 && s.increment_tolerance < 1.0))
    throw std::invalid_argument("the Newton increment tolerance must lie in (0, 1)");
  if (s.max_halvings < 0 || s.max_halvings > 20)
    throw std::invalid_argument("max_halvings must lie in 0..20");
  for (double scale : {s.coordinate_scale, s.multiplier_scale, s.generalized_force_scale})
    if (!(scale > 0.0) || !std::isfinite(scale))
      throw std::invalid_argument("the Newton scales must be finite and > 0");
}

double applied_power(const ForwardModel& model, const Vector& q, const Vector& qd, double t) {
  Kinematics<double> k;
  body_kinematics<double>(model, q, qd, Vector(Vector::Zero(q.size())), k);
  double p = 0.0;
  for (const KnownLoad& l : model.known_loads()) {
    if (l.is_torque) {
      if (l.body == kGround) continue;
      const BodyKinematics<double>& b = k[l.body.index];
      const Vector3 torque = l.in_body_axes ? Vector3(b.rotation * l.value(t)) : l.value(t);
      p += torque.dot(b.angular_velocity);
      continue;
    }
    const ForwardPoint& point = model.point(l.point);
    if (point.body == kGround) continue;
    const BodyKinematics<double>& b = k[point.body.index];
    const Vector3 arm = b.rotation * point.position;
    const Vector3 force = l.in_body_axes ? Vector3(b.rotation * l.value(t)) : l.value(t);
    p += force.dot(b.velocity + b.angular_velocity.cross(arm));
  }
  return p;
}

Simulation simulate(const ForwardModel& model, const Vector& q0, const Vector& qd0,
                    const Vector& algebraic0, const SimulationSettings& settings) {
  model.check_complete();
  validate(settings);
  const int n = model.coordinate_count(), m = model.algebraic_count();
  if (q0.size() != n || qd0.size() != n)
    throw std::invalid_argument("dynamics::simulate: q0 and qd0 need " + std::to_string(n) +
                                " entries");
  if (n <= 6 && m <= 6) return run<6, 6>(model, q0, qd0, algebraic0, settings);
  if (n <= 12 && m <= 12) return run<12, 12>(model, q0, qd0, algebraic0, settings);
  throw std::invalid_argument("dynamics::simulate: " + std::to_string(n) + " coordinates and " +
                              std::to_string(m) +
                              " algebraic unknowns; at most 12 of each (dynamics/simulation.hpp)");
}

}  // namespace jointload::dynamics
