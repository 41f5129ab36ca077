// Rahman's elbow (upperlimb/elbow_run.hpp): one tester protocol cycle of specimen 1 with the
// bundled model (settling 0.2 s, then one 2 s period at 1 ms steps; target < 2 s on one core).
// Counters: steps, Newton corrections and fresh Newton matrices (Jacobians) per step.
#include <benchmark/benchmark.h>

#include <string>

#include "common/output.hpp"
#include "upperlimb/elbow_description.hpp"
#include "upperlimb/elbow_model.hpp"
#include "upperlimb/elbow_run.hpp"

namespace {

using namespace jointload::upperlimb;

void BM_ElbowCycle(benchmark::State& state) {
  const ElbowDescription d =
      read_elbow_description((jointload::data_dir() / "models" / "elbow_rahman2013.yaml").string());
  const ElbowModel model = build_elbow_model(d, static_cast<int>(state.range(0)), {});
  ElbowRun run;
  for (auto _ : state) {
    run = run_elbow_protocol(model);
    benchmark::DoNotOptimize(run.samples.data());
  }
  state.counters["steps"] = run.steps;
  state.counters["corrections_per_step"] =
      static_cast<double>(run.newton_iterations) / static_cast<double>(run.steps);
  state.counters["jacobians_per_step"] =
      static_cast<double>(run.fresh_jacobians) / static_cast<double>(run.steps);
}
BENCHMARK(BM_ElbowCycle)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
