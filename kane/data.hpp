#pragma once
// kane::Data — the per-instant workspace of a kane::Model. Sized once from the model (the only
// allocation); assembling and solving a frame then allocates nothing. Values set on a Data stay
// until they are set again, so a caller sets only what changes from frame to frame.
// Notation (see kane/kane.hpp): row r = generalized speed u_r, column k = unknown x_k.
#include <vector>

#include "kane/body_motion.hpp"
#include "kane/dimensions.hpp"
#include "kane/model.hpp"
#include "kane/pivoted_qr.hpp"

namespace jointload::kane {

struct Data {
  explicit Data(const Model& model);

  // Inputs of the instant ------------------------------------------------------------------
  std::vector<BodyMotion> motion;         // per body
  std::vector<Vector3> point_position;    // per point, in its body's axes (ground: N) [m]
  std::vector<Vector3> load_vector;       // per load: known value or unit direction ...
  std::vector<BodyId> load_vector_frame;  // ... in the components of this frame
  Eigen::VectorXd dependent_known;        // per dependent load: known part of the magnitude
  Eigen::MatrixXd dependent_coefficient;  // dependent load x unknown: coeff_k

  // Results of kane::assemble (all in N components) ----------------------------------------
  std::vector<Vector3> point_in_ground;  // per point
  std::vector<Vector3> load_in_ground;   // per load: value (known) or unit direction
  // Per speed r, per body b: columns 6b..6b+2 hold v_r of the body point at N's origin,
  // columns 6b+3..6b+5 hold w_r; v_r(Q) = v_r(O) + w_r x p_OQ.
  PartialTwistMatrix partial_twist;
  // Per body b: rows 6b..6b+2 force, 6b+3..6b+5 moment about N's origin, of unit unknown k.
  WrenchMatrix unknown_wrench;
  WrenchVector known_wrench;    // known + dependent-known + gravity, about N's origin
  WrenchVector inertia_wrench;  // R* = -m a_G and T* = -(I alpha + w x I w), about N's origin
  SpeedVector generalized_active_known;  // F_r from known loads (gravity included)
  SpeedVector generalized_inertia;       // F*_r
  SystemMatrix system_matrix;            // A: F_r of the unknowns = A x
  SpeedVector system_rhs;                // b = -(F_r known + F*_r)

  // Results of kane::solve ------------------------------------------------------------------
  PivotedQr factorization;  // A P = Q R (kane/pivoted_qr.hpp)
  SpeedVector solve_work;
  UnknownVector unknowns;  // x, in the model's unknown order [N or N m]
};

}  // namespace jointload::kane
