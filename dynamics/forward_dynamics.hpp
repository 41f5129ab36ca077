#pragma once
// Double-valued views of a dynamics::ForwardModel's equations (dynamics/equations.hpp):
// M(q), f(q, qd, t), G(q) = dPhi/dq, accelerations of the index-1 system, energies.
#include <vector>

#include <Eigen/Dense>

#include "dynamics/forward_model.hpp"

namespace jointload::dynamics {

// M(q): n x n, symmetric positive definite for a proper model [kg, kg m, kg m^2].
Eigen::MatrixXd mass_matrix(const ForwardModel& model, const Eigen::VectorXd& q);
// f(q, qd, t) of M qdd = f + G^T lambda: applied generalized forces minus velocity products.
Eigen::VectorXd forcing(const ForwardModel& model, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& qd, double t);
// G(q) = dPhi/dq (m x n); row c is n_c . v_r(P_c). Point constraints only (this and
// accelerations throw std::invalid_argument for a surface contact).
Eigen::MatrixXd constraint_jacobian(const ForwardModel& model, const Eigen::VectorXd& q);
// Phi(q), or with surface contacts the algebraic rows at zero contact coordinates (tests).
Eigen::VectorXd constraint_values(const ForwardModel& model, const Eigen::VectorXd& q);

// qdd and lambda from [M -G^T; G 0] (qdd; lambda) = (f; -Gdot qd): the index-1 form, used to
// start an index-3 integration with consistent accelerations and in checks.
void accelerations(const ForwardModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                   double t, Eigen::VectorXd& qdd, Eigen::VectorXd& lambda);

// Consistent accelerations for any constraints, surface contacts included: given q, qd and the
// algebraic unknowns x (multipliers ignored; contact coordinates consistent with q, i.e. the
// geometric rows hold), solves for the contact-coordinate rates, then qdd, the multipliers and the
// contact-coordinate accelerations from the dynamic rows and the second time derivative of the
// geometric rows. First derivatives by ceres::Jet; the velocity-product term of the second
// derivative by a central difference of Jet directional derivatives (step 1e-6 of |(qd, sd)|:
// relative error about 1e-10), enough for a start. Writes qdd and x (multipliers set).
void consistent_start(const ForwardModel& model, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd, double t, Eigen::VectorXd& qdd,
                      Eigen::VectorXd& x);

// Every force element's loads, energies and magnitude at (q, qd, t), in the model's element order.
std::vector<ElementLoads> element_loads(const ForwardModel& model, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd, double t);
struct ElementBooks {
  double stored_energy_J = 0.0;     // sum over the elements
  double dissipated_power_W = 0.0;  // sum over the elements (>= 0 for passive elements)
};
ElementBooks element_books(const ForwardModel& model, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, double t);
// Power of the coordinate drives, sum lambda_c qdot_c [W] (the multipliers in algebraic order).
double drive_power(const ForwardModel& model, const Eigen::VectorXd& qd,
                   const Eigen::VectorXd& lambda);

struct Energy {
  double kinetic = 0.0;  // sum m v^2/2 + w.I w/2 [J]
  double gravity = 0.0;  // -sum m g.p_G [J]
  double elastic = 0.0;  // point springs, ligaments, coordinate springs, force elements [J]
  double total() const { return kinetic + gravity + elastic; }
};
Energy energy(const ForwardModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

}  // namespace jointload::dynamics
