// A long inverse run as `jointload inverse -o DIR --frames N` does it (app/cmd_inverse.cpp), split
// into its parts: the solve (lowerlimb::run_inverse over N frames of the bundled sample normal
// subject) and the output set (loads.csv, loads.sto, summary.yaml, report.md; full precision).
// Issue 16's target: 100,000 frames in under 0.6 s wall. BM_InverseCommand is the command's work
// after start-up (load the subject, solve, check, warn, write the set into a staging folder and
// move it into place); BM_InverseOutputs is the writer alone from a solved run, reading the loads
// in place (lowerlimb::loads_view) as the command does; BM_InverseLoadsTable is the row-by-row
// table the writer no longer builds. Real time throughout (the work runs on every core). The wall
// time of the whole process is measured with `time jointload inverse ...` (README, Speed).
// Run: build/bench/bench_study_inverse_run --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <filesystem>

#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "lowerlimb/inverse_run.hpp"
#include "report/plausibility.hpp"
#include "studies/sample_study.hpp"

namespace {

using namespace jointload;

const lowerlimb::LoadedSubject& bundled_subject() {
  static const lowerlimb::LoadedSubject loaded =
      lowerlimb::load_subject(lowerlimb::default_subject_path(), "");
  return loaded;
}

lowerlimb::InverseRun solve(int frames, unsigned threads = 0) {
  lowerlimb::InverseRunOptions options;
  options.frames = frames;
  options.threads = threads;
  return lowerlimb::run_inverse(bundled_subject().subject, bundled_subject().kinematics, options);
}

std::filesystem::path bench_folder() {
  return std::filesystem::temp_directory_path() / "jointload_bench_inverse_run";
}

// Args: frames, threads (0: every core, as the inverse command runs it).
void BM_InverseSolve(benchmark::State& state) {
  for (auto _ : state) {
    const lowerlimb::InverseRun run =
        solve(static_cast<int>(state.range(0)), static_cast<unsigned>(state.range(1)));
    benchmark::DoNotOptimize(run.result.values.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_InverseSolve)
    ->Args({100000, 0})
    ->Args({100000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The loads table (physical and normalised columns) every writer reads: built once per run.
void BM_InverseLoadsTable(benchmark::State& state) {
  const lowerlimb::InverseRun run = solve(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const NumericTable loads = run.result.table();
    benchmark::DoNotOptimize(loads.rows.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_InverseLoadsTable)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_InverseOutputs(benchmark::State& state) {
  const studies::SampleStudy study{bundled_subject().subject,
                                   solve(static_cast<int>(state.range(0))), 0.0};
  studies::SampleOutputOptions output;
  output.plots = false;
  output.command = "jointload inverse";
  for (auto _ : state) {
    OutputFolder out(bench_folder());
    studies::write_sample_outputs(study, lowerlimb::loads_view(study.run), out, output);
    out.commit();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  std::filesystem::remove_all(bench_folder());
}
BENCHMARK(BM_InverseOutputs)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

// `jointload inverse -o DIR --frames N -q` (app/cmd_inverse.cpp) without the process start.
void BM_InverseCommand(benchmark::State& state) {
  studies::SampleOutputOptions output;
  output.plots = false;
  output.command = "jointload inverse";
  for (auto _ : state) {
    OutputFolder out(bench_folder());
    const lowerlimb::LoadedSubject loaded =
        lowerlimb::load_subject(lowerlimb::default_subject_path(), "");
    lowerlimb::InverseRunOptions options;
    options.frames = static_cast<int>(state.range(0));
    options.threads = 0;
    const studies::SampleStudy study{
        loaded.subject, lowerlimb::run_inverse(loaded.subject, loaded.kinematics, options), 0.0};
    const NumericTableView loads = lowerlimb::loads_view(study.run);
    require_finite(loads, "loads");
    output.warnings = report::run_warnings(study.run.result, loads);
    studies::write_sample_outputs(study, loads, out, output);
    out.commit();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  std::filesystem::remove_all(bench_folder());
}
BENCHMARK(BM_InverseCommand)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
