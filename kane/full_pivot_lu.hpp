#pragma once
// Gaussian elimination with complete pivoting (P A Q = L U) of a small square system, the
// engine's solver for a square Kane system of full rank (applied to each diagonal block of the
// system's block-triangular form, kane/block_triangular.hpp). Hand-written for the engine's fixed
// maximum sizes (allocation-free) and kept because bench/kane_solvers.cpp shows it faster than
// Eigen::FullPivLU on the same matrices.
#include "kane/dimensions.hpp"

namespace jointload::kane {

// Solves the square system A x = b. The pivot of step k is the largest remaining entry, so
// |U_00| = max |a_ij| <= sigma_max, and 1 / U_(n-1)(n-1) is an entry of A^-1, so
// |U_(n-1)(n-1)| >= sigma_min: condition_estimate = |U_00| / |U_(n-1)(n-1)| is a lower bound of
// the 2-norm condition number, like the pivoted QR's. Returns false (and leaves x alone) when a
// pivot is at or below rank_tolerance * |U_00|: the caller then falls back to the rank-revealing
// QR (kane/pivoted_qr.hpp).
bool solve_full_pivot_lu(const SystemMatrix& a, const SpeedVector& b, double rank_tolerance,
                         UnknownVector& x, double& condition_estimate);

// The same elimination in place: `lu` (square) is overwritten by its factors and `y` (b on entry)
// by x. A pivot at or below rank_tolerance * max(reference_magnitude, max |a_ij|) fails (false;
// lu and y then hold partial results). On success first_pivot_magnitude = |U_00| = max |a_ij| and
// last_pivot_magnitude = |U_(n-1)(n-1)|.
bool solve_full_pivot_lu_in_place(SystemMatrix& lu, SpeedVector& y, double rank_tolerance,
                                  double reference_magnitude, double& first_pivot_magnitude,
                                  double& last_pivot_magnitude);

}  // namespace jointload::kane
