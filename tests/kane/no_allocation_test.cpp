// Assembling and solving a frame must not touch the heap (Model/Data split, fixed-max sizes).
// Counted at malloc itself (tests/heap_counter.hpp): Eigen's allocations as well as operator new's.
#include <gtest/gtest.h>

#include <vector>

#include "kane/kane.hpp"
#include "random_system.hpp"
#include "tests/heap_counter.hpp"

namespace jointload::kane {
namespace {

TEST(KaneNoAllocation, AssembleAndSolveAllocateNothing) {
  const testing::RandomSystem s = testing::make_random_system(2, 77);
  const testing::BuiltModel built = testing::build_model(s, testing::SpeedChoice::Chain, 77);
  Data data(built.model);
  testing::fill_data(s, built, data);
  ASSERT_TRUE(assemble_and_solve(built.model, data).solved());  // warm-up
  const Eigen::VectorXd first = data.unknowns;

  SolveStatus status;
  long allocations = 0;
  {
    const jointload::testing::HeapCounter counter;
    for (int frame = 0; frame < 10; ++frame) {
      testing::fill_data(s, built, data);
      status = assemble_and_solve(built.model, data);
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_TRUE(status.solved());
  EXPECT_LT((data.unknowns - first).norm(), 1e-12 * first.norm());
}

// The counter itself (also under AddressSanitizer, where it counts through the sanitizer's hook):
// an Eigen dynamic vector and a std::vector are both seen.
TEST(KaneNoAllocation, CounterSeesEigenAndStandardAllocations) {
  long allocations = 0;
  {
    const jointload::testing::HeapCounter counter;
    Eigen::VectorXd v(100);
    v.setZero();
    std::vector<int> w(10);
    allocations = counter.count();
    EXPECT_EQ(v.sum() + static_cast<double>(w.size()), 10.0);
  }
  EXPECT_EQ(allocations, 2);
}

}  // namespace
}  // namespace jointload::kane
