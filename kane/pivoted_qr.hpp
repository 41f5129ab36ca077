#pragma once
// Column-pivoted Householder QR of a small matrix (A P = Q R), the rank-revealing factorization
// behind kane::solve. Hand-written for the engine's fixed maximum sizes: allocation-free, and kept
// because it is faster than Eigen::ColPivHouseholderQR on the same bounded-size matrices
// (bench/kane_solvers.cpp: about 2x on the Outten 12 x 12, 1.8x on 24 x 24). Same algorithm
// as LAPACK dgeqp3 without blocking: at step k the remaining column of largest norm is pivoted
// in, so |R_00| >= |R_11| >= ... and a pivot below tolerance * |R_00| marks the numerical rank.
#include <array>

#include "kane/dimensions.hpp"

namespace jointload::kane {

struct PivotedQr {
  using Diagonal = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1>;

  SystemMatrix qr;  // R on and above the diagonal; Householder vectors (v_0 = 1 implicit) below
  Diagonal tau;     // Householder coefficients, H_k = I - tau_k v_k v_k^T
  std::array<int, kMaxUnknowns> permutation{};  // column j of R belongs to unknown permutation[j]
  int rank = 0;
};

// Factorizes `a`; a diagonal |R_ii| <= rank_tolerance * |R_00| does not count towards the rank.
void compute_pivoted_qr(const SystemMatrix& a, double rank_tolerance, PivotedQr& out);

// Least-squares (basic) solution of A x = b: exact when A is square and of full rank; the free
// variables of a rank-deficient A are set to zero.
void solve_pivoted_qr(const PivotedQr& qr, const SpeedVector& b, SpeedVector& work,
                      UnknownVector& x);

}  // namespace jointload::kane
