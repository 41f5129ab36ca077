#pragma once
// A dynamics::ForwardModel as a System of numerics/newmark.hpp (Newmark or generalized-alpha):
// N coordinates, M constraint multipliers, the residual (M qdd - f
// - G^T lambda ; Phi(q)) of dynamics/equations.hpp with its exact Jacobian by ceres::Jet.
//
// Constraints are kept at position level (index 3), solved with the motion at every step, as
// Engin & Moeinzadeh did. The constraint rows get a residual scale far below their rounding floor
// so Newton always drives them to rounding (numerics/newmark.hpp explains why: a multiplier reacts
// to a constraint error eps with about 4 M eps / dt^2).
#include <stdexcept>
#include <string>

#include <ceres/jet.h>
#include <Eigen/Core>

#include "dynamics/equations.hpp"
#include "dynamics/forward_model.hpp"

namespace jointload::dynamics {

template <int N, int M>
struct ForwardSystem {
  static constexpr int kDynamic = N;
  static constexpr int kAlgebraic = M;

  const ForwardModel* model = nullptr;
  double coordinate_scale = 1.0;         // typical |q| [rad or m]
  double multiplier_scale = 1.0;         // typical |lambda| [N]
  double generalized_force_scale = 1.0;  // typical |F_r| [N or N m]

  explicit ForwardSystem(const ForwardModel& m) : model(&m) {
    m.check_complete();
    if (m.coordinate_count() != N || m.algebraic_count() != M)
      throw std::invalid_argument("dynamics::ForwardSystem<" + std::to_string(N) + ", " +
                                  std::to_string(M) + ">: the model has " +
                                  std::to_string(m.coordinate_count()) + " coordinates and " +
                                  std::to_string(m.algebraic_count()) + " algebraic unknowns");
  }

  template <class T>
  void residual(const Eigen::Matrix<T, N, 1>& q, const Eigen::Matrix<T, N, 1>& qd,
                const Eigen::Matrix<T, N, 1>& qdd, const Eigen::Matrix<T, M, 1>& lambda, double t,
                Eigen::Matrix<T, N + M, 1>& r) const {
    kane_residual<T>(*model, q, qd, qdd, lambda, t, r);
  }
  // R and the Newton Jacobian dR/dq + c_v dR/dqd + c_a dR/dqdd (q columns), dR/dlambda
  // (numerics/newmark.hpp's optional hook): the body-only part in Jet<N>, the rest in Jet<N + M>
  // (kane_residual_mixed), same values as residual<Jet<N + M>>.
  void residual_jacobian(const Eigen::Matrix<double, N, 1>& q,
                         const Eigen::Matrix<double, N, 1>& qd,
                         const Eigen::Matrix<double, N, 1>& qdd,
                         const Eigen::Matrix<double, M, 1>& lambda, double c_v, double c_a,
                         double t, Eigen::Matrix<double, N + M, 1>& r,
                         Eigen::Matrix<double, N + M, N + M>& jacobian) const {
    using BodyJet = ceres::Jet<double, N>;
    using Jet = ceres::Jet<double, N + M>;
    Eigen::Matrix<BodyJet, N, 1> qj, qdj, qddj;
    for (int i = 0; i < N; ++i) {
      qj[i] = BodyJet(q[i], i);
      qdj[i] = BodyJet(qd[i]);
      qdj[i].v[i] = c_v;
      qddj[i] = BodyJet(qdd[i]);
      qddj[i].v[i] = c_a;
    }
    Eigen::Matrix<Jet, M, 1> lj;
    for (int i = 0; i < M; ++i) lj[i] = Jet(lambda[i], N + i);
    Eigen::Matrix<Jet, N + M, 1> rj;
    kane_residual_mixed<Jet, BodyJet>(*model, qj, qdj, qddj, lj, t, rj);
    for (int i = 0; i < N + M; ++i) {
      r[i] = rj[i].a;
      jacobian.row(i) = rj[i].v.transpose();
    }
  }
  Eigen::Matrix<double, N + M, 1> unknown_scale() const {
    Eigen::Matrix<double, N + M, 1> s = Eigen::Matrix<double, N + M, 1>::Zero();
    s.template head<N>().setConstant(coordinate_scale);
    for (int i = 0; i < M; ++i)
      s[N + i] = model->is_multiplier(i) ? multiplier_scale : coordinate_scale;
    return s;
  }
  Eigen::Matrix<double, N + M, 1> residual_scale() const {
    Eigen::Matrix<double, N + M, 1> s = Eigen::Matrix<double, N + M, 1>::Zero();
    s.template head<N>().setConstant(generalized_force_scale);
    s.template tail<M>().setConstant(1e-300);  // always solved to rounding
    return s;
  }
};

}  // namespace jointload::dynamics
