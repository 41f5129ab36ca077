// A whole inverse frame of the compiled Outten knee (model::solve_frame: kinematics, elements,
// Kane assembly and solve, dependent loads, outputs) must not touch the heap. Counted at malloc
// itself (tests/heap_counter.hpp), so Eigen's allocations are seen as well as operator new's.
#include <gtest/gtest.h>

#include <vector>

#include "lowerlimb/inverse_run.hpp"
#include "model/solve.hpp"
#include "tests/heap_counter.hpp"

namespace jointload::lowerlimb {
namespace {

TEST(InverseFrameNoAllocation, SolveFrameAllocatesNothing) {
  const LoadedSubject s = load_subject(default_subject_path());
  const InverseModel m = build_inverse_model(s.subject, s.kinematics);
  model::Data data(m.model);
  ASSERT_TRUE(model::solve_frame(m.model, data, 0.0).ok());  // warm-up
  const std::vector<double> first(data.row.begin(), data.row.end());

  long allocations = 0;
  bool all_ok = true;
  {
    const testing::HeapCounter counter;
    for (int frame = 0; frame <= 100; ++frame)
      all_ok = model::solve_frame(m.model, data, frame / 100.0).ok() && all_ok;
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(all_ok);
  ASSERT_TRUE(model::solve_frame(m.model, data, 0.0).ok());
  for (std::size_t c = 0; c < first.size(); ++c) EXPECT_EQ(data.row[c], first[c]) << c;
}

// The counter itself: an Eigen dynamic vector and a std::vector are both seen.
TEST(InverseFrameNoAllocation, CounterSeesEigenAndStandardAllocations) {
  long allocations = 0;
  {
    const testing::HeapCounter counter;
    Eigen::VectorXd v(100);
    v.setZero();
    std::vector<int> w(10);
    allocations = counter.count();
    EXPECT_EQ(v.sum() + w.size(), 10.0);
  }
  EXPECT_EQ(allocations, 2);
}

}  // namespace
}  // namespace jointload::lowerlimb
