#pragma once
// A time response of any dynamics::ForwardModel whose size is known only at run time (a model
// compiled from a description, model/forward_compile.hpp): consistent start, then fixed steps of
// Newmark (trapezoidal) or generalized-alpha (numerics/newmark.hpp: Newton with the exact Jet
// Jacobian, step halving), every converged step recorded.
//
// Sizes: numerics::newmark_step is fixed-size (allocation-free, one Jet length per system). A
// model of n coordinates and m algebraic unknowns runs in the smallest of the padded systems
// (N, M) = (6, 6) and (12, 12) that holds it: the rows of the unused coordinates are q_i = 0 and
// of the unused algebraic unknowns x_j = 0, both already solved at the start, so Newton sees a
// block-diagonal extension and the model's own rows converge as in an exact-size system (to
// rounding: in tests/model the 3-D double pendulum agrees with ForwardSystem<6, 0> bit for bit,
// a body sliding on a plane with ForwardSystem<6, 1> to 1e-11 over 800 steps). Larger
// models are refused (std::invalid_argument); build them with dynamics::ForwardSystem<N, M>.
//
// Start: q0 and qd0 must satisfy the constraints (the caller checks, naming its input); the
// accelerations and multipliers come from the index-1 system (dynamics::accelerations), or with
// surface contacts from dynamics::consistent_start (which needs `algebraic0`'s contact
// coordinates consistent with q0).
//
// Energy books per sample (J, relative to t = 0 for `work_J` and `dissipated_J`):
//   energy          kinetic, gravity and elastic energy (dynamics::energy)
//   work_J          work of the applied (known) loads, trapezoidal in time of their power
//                   sum F.v_P + T.w, and of the coordinate drives (dynamics::drive_power)
//   dissipated_J    coordinate spring-dampers' c qdot^2 and force elements' dissipated power,
//                   trapezoidal; the damping of point springs and ligament bundles is not counted
//   balance_J()     energy.total() - total(0) - work_J + dissipated_J (0 for an exact integrator)
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics/forward_dynamics.hpp"
#include "dynamics/forward_model.hpp"

namespace jointload::dynamics {

enum class Integrator { Newmark, GeneralizedAlpha };
const char* to_string(Integrator integrator);

struct SimulationSettings {
  Integrator integrator = Integrator::Newmark;
  double rho_infinity = 0.8;  // generalized-alpha's spectral radius at infinite frequency, [0, 1]
  double dt_s = 1e-3;
  double duration_s = 1.0;  // the run ends at the last step with t <= duration (+1e-9 dt)
  double increment_tolerance = 1e-10;  // Newton, relative (numerics::NewmarkOptions)
  int max_halvings = 6;
  double coordinate_scale = 1.0;          // typical |q| [rad or m]
  double multiplier_scale = 10.0;         // typical |lambda| [N]
  double generalized_force_scale = 10.0;  // typical |F_r| [N or N m]
};
// Throws std::invalid_argument naming the setting (dt, duration, rho_infinity, tolerances).
void validate(const SimulationSettings& settings);

struct SimulationSample {
  double t = 0.0;
  Eigen::VectorXd q, qd, qdd;
  Eigen::VectorXd algebraic;  // multipliers (constraint forces) and contact coordinates
  Energy energy;
  double work_J = 0.0;
  double dissipated_J = 0.0;
  int iterations = 0;  // Newton corrections of the step that reached it (0 at the start)
  double balance_J(const Energy& start) const {
    return energy.total() - start.total() - work_J + dissipated_J;
  }
};

struct Simulation {
  std::vector<SimulationSample> samples;             // the start and every converged step
  int padded_coordinates = 0, padded_algebraic = 0;  // the system it ran in
  int halved_steps = 0;
  // Empty, or why the run stopped early: time reached, the integrator's reason and the state.
  std::string failure;
  bool ok() const { return failure.empty(); }
};

Simulation simulate(const ForwardModel& model, const Eigen::VectorXd& q0,
                    const Eigen::VectorXd& qd0, const Eigen::VectorXd& algebraic0,
                    const SimulationSettings& settings);

// Power of the known loads at (q, qd, t) [W]: sum F.v_P + T.w.
double applied_power(const ForwardModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     double t);

}  // namespace jointload::dynamics
