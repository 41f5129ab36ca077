// The block-triangular form of a Kane system (kane/block_triangular.hpp): the form's invariants on
// a hand-made pattern, block back-substitution against Eigen's FullPivLU on matrices with that
// pattern, failure on a singular diagonal block, and the structure a model's topology gives.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "kane/block_triangular.hpp"
#include "kane/kane.hpp"

namespace jointload::kane {
namespace {

// 6 x 6: {0, 1} reach each other, 2 is reached from 1 only, {3, 4, 5} form a cycle that reads 0.
StructuralPattern example_pattern() {
  StructuralPattern p{};
  const int entries[][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 1}, {1, 2}, {2, 2}, {3, 3},
                            {3, 4}, {4, 4}, {4, 5}, {5, 5}, {5, 3}, {5, 0}};
  for (const auto& e : entries) p[e[0]].set(e[1]);
  return p;
}

// Every row of block i has non-zeros only in the columns of blocks 0..i (solve order), and the
// orders are permutations.
void expect_block_triangular(const StructuralPattern& p, const BlockTriangularForm& form) {
  ASSERT_TRUE(form.valid);
  std::vector<int> block_of_column(form.size, -1);
  std::vector<bool> row_seen(form.size, false);
  for (int i = 0; i < form.block_count; ++i) {
    for (int q = form.block_start[i]; q < form.block_start[i + 1]; ++q) {
      ASSERT_EQ(block_of_column[form.column_order[q]], -1);
      block_of_column[form.column_order[q]] = i;
      ASSERT_FALSE(row_seen[form.row_order[q]]);
      row_seen[form.row_order[q]] = true;
    }
  }
  for (int i = 0; i < form.block_count; ++i) {
    for (int q = form.block_start[i]; q < form.block_start[i + 1]; ++q) {
      const int row = form.row_order[q];
      for (int k = 0; k < form.size; ++k) {
        if (p[row].test(k)) {
          EXPECT_LE(block_of_column[k], i) << "row " << row << " column " << k;
        }
      }
    }
  }
}

SystemMatrix random_matrix(const StructuralPattern& p, int n, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  SystemMatrix a = SystemMatrix::Zero(n, n);
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < n; ++k)
      if (p[r].test(k)) a(r, k) = uniform(random) + (r == k ? 3.0 : 0.0);
  return a;
}

TEST(BlockTriangular, FormSplitsThePatternIntoItsStronglyConnectedBlocks) {
  const StructuralPattern p = example_pattern();
  const BlockTriangularForm form = block_triangular_form(p, 6);
  expect_block_triangular(p, form);
  EXPECT_EQ(form.block_count, 3);  // {2}, {0, 1}, {3, 4, 5}
  EXPECT_EQ(form.block_start[1] - form.block_start[0], 1);
  EXPECT_EQ(form.column_order[0], 2);
}

TEST(BlockTriangular, StructurallySingularPatternHasNoForm) {
  StructuralPattern p = example_pattern();
  p[2].reset();  // row 2 empty: no perfect matching
  EXPECT_FALSE(block_triangular_form(p, 6).valid);
}

TEST(BlockTriangular, BlockBackSubstitutionMatchesTheWholeSystemSolve) {
  const StructuralPattern p = example_pattern();
  const BlockTriangularForm form = block_triangular_form(p, 6);
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const SystemMatrix a = random_matrix(p, 6, seed);
    SpeedVector b = SpeedVector::Ones(6);
    b(3) = -2.0;
    UnknownVector x;
    double condition = 0.0;
    ASSERT_TRUE(solve_block_triangular_lu(a, b, form, 1e-10, x, condition));
    const Eigen::MatrixXd dense = a;
    const Eigen::VectorXd expected = dense.fullPivLu().solve(Eigen::VectorXd(b));
    EXPECT_LE((x - expected).norm(), 1e-13 * expected.norm()) << "seed " << seed;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(dense);
    const auto& sigma = svd.singularValues();
    EXPECT_GE(condition, 1.0);
    EXPECT_LE(condition, sigma(0) / sigma(5) * (1 + 1e-12));  // a lower bound
  }
}

TEST(BlockTriangular, SingularDiagonalBlockFails) {
  const StructuralPattern p = example_pattern();
  const BlockTriangularForm form = block_triangular_form(p, 6);
  SystemMatrix a = random_matrix(p, 6, 7);
  a.row(1) = 2.0 * a.row(0);  // block {0, 1} singular; the others are not
  a(1, 2) = 0.5;              // row 1 keeps its entry outside the block
  UnknownVector x = UnknownVector::Constant(6, 42.0);
  double condition = 0.0;
  EXPECT_FALSE(solve_block_triangular_lu(a, SpeedVector::Ones(6), form, 1e-10, x, condition));
  EXPECT_EQ(x(0), 42.0);  // left alone
}

// A body on ground with a hip-like joint: rotations about and translations along N's axes, an
// unknown force and torque; the torque enters only the rotation rows, so it is solved last from
// the rotation rows alone: two 3 x 3 blocks. A dependent force with a non-zero coefficient on a
// torque unknown brings that unknown into the translation rows and joins them into one 6 x 6
// block; a zero coefficient does not.
TEST(BlockTriangular, ModelTopologyGivesTheBlocksAndDependentCoefficientsJoinThem) {
  Model model;
  const BodyId body = model.add_body("body", 2.0, Matrix3::Identity() * 0.1);
  const PointId joint = model.add_point("joint", body, Vector3(0.0, 0.3, 0.0));
  for (int i = 0; i < 3; ++i) {
    model.add_rotation_speed("R" + std::to_string(i), {body}, ground_axis(Vector3::Unit(i)), joint);
    model.add_translation_speed("T" + std::to_string(i), {body}, ground_axis(Vector3::Unit(i)));
  }
  for (int i = 0; i < 3; ++i)
    model.add_unknown_force("F" + std::to_string(i), body, joint, ground_axis(Vector3::Unit(i)));
  for (int i = 0; i < 3; ++i)
    model.add_unknown_torque("M" + std::to_string(i), body, ground_axis(Vector3::Unit(i)));
  const LoadId spring =
      model.add_dependent_force("spring", body, joint, ground_axis(Vector3::UnitX()));
  Data data(model);
  update_system_structure(model, data.dependent_coefficient, data.system_structure);
  EXPECT_EQ(data.system_structure.form.block_count, 2);
  set_dependent_load(model, data, spring, 1.0);
  set_dependent_coefficient(model, data, spring, UnknownId{3}, 0.0);
  update_system_structure(model, data.dependent_coefficient, data.system_structure);
  EXPECT_EQ(data.system_structure.form.block_count, 2);
  set_dependent_coefficient(model, data, spring, UnknownId{3}, 0.7);  // force 0.7 M0 along N1
  update_system_structure(model, data.dependent_coefficient, data.system_structure);
  EXPECT_EQ(data.system_structure.form.block_count, 1);
}

}  // namespace
}  // namespace jointload::kane
