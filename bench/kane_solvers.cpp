// The engine's hand-written solvers against Eigen's on the same matrices, to earn their place
// (issue 11): the complete-pivoting LU (kane/full_pivot_lu.hpp, square full-rank systems) against
// Eigen::FullPivLU, and the column-pivoted QR (kane/pivoted_qr.hpp, every other system) against
// Eigen::ColPivHouseholderQR, both Eigen decompositions on the engine's bounded-size matrix type
// (kane::SystemMatrix, no heap allocation). Eigen::PartialPivLU is listed for scale: it is faster
// but neither rank revealing nor a condition estimate.
// Matrices: the compiled Outten knee's 12 x 12 system at t = 0.6 of the sample subject
// (data/models/outten2005_knee.yaml), and a 24 x 24 (the engine's maximum) with a fixed seed.
// Each iteration factorizes and solves once.
// Run with --benchmark_repetitions=10 --benchmark_report_aggregates_only=true.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <random>

#include "kane/full_pivot_lu.hpp"
#include "kane/pivoted_qr.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "model/solve.hpp"

namespace {

using namespace jointload;

struct System {
  kane::SystemMatrix a;
  kane::SpeedVector b;
};

System outten_system() {
  const lowerlimb::LoadedSubject s = lowerlimb::load_subject(lowerlimb::default_subject_path());
  const lowerlimb::InverseModel m = lowerlimb::build_inverse_model(s.subject, s.kinematics);
  model::Data data(m.model);
  model::solve_frame(m.model, data, 0.6);
  return {data.kane.system_matrix, data.kane.system_rhs};
}

System largest_system() {
  std::mt19937_64 random(20261222);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  System s;
  s.a.resize(kane::kMaxUnknowns, kane::kMaxUnknowns);
  s.b.resize(kane::kMaxUnknowns);
  for (int j = 0; j < kane::kMaxUnknowns; ++j)
    for (int i = 0; i < kane::kMaxUnknowns; ++i) s.a(i, j) = uniform(random);
  s.a.diagonal().array() += 4.0;  // well conditioned
  for (int i = 0; i < kane::kMaxUnknowns; ++i) s.b(i) = uniform(random);
  return s;
}

System make(int which) { return which == 12 ? outten_system() : largest_system(); }

void BM_HandFullPivotLu(benchmark::State& state) {
  const System s = make(static_cast<int>(state.range(0)));
  kane::UnknownVector x(s.a.cols());
  double condition = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kane::solve_full_pivot_lu(s.a, s.b, 1e-10, x, condition));
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_HandFullPivotLu)->Arg(12)->Arg(24);

void BM_EigenFullPivLu(benchmark::State& state) {
  const System s = make(static_cast<int>(state.range(0)));
  Eigen::FullPivLU<kane::SystemMatrix> lu(s.a.rows(), s.a.cols());
  kane::UnknownVector x(s.a.cols());
  for (auto _ : state) {
    lu.compute(s.a);
    x = lu.solve(s.b);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_EigenFullPivLu)->Arg(12)->Arg(24);

void BM_EigenPartialPivLu(benchmark::State& state) {
  const System s = make(static_cast<int>(state.range(0)));
  Eigen::PartialPivLU<kane::SystemMatrix> lu(s.a.rows());
  kane::UnknownVector x(s.a.cols());
  for (auto _ : state) {
    lu.compute(s.a);
    x = lu.solve(s.b);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_EigenPartialPivLu)->Arg(12)->Arg(24);

void BM_HandPivotedQr(benchmark::State& state) {
  const System s = make(static_cast<int>(state.range(0)));
  kane::PivotedQr qr;
  kane::SpeedVector work(s.a.rows());
  kane::UnknownVector x(s.a.cols());
  for (auto _ : state) {
    kane::compute_pivoted_qr(s.a, 1e-10, qr);
    kane::solve_pivoted_qr(qr, s.b, work, x);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_HandPivotedQr)->Arg(12)->Arg(24);

void BM_EigenColPivHouseholderQr(benchmark::State& state) {
  const System s = make(static_cast<int>(state.range(0)));
  Eigen::ColPivHouseholderQR<kane::SystemMatrix> qr(s.a.rows(), s.a.cols());
  qr.setThreshold(1e-10);
  kane::UnknownVector x(s.a.cols());
  for (auto _ : state) {
    qr.compute(s.a);
    x = qr.solve(s.b);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_EigenColPivHouseholderQr)->Arg(12)->Arg(24);

}  // namespace

BENCHMARK_MAIN();
