#include "kane/pivoted_qr.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace jointload::kane {
namespace {

// The kernels work on the raw column-major storage (column j of qr starts at qr + j * rows), so
// every inner loop is a contiguous dot product or axpy the compiler vectorizes.

// Four independent partial sums: a single running sum is one long chain of dependent additions
// (the compiler may not reorder them), which dominated the factorization's time.
[[gnu::always_inline]] inline double dot(const double* x, const double* y, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += x[i] * y[i];
    s1 += x[i + 1] * y[i + 1];
    s2 += x[i + 2] * y[i + 2];
    s3 += x[i + 3] * y[i + 3];
  }
  for (; i < n; ++i) s0 += x[i] * y[i];
  return (s0 + s2) + (s1 + s3);
}

void factorize(double* qr, int rows, int cols, double rank_tolerance, double* tau_out,
               int* permutation, int& rank) {
  const int steps = std::min(rows, cols);
  // Squared norms of the columns below the current row, and their values when last computed
  // exactly (downdating loses accuracy once a column has mostly been eliminated).
  std::array<double, kMaxUnknowns> norm2{};
  std::array<double, kMaxUnknowns> norm2_exact{};
  for (int j = 0; j < cols; ++j) {
    permutation[j] = j;
    const double* column = qr + j * rows;
    norm2[j] = norm2_exact[j] = dot(column, column, rows);
  }

  for (int k = 0; k < steps; ++k) {
    int pivot = k;
    for (int j = k + 1; j < cols; ++j) {
      if (norm2[j] > norm2[pivot]) pivot = j;
    }
    double* column_k = qr + k * rows;
    if (pivot != k) {
      std::swap_ranges(column_k, column_k + rows, qr + pivot * rows);
      std::swap(norm2[k], norm2[pivot]);
      std::swap(norm2_exact[k], norm2_exact[pivot]);
      std::swap(permutation[k], permutation[pivot]);
    }

    // Householder reflector that maps qr(k:, k) onto beta e_0.
    const int tail = rows - k - 1;
    double* v_tail = column_k + k + 1;
    const double alpha = column_k[k];
    const double tail_norm2 = dot(v_tail, v_tail, tail);
    double tau = 0.0;  // 0: already upper triangular in this column
    if (tail_norm2 != 0.0) {
      const double beta = -std::copysign(std::sqrt(alpha * alpha + tail_norm2), alpha);
      tau = (beta - alpha) / beta;
      const double inverse = 1.0 / (alpha - beta);
      for (int i = 0; i < tail; ++i) v_tail[i] *= inverse;
      column_k[k] = beta;
    }
    tau_out[k] = tau;

    // Apply it to the remaining columns (all the dot products first: independent of each other
    // and of the updates, so they overlap), then downdate their norms.
    if (tau != 0.0) {
      std::array<double, kMaxUnknowns> scale;
      for (int j = k + 1; j < cols; ++j) {
        const double* column = qr + j * rows;
        scale[j] = tau * (column[k] + dot(v_tail, column + k + 1, tail));
      }
      for (int j = k + 1; j < cols; ++j) {
        double* column = qr + j * rows;
        const double s = scale[j];
        column[k] -= s;
        for (int i = 0; i < tail; ++i) column[k + 1 + i] -= s * v_tail[i];
      }
    }
    for (int j = k + 1; j < cols; ++j) {
      const double* column = qr + j * rows;
      norm2[j] -= column[k] * column[k];
      if (norm2[j] <= 1e-8 * norm2_exact[j]) {
        norm2[j] = norm2_exact[j] = dot(column + k + 1, column + k + 1, tail);
      }
    }
  }

  rank = 0;
  const double largest = steps > 0 ? std::abs(qr[0]) : 0.0;
  for (int i = 0; i < steps; ++i) {
    if (std::abs(qr[i * rows + i]) > rank_tolerance * largest) ++rank;
  }
}

void solve_factorized(const double* qr, int rows, int cols, const double* tau,
                      const int* permutation, int rank, double* work, double* x) {
  const int steps = std::min(rows, cols);
  for (int k = 0; k < steps; ++k) {  // work = Q^T b
    if (tau[k] == 0.0) continue;
    const int tail = rows - k - 1;
    const double* v_tail = qr + k * rows + k + 1;
    double* work_tail = work + k + 1;
    const double s = tau[k] * (work[k] + dot(v_tail, work_tail, tail));
    work[k] -= s;
    for (int i = 0; i < tail; ++i) work_tail[i] -= s * v_tail[i];
  }
  // R_11 z = (Q^T b)_1, back substitution by columns (contiguous axpy, no dependent sums).
  for (int j = rank - 1; j >= 0; --j) {
    const double* column = qr + j * rows;
    const double z = work[j] / column[j];
    work[j] = z;
    for (int i = 0; i < j; ++i) work[i] -= z * column[i];
  }
  std::fill(x, x + cols, 0.0);
  for (int i = 0; i < rank; ++i) x[permutation[i]] = work[i];
}

}  // namespace

void compute_pivoted_qr(const SystemMatrix& a, double rank_tolerance, PivotedQr& out) {
  const int rows = static_cast<int>(a.rows());
  const int cols = static_cast<int>(a.cols());
  out.qr = a;
  out.tau.setZero(std::min(rows, cols));
  factorize(out.qr.data(), rows, cols, rank_tolerance, out.tau.data(), out.permutation.data(),
            out.rank);
}

void solve_pivoted_qr(const PivotedQr& qr, const SpeedVector& b, SpeedVector& work,
                      UnknownVector& x) {
  const int rows = static_cast<int>(qr.qr.rows());
  const int cols = static_cast<int>(qr.qr.cols());
  work = b;
  x.resize(cols);
  solve_factorized(qr.qr.data(), rows, cols, qr.tau.data(), qr.permutation.data(), qr.rank,
                   work.data(), x.data());
}

}  // namespace jointload::kane
