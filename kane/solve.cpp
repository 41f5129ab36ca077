#include "kane/solve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include <Eigen/SVD>

#include "kane/assembly.hpp"
#include "kane/full_pivot_lu.hpp"

namespace jointload::kane {
namespace {

// Unknowns with support in the null space of A, from the pivoted QR A P = Q [R11 R12; 0 0]:
// the null space is spanned by the columns of P [-R11^-1 R12; I].
std::bitset<kMaxUnknowns> null_space_support(const Data& data, int rank, int unknown_count) {
  std::bitset<kMaxUnknowns> support;
  const int free_count = unknown_count - rank;
  using Block =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxUnknowns, kMaxUnknowns>;
  Block basis = Block::Zero(unknown_count, free_count);
  const SystemMatrix& qr = data.factorization.qr;
  if (rank > 0) {
    basis.topRows(rank) = -qr.topLeftCorner(rank, rank)
                               .triangularView<Eigen::Upper>()
                               .solve(qr.block(0, rank, rank, free_count));
  }
  basis.bottomRows(free_count).setIdentity();
  const auto& permutation = data.factorization.permutation;
  for (int j = 0; j < free_count; ++j) {
    const double scale = basis.col(j).cwiseAbs().maxCoeff();
    for (int i = 0; i < unknown_count; ++i) {
      if (std::abs(basis(i, j)) > 1e-8 * scale) support.set(permutation[i]);
    }
  }
  return support;
}

}  // namespace

SolveStatus solve(const Model& model, Data& data, const SolveOptions& options) {
  SolveStatus status;
  const int unknown_count = model.unknown_count();
  const SystemMatrix& a = data.system_matrix;
  const SpeedVector& b = data.system_rhs;
  // A finite sum of squares means every entry is finite (NaN and infinity propagate), so the
  // entry-by-entry check runs only when the sums are not finite (a NaN, an infinity, or an
  // overflow of the squares). The sums are the norms the residual test needs below.
  const double a_squared_norm = a.squaredNorm();
  const double b_squared_norm = b.squaredNorm();
  if (!std::isfinite(a_squared_norm + b_squared_norm) && (!a.allFinite() || !b.allFinite())) {
    status.code = SolveCode::NonFinite;
    data.unknowns.setConstant(unknown_count, std::numeric_limits<double>::quiet_NaN());
    return status;
  }
  if (unknown_count == 0) {
    data.unknowns.resize(0);
    status.relative_residual = 0.0;
    return status;
  }

  // A square system of full rank (the common case) takes the cheaper complete-pivoting LU;
  // non-square and rank-deficient ones the rank-revealing QR.
  if (a.rows() == a.cols() &&
      solve_full_pivot_lu(a, b, options.rank_tolerance, data.unknowns, status.condition_estimate)) {
    status.rank = unknown_count;
  } else {
    compute_pivoted_qr(a, options.rank_tolerance, data.factorization);
    status.rank = data.factorization.rank;
    const int diagonal = static_cast<int>(std::min(a.rows(), a.cols()));
    const SystemMatrix& qr = data.factorization.qr;
    if (diagonal > 0) {
      status.condition_estimate = std::abs(qr(0, 0)) / std::abs(qr(diagonal - 1, diagonal - 1));
    }
    solve_pivoted_qr(data.factorization, b, data.solve_work, data.unknowns);
  }

  const double scale = std::sqrt(a_squared_norm) * data.unknowns.norm() + std::sqrt(b_squared_norm);
  // A x - b column by column (contiguous axpys) into the solve workspace, which is free again.
  SpeedVector& residual = data.solve_work;
  residual = -b;
  for (int k = 0; k < unknown_count; ++k) residual += data.unknowns(k) * a.col(k);
  status.relative_residual = scale > 0.0 ? residual.norm() / scale : 0.0;

  if (options.exact_condition) {
    const Eigen::MatrixXd dense = a;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(dense);
    const auto& sigma = svd.singularValues();
    status.exact_condition = sigma(0) / sigma(sigma.size() - 1);
  }

  if (status.rank < unknown_count) {
    status.code = SolveCode::RankDeficient;
    status.undetermined = null_space_support(data, status.rank, unknown_count);
  } else if (status.relative_residual > options.residual_tolerance) {
    status.code = SolveCode::Inconsistent;
  } else if (!(status.condition_estimate <= options.condition_warning)) {
    status.code = SolveCode::IllConditioned;
  }
  return status;
}

SolveStatus assemble_and_solve(const Model& model, Data& data, const SolveOptions& options) {
  assemble(model, data);
  return solve(model, data, options);
}

std::string describe(const Model& model, const SolveStatus& status, const std::string& context) {
  std::ostringstream out;
  const std::string prefix = context.empty() ? std::string() : context + ": ";
  const int n = model.unknown_count();
  switch (status.code) {
    case SolveCode::Ok:
      return std::string();
    case SolveCode::IllConditioned:
      out << prefix << "ill-conditioned Kane system (condition estimate "
          << status.condition_estimate << ", " << model.speed_count() << " speeds, " << n
          << " unknowns)";
      break;
    case SolveCode::RankDeficient: {
      out << prefix << "rank-deficient Kane system (rank " << status.rank << " of " << n
          << "): the generalized speeds do not determine the unknowns";
      const char* separator = " ";
      for (int k = 0; k < n; ++k) {
        if (!status.undetermined.test(k)) continue;
        out << separator << model.unknown_name(UnknownId{k});
        separator = ", ";
      }
      break;
    }
    case SolveCode::Inconsistent:
      out << prefix << "inconsistent Kane system (" << model.speed_count() << " equations, " << n
          << " unknowns, relative residual " << status.relative_residual << ")";
      break;
    case SolveCode::NonFinite:
      out << prefix << "Kane system holds NaN or infinity (check the motion and load inputs)";
      break;
  }
  return out.str();
}

}  // namespace jointload::kane
