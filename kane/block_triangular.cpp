#include "kane/block_triangular.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kane/full_pivot_lu.hpp"

namespace jointload::kane {
namespace {

using Pattern = StructuralPattern;

// Per body, the unknowns with a force (`force`) or any load (`any`) on it.
struct BodyLoads {
  std::bitset<kMaxUnknowns> force;
  std::bitset<kMaxUnknowns> any;
};

void mark(std::array<BodyLoads, kMaxBodies>& bodies, BodyId body,
          const std::bitset<kMaxUnknowns>& unknowns, bool is_force) {
  if (body == kGround) return;
  bodies[body.index].any |= unknowns;
  if (is_force) bodies[body.index].force |= unknowns;
}

// Kuhn's augmenting path from row r; column_match[k] = row matched to column k or -1.
bool augment(const Pattern& pattern, int size, int r, std::array<bool, kMaxUnknowns>& visited,
             std::array<int, kMaxUnknowns>& column_match) {
  for (int k = 0; k < size; ++k) {
    if (!pattern[r].test(k) || visited[k]) continue;
    visited[k] = true;
    if (column_match[k] < 0 || augment(pattern, size, column_match[k], visited, column_match)) {
      column_match[k] = r;
      return true;
    }
  }
  return false;
}

// Tarjan's strongly connected components over the columns: column j -> column k when the row
// matched to j has a non-zero in column k.
struct Tarjan {
  const Pattern& pattern;
  const std::array<int, kMaxUnknowns>& column_match;
  int size;
  BlockTriangularForm& form;
  std::array<int, kMaxUnknowns> index{};
  std::array<int, kMaxUnknowns> low{};
  std::array<bool, kMaxUnknowns> on_stack{};
  std::array<int, kMaxUnknowns> stack{};
  int stack_size = 0;
  int next_index = 0;
  int placed = 0;

  void visit(int j) {
    index[j] = low[j] = next_index++;
    stack[stack_size++] = j;
    on_stack[j] = true;
    const int row = column_match[j];
    for (int k = 0; k < size; ++k) {
      if (k == j || !pattern[row].test(k)) continue;
      if (index[k] < 0) {
        visit(k);
        low[j] = std::min(low[j], low[k]);
      } else if (on_stack[k]) {
        low[j] = std::min(low[j], index[k]);
      }
    }
    if (low[j] != index[j]) return;
    // j roots a component; every component it reaches is already placed (sinks first).
    form.block_start[form.block_count++] = placed;
    int k = -1;
    do {
      k = stack[--stack_size];
      on_stack[k] = false;
      form.column_order[placed] = k;
      form.row_order[placed] = column_match[k];
      ++placed;
    } while (k != j);
  }
};

}  // namespace

Pattern structural_pattern(const Model& model,
                           const std::vector<std::bitset<kMaxUnknowns>>& dependent_support) {
  std::array<BodyLoads, kMaxBodies> bodies{};
  for (int l = 0; l < model.load_count(); ++l) {
    const Load& load = model.load(LoadId{l});
    const bool is_force = load.kind == LoadKind::Force;
    std::bitset<kMaxUnknowns> unknowns;
    if (load.magnitude == Magnitude::Unknown) {
      unknowns.set(load.unknown.index);
    } else if (load.magnitude == Magnitude::Dependent) {
      unknowns = dependent_support[load.dependent_index];
    }
    mark(bodies, load.on, unknowns, is_force);
    mark(bodies, load.reaction_on, unknowns, is_force);
  }
  Pattern pattern{};
  for (int r = 0; r < model.speed_count(); ++r) {
    const Speed& speed = model.speed(SpeedId{r});
    for (const BodyId body : speed.bodies) {
      const BodyLoads& loads = bodies[body.index];
      pattern[r] |= speed.kind == SpeedKind::Rotation ? loads.any : loads.force;
    }
  }
  return pattern;
}

void update_system_structure(const Model& model, const Eigen::MatrixXd& dependent_coefficient,
                             SystemStructure& structure) {
  bool changed = !structure.built;
  for (Eigen::Index d = 0; d < dependent_coefficient.rows(); ++d) {
    std::bitset<kMaxUnknowns> support;
    for (Eigen::Index k = 0; k < dependent_coefficient.cols(); ++k) {
      if (dependent_coefficient(d, k) != 0.0) support.set(static_cast<std::size_t>(k));
    }
    if (support != structure.dependent_support[d]) {
      structure.dependent_support[d] = support;
      changed = true;
    }
  }
  if (!changed) return;
  structure.form = block_triangular_form(structural_pattern(model, structure.dependent_support),
                                         model.unknown_count());
  structure.built = true;
}

BlockTriangularForm block_triangular_form(const Pattern& pattern, int size) {
  BlockTriangularForm form;
  form.size = size;
  std::array<int, kMaxUnknowns> column_match{};
  column_match.fill(-1);
  for (int r = 0; r < size; ++r) {
    std::array<bool, kMaxUnknowns> visited{};
    if (!augment(pattern, size, r, visited, column_match)) return form;  // structurally singular
  }
  Tarjan tarjan{pattern, column_match, size, form};
  tarjan.index.fill(-1);
  for (int j = 0; j < size; ++j) {
    if (tarjan.index[j] < 0) tarjan.visit(j);
  }
  form.block_start[form.block_count] = size;
  form.valid = true;
  return form;
}

bool solve_block_triangular_lu(const SystemMatrix& a, const SpeedVector& b,
                               const BlockTriangularForm& form, double rank_tolerance,
                               UnknownVector& x, double& condition_estimate) {
  if (form.block_count == 1)
    return solve_full_pivot_lu(a, b, rank_tolerance, x, condition_estimate);
  const double largest = a.cwiseAbs().maxCoeff();
  double smallest_last_pivot = std::numeric_limits<double>::infinity();
  UnknownVector solution(form.size);
  SystemMatrix block;
  SpeedVector y;
  for (int i = 0; i < form.block_count; ++i) {
    const int first = form.block_start[i];
    const int size = form.block_start[i + 1] - first;
    block.resize(size, size);
    y.resize(size);
    for (int p = 0; p < size; ++p) {
      const int row = form.row_order[first + p];
      double value = b(row);
      for (int q = 0; q < first; ++q) value -= a(row, form.column_order[q]) * solution(q);
      y(p) = value;
    }
    for (int q = 0; q < size; ++q) {
      const int column = form.column_order[first + q];
      for (int p = 0; p < size; ++p) block(p, q) = a(form.row_order[first + p], column);
    }
    double first_pivot = 0.0;
    double last_pivot = 0.0;
    if (!solve_full_pivot_lu_in_place(block, y, rank_tolerance, largest, first_pivot, last_pivot))
      return false;
    smallest_last_pivot = std::min(smallest_last_pivot, last_pivot);
    solution.segment(first, size) = y;
  }
  x.resize(form.size);
  for (int p = 0; p < form.size; ++p) x(form.column_order[p]) = solution(p);
  condition_estimate = largest / smallest_last_pivot;
  return true;
}

}  // namespace jointload::kane
