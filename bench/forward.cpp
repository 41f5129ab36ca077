// Forward knee model timings (lowerlimb/forward_run.hpp): one default response (dt = 1e-4 s to
// the turning point; target < 5 ms) and the report's whole 30-case sweep (target <= 1 s).
// Counters: steps, corrections per step and Jacobian factorisations per step (the Newton matrix
// is reused between steps, numerics/newmark.hpp).
#include <benchmark/benchmark.h>

#include "lowerlimb/forward_run.hpp"

namespace {

using namespace jointload::lowerlimb;

void BM_ForwardDefaultResponse(benchmark::State& state) {
  const ForwardCase c = read_forward_case(default_forward_case_path());
  ForwardSummary summary;
  for (auto _ : state) {
    ForwardRun run = run_forward(c);
    summary = run.summary;
    benchmark::DoNotOptimize(run.table.rows.data());
  }
  state.counters["steps"] = summary.steps;
  state.counters["corrections_per_step"] = summary.mean_iterations;
  state.counters["jacobians_per_step"] = summary.mean_jacobians;
}
BENCHMARK(BM_ForwardDefaultResponse)->Unit(benchmark::kMillisecond);

void BM_ForwardSweep(benchmark::State& state) {
  const ForwardCase c = read_forward_case(default_forward_case_path());
  const int threads = static_cast<int>(state.range(0));
  double iterations = 0.0;
  for (auto _ : state) {
    ForwardSweep sweep = run_sweep(c, threads, nullptr);
    iterations = 0.0;
    for (const auto& e : sweep.entries) iterations += e.summary.mean_iterations / 30.0;
    benchmark::DoNotOptimize(sweep.table.rows.data());
  }
  state.counters["corrections_per_step"] = iterations;
}
BENCHMARK(BM_ForwardSweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
