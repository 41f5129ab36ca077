#pragma once
// Solving A x = b (kane/assembly.hpp): a square system of full rank by Gaussian elimination with
// complete pivoting (LU), any other with a rank-revealing column-pivoted Householder QR
// (kane/pivoted_qr.hpp).
// Numerical trouble is a status, never an exception: the caller adds the frame or time and
// decides whether a warning or an error follows (kane::describe writes the message).
#include <bitset>
#include <limits>
#include <string>

#include "kane/data.hpp"
#include "kane/dimensions.hpp"
#include "kane/model.hpp"

namespace jointload::kane {

struct SolveOptions {
  // A pivot |R_ii| <= rank_tolerance * |R_00| counts as zero (rank revealing).
  double rank_tolerance = 1e-10;
  // The cheap condition estimate above this gives SolveCode::IllConditioned (a warning).
  double condition_warning = 1e8;
  // Relative residual |A x - b| / (|A| |x| + |b|) above this gives SolveCode::Inconsistent (only
  // possible with more speeds than unknowns).
  double residual_tolerance = 1e-9;
  // Also compute the exact 2-norm condition number sigma_max / sigma_min (an SVD, slower).
  bool exact_condition = false;
};

enum class SolveCode {
  Ok,
  IllConditioned,  // solved, but the condition estimate exceeds SolveOptions::condition_warning
  RankDeficient,   // the speeds do not bring every unknown in: see SolveStatus::undetermined
  Inconsistent,    // more speeds than unknowns and no exact solution (least-squares x returned)
  NonFinite,       // A or b holds NaN or infinity (bad inputs)
};

struct SolveStatus {
  SolveCode code = SolveCode::Ok;
  int rank = 0;
  // |U_00| / |U_nn| of the LU, else |R_00| / |R_nn| of the pivoted QR: a cheap lower bound of the
  // 2-norm condition number.
  double condition_estimate = std::numeric_limits<double>::quiet_NaN();
  // sigma_max / sigma_min when SolveOptions::exact_condition, else NaN.
  double exact_condition = std::numeric_limits<double>::quiet_NaN();
  double relative_residual = std::numeric_limits<double>::quiet_NaN();
  // RankDeficient: unknowns with support in the null space of A (not fixed by the equations).
  std::bitset<kMaxUnknowns> undetermined;

  // True when data.unknowns holds a trustworthy solution (Ok or IllConditioned).
  bool solved() const { return code == SolveCode::Ok || code == SolveCode::IllConditioned; }
};

// Factorizes data.system_matrix, writes data.unknowns, returns the status. Allocation-free unless
// options.exact_condition or the system is rank deficient.
SolveStatus solve(const Model& model, Data& data, const SolveOptions& options = {});

// assemble + solve.
SolveStatus assemble_and_solve(const Model& model, Data& data, const SolveOptions& options = {});

// The value of one unknown after a solve [N or N m].
inline double unknown_value(const Data& data, UnknownId unknown) {
  return data.unknowns(unknown.index);
}

// One line for the status, e.g. "frame 12 (t = 0.24): rank-deficient Kane system (rank 11 of 12):
// undetermined unknowns: T_H3"; `context` names the instant. Empty for SolveCode::Ok.
std::string describe(const Model& model, const SolveStatus& status, const std::string& context);

}  // namespace jointload::kane
