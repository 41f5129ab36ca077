// Per-frame pose estimation must not touch the heap (fixed-size Eigen, Model/Data split). The
// global operator new of this test program counts allocations while a flag is up.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "kinematics_input/segment_kinematics.hpp"
#include "tests/kinematics_input/synthetic_leg.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

// Not inlined: inlined into gtest's `new TestClass` / `delete`, gcc -O1 with the sanitizers
// (scripts/sanitize.sh) sees operator new's block reach free() and warns -Wmismatched-new-delete.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (counting.load()) ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace jointload::kin {
namespace {

TEST(SegmentKinematicsNoAllocation, EvaluatingAFrameAllocatesNothing) {
  const synthetic::Leg leg;
  const MarkerTrajectories trial = synthetic::make_trial(leg, 240, 120.0, 0.0005, 4);
  const SegmentKinematics k =
      estimate_segment_kinematics(trial, parse_mocap_subject(synthetic::subject_yaml(), "s.yaml"));
  std::array<ClusterPoints, kSegmentCount> observed;
  FrameKinematics out;
  allocations = 0;
  counting = true;
  for (int f = 0; f < 240; ++f) {
    observe_frame(trial, k.model, f, observed);
    evaluate_frame(k.model, observed, out);
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_TRUE(out.valid);
  EXPECT_LT((out.knee_centre - k.frames[239].knee_centre).norm(), 1e-15);
}

}  // namespace
}  // namespace jointload::kin
