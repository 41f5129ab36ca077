#include "dynamics/forward_dynamics.hpp"

#include <ceres/jet.h>

#include <stdexcept>
#include <string>

#include "dynamics/equations.hpp"

namespace jointload::dynamics {

namespace {
using Vector = Eigen::VectorXd;

Vector residual(const ForwardModel& model, const Vector& q, const Vector& qd, const Vector& qdd,
                const Vector& lambda, double t) {
  Vector r(model.coordinate_count() + model.algebraic_count());
  kane_residual<double>(model, q, qd, qdd, lambda, t, r);
  return r;
}
}  // namespace

Eigen::MatrixXd mass_matrix(const ForwardModel& model, const Vector& q) {
  const int n = model.coordinate_count();
  const Vector zero = Vector::Zero(n), lambda = Vector::Zero(model.algebraic_count());
  const Vector r0 = residual(model, q, zero, zero, lambda, 0.0);
  Eigen::MatrixXd m(n, n);
  for (int s = 0; s < n; ++s)  // the residual is linear in qdd: exact columns
    m.col(s) = (residual(model, q, zero, Vector::Unit(n, s), lambda, 0.0) - r0).head(n);
  return m;
}

Vector forcing(const ForwardModel& model, const Vector& q, const Vector& qd, double t) {
  const int n = model.coordinate_count();
  return -residual(model, q, qd, Vector::Zero(n), Vector::Zero(model.algebraic_count()), t).head(n);
}

Vector constraint_values(const ForwardModel& model, const Vector& q) {
  const int n = model.coordinate_count();
  return residual(model, q, Vector::Zero(n), Vector::Zero(n), Vector::Zero(model.algebraic_count()),
                  0.0)
      .tail(model.algebraic_count());
}

namespace {
// Phidot = n . v_P along the constraint (plane and sphere alike), scalar T.
template <typename T, class V>
T constraint_rate(const ForwardModel& model, const V& q, const V& qd, int c) {
  Kinematics<T> k;
  V zero = qd;  // same type and size
  zero.setZero();
  body_kinematics<T>(model, q, qd, zero, k);
  Vec3<T> n;
  constraint_value(model, k, model.constraints()[c], n);
  return n.dot(point_velocity(model, k, model.constraints()[c].point));
}
}  // namespace

void require_point_constraints(const ForwardModel& model, const char* what) {
  for (const Constraint& c : model.constraints())
    if (c.kind == ConstraintKind::SurfaceContact)
      throw std::invalid_argument(std::string("dynamics::") + what + ": constraint '" + c.name +
                                  "' is a surface contact (point constraints only)");
}

Eigen::MatrixXd constraint_jacobian(const ForwardModel& model, const Vector& q) {
  require_point_constraints(model, "constraint_jacobian");
  const int n = model.coordinate_count(), m = model.algebraic_count();
  Eigen::MatrixXd g(m, n);
  for (int c = 0; c < m; ++c)
    for (int s = 0; s < n; ++s)
      g(c, s) = constraint_rate<double>(model, q, Vector(Vector::Unit(n, s)), c);
  return g;
}

void accelerations(const ForwardModel& model, const Vector& q, const Vector& qd, double t,
                   Vector& qdd, Vector& lambda) {
  require_point_constraints(model, "accelerations");
  const int n = model.coordinate_count(), m = model.algebraic_count();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + m, n + m);
  Vector b(n + m);
  a.topLeftCorner(n, n) = mass_matrix(model, q);
  b.head(n) = forcing(model, q, qd, t);
  if (m > 0) {
    const Eigen::MatrixXd g = constraint_jacobian(model, q);
    a.topRightCorner(n, m) = -g.transpose();
    a.bottomLeftCorner(m, n) = g;
    // Gdot qd = d/dtau Phidot(q + tau qd, qd) at tau = 0.
    using Jet = ceres::Jet<double, 1>;
    using JetVector = Eigen::Matrix<Jet, Eigen::Dynamic, 1>;
    JetVector qj(n), qdj(n);
    for (int i = 0; i < n; ++i) {
      qj[i] = Jet(q[i]);
      qj[i].v[0] = qd[i];
      qdj[i] = Jet(qd[i]);
    }
    for (int c = 0; c < m; ++c) b[n + c] = -constraint_rate<Jet>(model, qj, qdj, c).v[0];
  }
  const Vector x = a.fullPivLu().solve(b);
  qdd = x.head(n);
  lambda = x.tail(m);
}

Energy energy(const ForwardModel& model, const Vector& q, const Vector& qd) {
  Kinematics<double> k;
  body_kinematics<double>(model, q, qd, Vector(Vector::Zero(q.size())), k);
  Energy e;
  for (int b = 0; b < model.body_count(); ++b) {
    const ForwardBody& body = model.bodies()[b];
    const Vector3 w_body = k[b].rotation.transpose() * k[b].angular_velocity;
    e.kinetic += 0.5 * body.mass * k[b].velocity.squaredNorm() +
                 0.5 * w_body.dot(body.central_inertia * w_body);
    e.gravity -= body.mass * model.gravity().dot(k[b].position);
  }
  for (const PointSpring& s : model.springs()) {
    const double length = (point_position(model, k, s.b) - point_position(model, k, s.a)).norm();
    e.elastic += forces::spring_elastic_energy(s.law, length);
  }
  for (const CoordinateSpring& s : model.coordinate_springs())
    e.elastic += 0.5 * s.stiffness * (q[s.coordinate] - s.rest) * (q[s.coordinate] - s.rest);
  return e;
}

}  // namespace jointload::dynamics
