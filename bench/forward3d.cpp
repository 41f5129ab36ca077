// Engin's 3-D knee timings (lowerlimb/forward_knee3d_run.hpp), dt = 1e-4 s, Newmark:
//  - BM_Forward3dPulseToTurningPoint: the bundled default case with a decaying-sine 20 N, 0.05 s
//    anterior pulse, the sweep pulse of Engin's 3-D knee that reaches its turning point
//    (0.2694 s, 2694 steps; target < 50 ms);
//  - BM_Forward3dDefaultCase: the bundled default case as it is (rect 20 N, 0.15 s, 1500 steps);
//  - BM_Forward2dDefaultResponse: the 2-D default to its turning point, for comparison (target
//    < 5 ms; bench/forward.cpp has it too).
// Counters: steps and Newton corrections per step.
#include <benchmark/benchmark.h>

#include "lowerlimb/forward_knee3d_case.hpp"
#include "lowerlimb/forward_knee3d_run.hpp"
#include "lowerlimb/forward_run.hpp"

namespace {

using namespace jointload::lowerlimb;

void run_3d(benchmark::State& state, const Knee3dCase& c) {
  Knee3dSummary summary;
  for (auto _ : state) {
    Knee3dRun run = run_forward3d(c);
    summary = run.summary;
    benchmark::DoNotOptimize(run.table.rows.data());
  }
  state.counters["steps"] = summary.steps;
  state.counters["corrections_per_step"] = summary.mean_iterations;
  state.counters["jacobians_per_step"] = summary.mean_jacobians;
  state.counters["turning_point"] = summary.stop == ForwardStop::TurningPoint ? 1 : 0;
}

void BM_Forward3dPulseToTurningPoint(benchmark::State& state) {
  Knee3dCase c = read_forward3d_case(default_forward3d_case_path());
  c.pulse.shape.shape = PulseShape::DecayingSine;
  c.pulse.shape.duration_s = 0.05;
  c.stop_rule = StopRule::TurningPoint;
  c.end_time_s = 1.0;
  run_3d(state, c);
}
BENCHMARK(BM_Forward3dPulseToTurningPoint)->Unit(benchmark::kMillisecond);

void BM_Forward3dDefaultCase(benchmark::State& state) {
  run_3d(state, read_forward3d_case(default_forward3d_case_path()));
}
BENCHMARK(BM_Forward3dDefaultCase)->Unit(benchmark::kMillisecond);

void BM_Forward2dDefaultResponse(benchmark::State& state) {
  const ForwardCase c = read_forward_case(default_forward_case_path());
  ForwardSummary summary;
  for (auto _ : state) {
    ForwardRun run = run_forward(c);
    summary = run.summary;
    benchmark::DoNotOptimize(run.table.rows.data());
  }
  state.counters["steps"] = summary.steps;
  state.counters["corrections_per_step"] = summary.mean_iterations;
}
BENCHMARK(BM_Forward2dDefaultResponse)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
