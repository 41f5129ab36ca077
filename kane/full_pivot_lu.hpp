#pragma once
// Gaussian elimination with complete pivoting (P A Q = L U) of a small square system, the
// engine's solver for a square Kane system of full rank. Hand-written for the engine's fixed
// maximum sizes (allocation-free) and kept because bench/kane_solvers.cpp shows it faster than
// Eigen::FullPivLU on the same matrices (figures there and in the README).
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

}  // namespace jointload::kane
