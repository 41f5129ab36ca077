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
// Phidot = n . v_P along the constraint (plane and sphere alike), scalar T; a drive's q_c rate
// (its time part -sdot is left out: G and Gdot qd only).
template <typename T, class V>
T constraint_rate(const ForwardModel& model, const V& q, const V& qd, int c) {
  if (model.constraints()[c].kind == ConstraintKind::CoordinateDrive)
    return qd[model.constraints()[c].coordinate];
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
    for (int c = 0; c < m; ++c)  // a drive: qdd_c = sddot(t)
      if (model.constraints()[c].kind == ConstraintKind::CoordinateDrive)
        b[n + c] += model.constraints()[c].drive(t)[2];
  }
  const Vector x = a.fullPivLu().solve(b);
  qdd = x.head(n);
  lambda = x.tail(m);
}

namespace {
// Geometric rows (the algebraic residual rows) and their Jacobian with respect to z = (q, s):
// s the non-multiplier algebraic unknowns, in order.
void geometric_rows(const ForwardModel& model, const Vector& z, const Vector& x_template,
                    Vector& rows, Eigen::MatrixXd* jacobian) {
  const int n = model.coordinate_count(), m = model.algebraic_count();
  using Jet = ceres::Jet<double, 1>;
  using JetVector = Eigen::Matrix<Jet, Eigen::Dynamic, 1>;
  const int nz = static_cast<int>(z.size());
  rows.resize(m);
  if (jacobian) jacobian->resize(m, nz);
  const int passes = jacobian ? nz : 1;
  for (int pass = 0; pass < passes; ++pass) {
    JetVector q(n), zero(n), x(m), r(n + m);
    int k = 0;
    const auto seed = [&](double value, int index) {
      Jet j(value);
      j.v[0] = (jacobian && index == pass) ? 1.0 : 0.0;
      return j;
    };
    for (int i = 0; i < n; ++i, ++k) {
      q[i] = seed(z[k], k);
      zero[i] = Jet(0.0);
    }
    for (int i = 0; i < m; ++i) {
      if (model.is_multiplier(i)) {
        x[i] = Jet(x_template[i]);
      } else {
        x[i] = seed(z[k], k);
        ++k;
      }
    }
    kane_residual<Jet>(model, q, zero, zero, x, 0.0, r);
    for (int i = 0; i < m; ++i) {
      rows[i] = r[n + i].a;
      if (jacobian) (*jacobian)(i, pass) = r[n + i].v[0];
    }
  }
}
}  // namespace

