#include "lowerlimb/forward_knee_static.hpp"

#include <ceres/autodiff_first_order_function.h>
#include <ceres/gradient_problem.h>
#include <ceres/gradient_problem_solver.h>
#include <ceres/jet.h>

#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/output.hpp"
#include "lowerlimb/forward_knee_dynamics.hpp"

namespace jointload::lowerlimb {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Jet6 = ceres::Jet<double, 6>;

// Residual of the balance rows at rest (no pulse) and its Jacobian in the unknowns
// u = (x0, y0, alpha, xc, x'c, N).
void equilibrium_rows(const KneeContactSystem& system, const Vector6& u, Vector6& r, Matrix6& J) {
  Eigen::Matrix<Jet6, 3, 1> q, zero, lambda;
  for (int i = 0; i < 3; ++i) {
    q[i] = Jet6(u[i], i);
    lambda[i] = Jet6(u[3 + i], 3 + i);
    zero[i] = Jet6(0.0);
  }
  Eigen::Matrix<Jet6, 6, 1> rows;
  system.residual(q, zero, zero, lambda, 0.0, rows);
  for (int i = 0; i < 6; ++i) {
    r[i] = rows[i].a;
    J.row(i) = rows[i].v.transpose();
  }
}

// Elastic energy of the ligaments with the tibia on the femur, as a function of the contact
// abscissae (xc, x'c) in mm: the pose follows from compatibility and colinearity
// (initial_pose's formulas), so the constraints hold exactly and a minimum is a stable
// equilibrium.
struct EnergyOnTheContact {
  const ForwardKneeModel* model;
  template <class T>
  bool operator()(const T* contact_mm, T* energy) const {
    using std::atan;
    using std::sqrt;
    const T xc = contact_mm[0] * 1e-3, xpc = contact_mm[1] * 1e-3;
    const T p = model->femur_profile.slope(xc), q = model->tibia_profile.slope(xpc);
    const T alpha = atan((p - q) / (T(1.0) + p * q)) + M_PI;
    T s, c;
    sin_cos(alpha, s, c);
    const T f2 = model->tibia_profile.value(xpc);
    const T x0 = xc - xpc * c + f2 * s;
    const T y0 = model->femur_profile.value(xc) - xpc * s - f2 * c;
    *energy = T(0.0);
    for (const LigamentSpring& spring : model->ligaments) {
      const Eigen::Matrix<T, 2, 1> insertion = tibia_point(spring.tibia_insertion, x0, y0, alpha);
      const T stretch =
          sqrt((spring.femur_origin.cast<T>() - insertion).squaredNorm()) - spring.slack_length_m;
      if (stretch > 0.0) *energy += spring.stiffness_N_per_m2 * stretch * stretch * stretch / 3.0;
    }
    return true;
  }
};

// The contact abscissae of the energy minimum nearest `guess` (Ceres' line-search L-BFGS with the
// exact gradient), or `guess` when Ceres reports no usable solution.
KneePose energy_minimum(const ForwardKneeModel& model, const KneePose& guess) {
  double contact_mm[2] = {guess.xc * 1e3, guess.xpc * 1e3};
  ceres::GradientProblem problem(
      new ceres::AutoDiffFirstOrderFunction<EnergyOnTheContact, 2>(new EnergyOnTheContact{&model}));
  ceres::GradientProblemSolver::Options options;
  options.logging_type = ceres::SILENT;
  options.max_num_iterations = 500;
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-14;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(options, problem, contact_mm, &summary);
  if (!summary.IsSolutionUsable() || !std::isfinite(contact_mm[0]) || !std::isfinite(contact_mm[1]))
    return guess;
  return initial_pose(model, contact_mm[0] * 1e-3, contact_mm[1] * 1e-3);
}

}  // namespace

