// The Monte Carlo sensitivity study (studies/sensitivity_study.hpp) of the bundled sample normal
// subject with the bundled 60-input distributions: 1000 samples (per sample: parameter changes,
// model compilation and a 51-frame inverse run) on 2 threads, then bands, peak distributions and
// the regression rankings. Target: under 5 s on two cores.
// Run: build/bench/bench_study_sensitivity --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include "lowerlimb/inverse_run.hpp"
#include "studies/sensitivity_study.hpp"

namespace {

void BM_Sensitivity(benchmark::State& state) {
  using namespace jointload;
  studies::SensitivityOptions options;
  options.samples = static_cast<std::size_t>(state.range(0));
  options.threads = static_cast<unsigned>(state.range(1));
  for (auto _ : state) {
    const studies::SensitivityResult r =
        studies::run_sensitivity_study(lowerlimb::default_subject_path(), options);
    benchmark::DoNotOptimize(r.peaks.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Sensitivity)
    ->Args({1000, 2})
    ->Args({1000, 1})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
