// `jointload mocap` without the file writing: read a trial, condition it, estimate the segment
// poses, prepare the ground reaction, compile the mocap knee model and solve every frame
// (issue 12 target: a 14 s trial in under 0.5 s).
//   BM_GaitTrial, BM_StairTrial: the bundled Grand Challenge C3D files (2.4 s and 5.1 s), from
//     the file to the solved frames.
//   BM_Synthetic14s: a 14 s trial of the synthetic leg (tests/kinematics_input/synthetic_leg.hpp:
//     17 markers at 120 Hz, a 1200 Hz ground reaction under the foot), held in memory, from the
//     conditioning (6 Hz filter) to the solved frames; the C3D parse of a 14 s file is
//     bench_mocap_read's BM_Synthetic14s.
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

#include "kinematics_input/mocap_subject.hpp"
#include "kinematics_input/trial_file.hpp"
#include "lowerlimb/mocap_run.hpp"
#include "lowerlimb/mocap_trial.hpp"
#include "tests/kinematics_input/synthetic_leg.hpp"

namespace {

using namespace jointload;

const std::string kData = JOINTLOAD_DATA_DIR;

void end_to_end(benchmark::State& state, const std::string& file) {
  const kin::MocapSubject subject =
      kin::read_mocap_subject(kData + "/subjects/grand_challenge_jw.yaml");
  std::size_t frames = 0;
  for (auto _ : state) {
    auto trial = std::make_shared<lowerlimb::MocapTrialData>(lowerlimb::prepare_mocap_trial(
        kin::read_trial(kData + "/trials/grand_challenge_jw/" + file), subject));
    const lowerlimb::MocapRun run = lowerlimb::run_mocap_model(trial, subject.sex);
    frames = run.result.frames;
    benchmark::DoNotOptimize(run.result.values.data());
  }
  state.counters["frames"] = static_cast<double>(frames);
}

void BM_GaitTrial(benchmark::State& state) { end_to_end(state, "jw_ngait_og3.c3d"); }
void BM_StairTrial(benchmark::State& state) { end_to_end(state, "jw_stairupf1.c3d"); }

kin::MotionCaptureTrial synthetic_14s() {
  const kin::synthetic::Leg leg;
  kin::MotionCaptureTrial trial;
  trial.source = "synthetic14s.c3d";
  trial.markers = kin::synthetic::make_trial(leg, 14 * 120, 120.0, 0.0005, 7);
  trial.vertical_axis = 2;
  kin::GroundReactionSeries s;
  s.name = "FP1";
  s.rate_hz = 1200.0;
  for (int k = 0; k < (14 * 120 - 1) * 10 + 1; ++k) {
    const double t = k / s.rate_hz;
    const kin::synthetic::ConstructionPoses p = kin::synthetic::construction_poses(leg, t);
    const Eigen::Vector3d foot = p.foot.translation;
    s.force_N.emplace_back(30.0 * std::sin(3 * t), 10.0, 700.0 + 100.0 * std::sin(5 * t));
    s.cop_m.emplace_back(foot.x() + 0.05, foot.y(), 0.0);
    s.free_moment_Nm.emplace_back(0.0, 0.0, std::sin(t));
    s.loaded.push_back(true);
  }
  trial.ground_reactions.push_back(s);
  return trial;
}

void BM_Synthetic14s(benchmark::State& state) {
  const kin::MotionCaptureTrial trial = synthetic_14s();
  const kin::MocapSubject subject =
      kin::parse_mocap_subject(kin::synthetic::subject_yaml(), "bench.yaml");
  std::size_t frames = 0;
  for (auto _ : state) {
    auto data =
        std::make_shared<lowerlimb::MocapTrialData>(lowerlimb::prepare_mocap_trial(trial, subject));
    const lowerlimb::MocapRun run = lowerlimb::run_mocap_model(data, subject.sex);
    frames = run.result.frames;
    benchmark::DoNotOptimize(run.result.values.data());
  }
  state.counters["frames"] = static_cast<double>(frames);
}

BENCHMARK(BM_GaitTrial)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StairTrial)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Synthetic14s)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
