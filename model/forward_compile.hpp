#pragma once
// The forward side of a model description (format: model/description.hpp), compiled into a
// dynamics::ForwardModel with its initial state and integrator settings, for `jointload simulate`.
//
//   const model::ForwardDescription d = model::compile_forward_model("double_pendulum.yaml");
//   const dynamics::Simulation run = dynamics::simulate(d.model, d.q0, d.qd0, {}, d.simulation);
//
// Read as the inverse side reads them (model/compile.hpp, the same code): format, name, title,
// parameters (and $references in any value), gravity_m_s2, bodies (origin, mass centre, inertia),
// points, ligaments (the same bundles, laws quadratic / engin / blankevoort; a
// reference_length_ratio takes L0 = L(initial pose) / ratio). The inverse-only sections (speeds,
// unknowns, known_loads, dependent_loads, motion, elements, outputs, reference_time) are allowed
// and left alone, so one file may describe both sides. Forward-only sections:
//
//   joints:                        # one per moving body, in order, each after its parent's
//     shoulder:
//       type: revolute             # revolute (1 q) | prismatic (1 q) | spherical (3) | free (6)
//       parent: ground             # ground or a body whose joint is listed above
//       child: upper
//       parent_at_m: [0, 0, 0]     # joint point from the parent's origin (ground: N's origin)
//       child_at_m: [0, 0, 0]      # the same point from the child's origin (default 0: the origin)
//       orientation: {sequence: BodyZXZ, angles_deg: [0, 90, 0]}  # joint axes J in the parent's
//                                  # axes (default: the parent's axes); or angles_rad
//       axis: [0, 0, 1]            # revolute / prismatic, J components (made unit)
//       sequence: BodyXYZ          # spherical / free: the angles' sequence (kane/rotation.hpp)
//       initial: {angle_deg: 30, rate_deg_s: 0}   # default 0; by type:
//         # revolute angle_deg | angle_rad, rate_deg_s | rate_rad_s
//         # prismatic position_m, speed_m_s
//         # spherical angles_deg | angles_rad, rates_deg_s | rates_rad_s   ([3] each)
//         # free position_m, velocity_m_s (J components), angles_*, rates_*   ([3] each)
//   springs:                       # linear spring-dampers between two points (forces/spring.hpp)
//     cord: {between: [A, B], stiffness_N_per_m: 100, free_length_m: 0.1,
//            damping_N_s_per_m: 0, mode: two_way}     # or tension_only; default two_way
//   coordinate_springs:            # Q = -k (q - rest) - c qdot on one joint coordinate
//     hinge: {joint: shoulder, coordinate: 1,           # 1-based within the joint (default 1)
//             stiffness_N_m_per_rad: 2, rest_deg: 0, damping_N_m_s_per_rad: 0.1}
//             # translational coordinates: stiffness_N_per_m, rest_m, damping_N_s_per_m
//   applied_loads:                 # known forces and torques, functions of time (load_history.hpp)
//     - {name: push, force: lower, at: lower_tip, axes: ground,   # or body (turns with it)
//        value_N: [1, 0, 0]}                                       # constant
//     - {name: kick, torque: upper, pulse: {shape: half_sine, start_s: 0.1, duration_s: 0.05,
//        peak_Nm: [0, 0, 2]}}      # rectangular | half_sine | haversine
//     - {name: ramp, force: lower, at: lower_tip, table: {time_s: [0, 1], value_N: [[0,0,0],
//     [5,0,0]]}}
//   constraints:                   # holonomic, workless, bilateral; multiplier = the force [N]
//     - {name: on_floor, type: point_on_plane, point: P, normal: [0, 1, 0], through_m: [0, 0, 0]}
//     - {name: on_ball, type: point_on_sphere, point: P, centre_m: [0, -1, 0], radius_m: 1}
//     - name: ball_on_floor        # Engin's contact: a point on both surfaces, normals colinear;
//       type: surface_contact      # the multiplier presses them together [N]
//       surface_a: {body: ground, coefficients_m: [0], outward: 1}   # height field h = f(u, v),
//                                  # a_pq in table order (a00, a01, .., an0; SI), body axes from
//                                  # its origin; height_axis / u_axis / v_axis x|y|z (default y,
//                                  # x, z: Engin's y = f(x, z)); outward 1: material at h < f
//       surface_b: {body: ball, sphere: {centre_m: [0, 0, 0], radius_m: 0.1}, outward: -1}
//                                  # or a spherical cap (outward -1: the lower cap)
//     # The contact coordinates at the start are solved from the initial pose (which must make
//     # the surfaces touch, to 1e-9 m); their normal approach speed at the start is not checked.
//     # Bilateral: the contact holds and may pull.
//   simulation:                    # defaults for `jointload simulate` (its options override)
//     {integrator: newmark, rho_infinity: 0.8, dt_s: 0.001, duration_s: 1,
//      increment_tolerance: 1e-10, max_halvings: 6}     # integrator: newmark | generalized-alpha
//
// Checks beyond the keys: every body has exactly one joint, listed after its parent's; the
// initial state satisfies every constraint to 1e-9 m (positions) and 1e-9 m/s (normal velocity),
// error naming the constraint and the violation; a load's point lies on its body.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dynamics/forward_model.hpp"
#include "dynamics/simulation.hpp"
#include "model/compile.hpp"

namespace jointload::model {

// One generalized coordinate as the outputs name it: "<joint>_<what>" + "_deg" / "_m".
struct ForwardCoordinate {
  std::string name;      // "shoulder_angle", "free_x", "ball_angle2"
  bool angular = false;  // rad inside; written in deg
};

struct ForwardDescription {
  std::string name, title, source;
  std::vector<std::string> files;  // the description and its parameter files
  dynamics::ForwardModel model;
  Eigen::VectorXd q0, qd0;
  // Algebraic unknowns at the start: the contact coordinates of surface contacts (solved from
  // q0), zero elsewhere; pass to dynamics::simulate.
  Eigen::VectorXd algebraic0;
  dynamics::SimulationSettings simulation;
  std::vector<ForwardCoordinate> coordinates;  // model's coordinate order
};

ForwardDescription compile_forward_model(const std::string& description_path,
                                         const CompileOptions& options = {});

}  // namespace jointload::model
