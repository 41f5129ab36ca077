#pragma once
// The block-triangular form of a square Kane system A x = b, fixed by the model's topology, and
// its solution by block back-substitution with the complete-pivoting LU (kane/full_pivot_lu.hpp)
// on each diagonal block.
//
// Structure: A(r, k) = sum over the bodies B that speed u_r moves of v_r . R_k(B) + w_r . T_k(B),
// where (R_k(B), T_k(B)) is unknown x_k's wrench on B. So A(r, k) is exactly zero unless x_k acts
// on a body u_r moves: as a force (both partial velocities see it) or a torque (only a rotation
// speed sees it, a translation has w_r = 0), itself or through a dependent load whose coefficient
// c_k is not zero (kane::assemble skips zero coefficients). This structural pattern is fixed by the
// model's topology except for the dependent coefficients, which are set per frame: the form is
// rebuilt (allocation-free, a few microseconds) only when the set of non-zero dependent
// coefficients changes. A maximum matching of rows to columns (Kuhn's augmenting paths) and
// Tarjan's strongly connected components of the matched graph (Duff and Reid 1978) give row and
// column orders in which A is block upper triangular; Tarjan emits the blocks sinks first, which
// is the order of block back-substitution. Cost: an LU of each diagonal block instead of the
// whole system (the Outten knee: 9 x 9 and 3 x 3 instead of 12 x 12).
//
// Rank: a block-triangular matrix is singular exactly when a diagonal block is, so a failed block
// LU means the caller's rank-revealing QR of the whole system (kane/pivoted_qr.hpp), which names
// the undetermined unknowns as before. Every block's pivots are held against
// rank_tolerance * max |a_ij| of the whole A, the reference the whole-system LU uses. Condition:
// A^-1 is block triangular with diagonal blocks A_ii^-1, so 1 / U_last of every block is an entry
// of A^-1 and max |a_ij| / min over the blocks of |U_last| is a lower bound of the 2-norm condition
// number (the whole-system LU's estimate when there is one block).
#include <array>
#include <bitset>
#include <vector>

#include "kane/dimensions.hpp"
#include "kane/model.hpp"

namespace jointload::kane {

struct BlockTriangularForm {
  // False when the system is not square or is structurally singular (no perfect matching): the
  // solver then takes the whole system.
  bool valid = false;
  int size = 0;
  int block_count = 0;
  // Position p of the permuted system holds row row_order[p] and column column_order[p]; block i
  // is positions block_start[i] .. block_start[i + 1] - 1, in the order they are solved.
  std::array<int, kMaxUnknowns> row_order{};
  std::array<int, kMaxUnknowns> column_order{};
  std::array<int, kMaxUnknowns + 1> block_start{};
};

using StructuralPattern = std::array<std::bitset<kMaxUnknowns>, kMaxSpeeds>;

// The structural pattern described above: bit k of entry r is set when A(r, k) may be non-zero.
// dependent_support[d] holds the unknowns with a non-zero coefficient in dependent load row d.
StructuralPattern structural_pattern(
    const Model& model, const std::vector<std::bitset<kMaxUnknowns>>& dependent_support);

// The block-triangular form of a square pattern (rows = columns = size).
BlockTriangularForm block_triangular_form(const StructuralPattern& pattern, int size);

// The form of a Data's square system and the dependent coefficients it was built for.
struct SystemStructure {
  BlockTriangularForm form;
  std::vector<std::bitset<kMaxUnknowns>> dependent_support;  // per dependent load row
  bool built = false;
};

// Rebuilds structure.form when the non-zero entries of dependent_coefficient (dependent load
// row x unknown, kane::Data) differ from those it was built for. Allocation-free once
// structure.dependent_support has one entry per dependent load row.
void update_system_structure(const Model& model, const Eigen::MatrixXd& dependent_coefficient,
                             SystemStructure& structure);

// Solves the square system A x = b by block back-substitution (form.valid). Returns false, leaving
// x alone, when a block pivot is at or below rank_tolerance * max |a_ij|.
bool solve_block_triangular_lu(const SystemMatrix& a, const SpeedVector& b,
                               const BlockTriangularForm& form, double rank_tolerance,
                               UnknownVector& x, double& condition_estimate);

}  // namespace jointload::kane