StaticStart static_equilibrium(const ForwardKneeModel& model, const KneePose& guess,
                               const std::string& source) {
  const LoadPulse no_load;  // amplitude 0: the ligaments alone
  const KneeContactSystem system{&model, &no_load, false};
  const Vector6 unknown_scale = system.unknown_scale();
  // Force rows in N (and N m), geometric rows in m: scaled so that 1 N ~ 1 mm of misfit.
  const Vector6 row_scale = (Vector6() << 1.0, 1.0, 0.05, 1e-3, 1e-3, 1e-3).finished();
  double largest_tension = 0.0;
  for (const LigamentSpring& spring : model.ligaments)
    largest_tension = std::max(largest_tension, ligament_tension(spring, guess));
  const double force_tolerance = std::max(1e-9, 1e-9 * largest_tension);
  constexpr double kGeometryTolerance = 1e-13;

  // The energy minimum on the contact manifold, then N from the balance of forces along the
  // femur's normal, then Levenberg-Marquardt on all six rows to polish it to the tolerances.
  const KneePose minimum = energy_minimum(model, guess);
  Vector6 u;
  u << minimum.x0, minimum.y0, minimum.alpha, minimum.xc, minimum.xpc, 0.0;
  Vector6 r;
  Matrix6 J;
  const auto scaled_cost = [&](const Vector6& rows) {
    return rows.cwiseQuotient(row_scale).squaredNorm();
  };
  equilibrium_rows(system, u, r, J);
  const double p = model.femur_profile.slope(minimum.xc);
  u[5] = Eigen::Vector2d(-p, 1.0).normalized().dot(r.head<2>());  // rows 0-1 are -(F + N m)
  equilibrium_rows(system, u, r, J);
  double mu = 1e-3;
  StaticStart out;
  for (int iteration = 1; iteration <= 200; ++iteration) {
    const bool balanced = r.head<3>().cwiseAbs().maxCoeff() <= force_tolerance &&
                          r.tail<3>().cwiseAbs().maxCoeff() <= kGeometryTolerance;
    if (balanced) {
      out.iterations = iteration - 1;
      break;
    }
    // Levenberg-Marquardt on scaled unknowns and rows: (A^T A + mu diag(A^T A)) dz = -A^T b.
    const Matrix6 A = row_scale.cwiseInverse().asDiagonal() * J * unknown_scale.asDiagonal();
    const Vector6 b = r.cwiseQuotient(row_scale);
    const Matrix6 normal = A.transpose() * A;
    bool improved = false;
    for (int attempt = 0; attempt < 30 && !improved; ++attempt) {
      Matrix6 damped = normal;
      damped.diagonal() += mu * normal.diagonal().cwiseMax(1e-12);
      const Vector6 step = unknown_scale.cwiseProduct(damped.ldlt().solve(-A.transpose() * b));
      const Vector6 trial = u + step;
      Vector6 r_trial;
      Matrix6 J_trial;
      if (!step.allFinite()) break;
      equilibrium_rows(system, trial, r_trial, J_trial);
      if (r_trial.allFinite() && scaled_cost(r_trial) < scaled_cost(r)) {
        u = trial, r = r_trial, J = J_trial;
        mu = std::max(mu / 10.0, 1e-12);
        improved = true;
      } else {
        mu *= 10.0;
      }
    }
    if (!improved) {
      out.iterations = -1;
      break;
    }
    out.iterations = iteration;
  }
  // Polish to rounding with plain Newton steps while they still shrink the residual: a
  // constraint row left at the tolerance would start the run's multiplier oscillating (an
  // index-3 multiplier answers a position error eps with about 4 m eps / dt^2).
  for (int polish = 0; polish < 4 && out.iterations >= 0; ++polish) {
    const Vector6 step = J.fullPivLu().solve(-r);
    Vector6 r_trial;
    Matrix6 J_trial;
    if (!step.allFinite()) break;
    equilibrium_rows(system, u + step, r_trial, J_trial);
    if (!(r_trial.allFinite() && scaled_cost(r_trial) < scaled_cost(r))) break;
    u += step, r = r_trial, J = J_trial;
  }
  out.force_residual_N = r.head<3>().cwiseAbs().maxCoeff();
  const bool balanced = out.iterations >= 0 && out.force_residual_N <= force_tolerance &&
                        r.tail<3>().cwiseAbs().maxCoeff() <= kGeometryTolerance;
  if (!balanced)
    throw NumericalError(source +
                         ": model.ligaments.*.initial_strain: no static equilibrium of the "
                         "pre-strained ligaments found from the start pose (balance residual " +
                         format_significant(out.force_residual_N, 3) +
                         " N); with fewer than two ligaments taut the equilibrium is not unique "
                         "(give at least two ligaments a positive initial strain)");
  out.pose.x0 = u[0];
  out.pose.y0 = u[1];
  out.pose.alpha = u[2];
  out.pose.xc = u[3];
  out.pose.xpc = u[4];
  out.contact_N = u[5];
  if (out.contact_N < 0.0)
    throw NumericalError(source +
                         ": model.ligaments.*.initial_strain: the static equilibrium of the "
                         "pre-strained ligaments has the contact pull (N = " +
                         format_significant(out.contact_N, 3) + " N)");
  return out;
}

}  // namespace jointload::lowerlimb
