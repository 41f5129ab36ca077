#include "kane/full_pivot_lu.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace jointload::kane {

bool solve_full_pivot_lu(const SystemMatrix& a, const SpeedVector& b, double rank_tolerance,
                         UnknownVector& x, double& condition_estimate) {
  const int n = static_cast<int>(a.rows());
  SystemMatrix lu = a;
  std::array<int, kMaxUnknowns> row_swap{};
  std::array<int, kMaxUnknowns> column_swap{};
  Eigen::Matrix<double, 1, Eigen::Dynamic, Eigen::RowMajor, 1, kMaxUnknowns> column_maxima(n);
  // Pivot search over the whole matrix for step 0; later steps reuse the maximum found while
  // updating the trailing block.
  int pivot_row = 0;
  int pivot_column = 0;
  double pivot_magnitude = -1.0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double magnitude = std::abs(lu(i, j));
      if (magnitude > pivot_magnitude) {
        pivot_magnitude = magnitude;
        pivot_row = i;
        pivot_column = j;
      }
    }
  }
  double largest_pivot = pivot_magnitude;
  if (!(largest_pivot > 0.0)) return false;
  for (int k = 0; k < n; ++k) {
    if (!(pivot_magnitude > rank_tolerance * largest_pivot)) return false;
    row_swap[k] = pivot_row;
    column_swap[k] = pivot_column;
    if (pivot_row != k) lu.row(k).swap(lu.row(pivot_row));
    if (pivot_column != k) lu.col(k).swap(lu.col(pivot_column));
    const int below = n - k - 1;
    if (below == 0) {
      condition_estimate = largest_pivot / pivot_magnitude;
      break;
    }
    const double inverse_pivot = 1.0 / lu(k, k);
    auto multipliers = lu.col(k).segment(k + 1, below);
    multipliers *= inverse_pivot;
    // Rank-1 update of the trailing block and its column maxima as Eigen expressions (SIMD;
    // the same operations, so the same bits, as scalar loops). The column holding the next
    // pivot is the first with the largest maximum, its row the first that reaches it.
    auto trailing = lu.bottomRightCorner(below, below);
    trailing.noalias() -= multipliers * lu.row(k).segment(k + 1, below);
    column_maxima.head(below) = trailing.cwiseAbs().colwise().maxCoeff();
    pivot_magnitude = -1.0;
    for (int j = 0; j < below; ++j) {
      if (column_maxima(j) > pivot_magnitude) {
        pivot_magnitude = column_maxima(j);
        pivot_column = k + 1 + j;
      }
    }
    const double* const column = &lu(k + 1, pivot_column);
    pivot_row = k + 1;
    for (int i = 0; i < below; ++i) {
      if (std::abs(column[i]) == pivot_magnitude) {
        pivot_row = k + 1 + i;
        break;
      }
    }
  }
  SpeedVector y = b;
  for (int k = 0; k < n; ++k) std::swap(y(k), y(row_swap[k]));
  // L y' = y and U z = y' column by column (contiguous axpys; small sizes, no blocking).
  for (int k = 0; k < n; ++k) {
    const double value = y(k);
    for (int i = k + 1; i < n; ++i) y(i) -= value * lu(i, k);
  }
  for (int k = n - 1; k >= 0; --k) {
    const double value = y(k) / lu(k, k);
    y(k) = value;
    for (int i = 0; i < k; ++i) y(i) -= value * lu(i, k);
  }
  for (int k = n - 1; k >= 0; --k) std::swap(y(k), y(column_swap[k]));
  x = y;
  return true;
}

}  // namespace jointload::kane