void consistent_start(const ForwardModel& model, const Vector& q, const Vector& qd, double t,
                      Vector& qdd, Vector& x) {
  const int n = model.coordinate_count(), m = model.algebraic_count();
  int ns = 0;
  for (int i = 0; i < m; ++i) ns += model.is_multiplier(i) ? 0 : 1;
  const int nl = m - ns;
  Vector z(n + ns);
  z.head(n) = q;
  for (int i = 0, k = n; i < m; ++i)
    if (!model.is_multiplier(i)) z[k++] = x[i];
  Vector rows;
  Eigen::MatrixXd jz;
  geometric_rows(model, z, x, rows, &jz);
  // Contact-coordinate rates: J_q qd + J_s sd = 0 (least squares; exact when qd is consistent).
  Vector zd(n + ns);
  zd.head(n) = qd;
  if (ns > 0) zd.tail(ns) = jz.rightCols(ns).colPivHouseholderQr().solve(-jz.leftCols(n) * qd);
  // Velocity-product term d/dtau [J(z + tau zd) zd], central difference.
  const double h = 1e-6 / std::max(1.0, zd.norm());
  Vector plus, minus;
  const Vector zp = z + h * zd, zm = z - h * zd;
  {
    Eigen::MatrixXd jp, jm;
    geometric_rows(model, zp, x, plus, &jp);
    geometric_rows(model, zm, x, minus, &jm);
    plus = jp * zd;
    minus = jm * zd;
  }
  const Vector bias = (plus - minus) / (2 * h);
  // Unknowns y = (qdd, lambda, sdd); dynamic rows linear in qdd and lambda at fixed (q, qd, s).
  const auto dynamic_rows = [&](const Vector& qdd_trial, const Vector& x_trial) {
    Vector r(n + m);
    kane_residual<double>(model, q, qd, qdd_trial, x_trial, t, r);
    return Vector(r.head(n));
  };
  Vector x0 = x;
  for (int i = 0; i < m; ++i)
    if (model.is_multiplier(i)) x0[i] = 0.0;
  const Vector r0 = dynamic_rows(Vector::Zero(n), x0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + m, n + m);
  Vector b = Vector::Zero(n + m);
  for (int j = 0; j < n; ++j) a.block(0, j, n, 1) = dynamic_rows(Vector::Unit(n, j), x0) - r0;
  for (int i = 0, l = 0; i < m; ++i) {
    if (!model.is_multiplier(i)) continue;
    Vector xi = x0;
    xi[i] = 1.0;
    a.block(0, n + l, n, 1) = dynamic_rows(Vector::Zero(n), xi) - r0;
    ++l;
  }
  b.head(n) = -r0;
  a.block(n, 0, m, n) = jz.leftCols(n);
  if (ns > 0) a.block(n, n + nl, m, ns) = jz.rightCols(ns);
  b.tail(m) = -bias;
  for (const Constraint& c : model.constraints())  // a drive: qdd_c = sddot(t)
    if (c.kind == ConstraintKind::CoordinateDrive) b[n + c.first_algebraic] += c.drive(t)[2];
  const Vector y = a.fullPivLu().solve(b);
  qdd = y.head(n);
  for (int i = 0, l = 0; i < m; ++i)
    if (model.is_multiplier(i)) x[i] = y[n + l++];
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
  for (const PointLigament& s : model.ligaments()) {
    const double length = (point_position(model, k, s.b) - point_position(model, k, s.a)).norm();
    e.elastic += forces::ligament_elastic_energy(s.law, length);
  }
  for (const CoordinateSpring& s : model.coordinate_springs())
    e.elastic += 0.5 * s.stiffness * (q[s.coordinate] - s.rest) * (q[s.coordinate] - s.rest);
  e.elastic += element_books(model, q, qd, 0.0).stored_energy_J;
  return e;
}

}  // namespace jointload::dynamics

namespace jointload::dynamics {

std::vector<ElementLoads> element_loads(const ForwardModel& model, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd, double t) {
  Kinematics<double> k;
  body_kinematics<double>(model, q, qd, Vector(Vector::Zero(q.size())), k);
  std::vector<ElementLoads> out;
  out.reserve(model.force_elements().size());
  for (const auto& element : model.force_elements()) {
    std::array<ElementBodyState, kMaxElementBodies> states{};
    for (int i = 0; i < element->body_count(); ++i) {
      const BodyId body = element->bodies()[i];
      if (body == kGround) continue;
      states[i].pose.rotation = k[body.index].rotation;
      states[i].pose.translation = k[body.index].position;
      states[i].twist.angular = k[body.index].angular_velocity;
      states[i].twist.linear = k[body.index].velocity;
    }
    ElementLoads loads;
    element->evaluate(t, states, loads, nullptr);
    out.push_back(loads);
  }
  return out;
}

ElementBooks element_books(const ForwardModel& model, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, double t) {
  ElementBooks books;
  for (const ElementLoads& l : element_loads(model, q, qd, t)) {
    books.stored_energy_J += l.stored_energy_J;
    books.dissipated_power_W += l.dissipated_power_W;
  }
  return books;
}

double drive_power(const ForwardModel& model, const Eigen::VectorXd& qd,
                   const Eigen::VectorXd& lambda) {
  double p = 0.0;
  for (const Constraint& c : model.constraints())
    if (c.kind == ConstraintKind::CoordinateDrive)
      p += lambda[c.first_algebraic] * qd[c.coordinate];
  return p;
}

}  // namespace jointload::dynamics
