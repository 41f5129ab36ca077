// The Outten model compiled from its description (data/models/outten2005_knee.yaml) reproduces
// the hand-wired implementation it replaced: tests/lowerlimb/data/golden/*_loads.csv were written
// by `jointload inverse` before the description existed (commit 28f853a), for a right knee (the
// sample normal subject and TKA 03) and a left one (the sample TKA), 101 frames each.
//
// Tolerance: 1e-12 relative to each column's scale, the larger of its largest |value| and one unit
// of the column (1 N, 1 N m, 1 mm, 1 deg; 1 N expressed in BW for *_bw columns). The floor matters
// only for columns that stay near zero (a ligament carrying 0.01 N at most): there the last bits
// of a length difference L - L0 of nearly equal numbers set the error, not the model.
#include <cmath>
#include <filesystem>
#include <vector>

#include <gtest/gtest.h>

#include "common/table.hpp"
#include "lowerlimb/inverse_run.hpp"

namespace jointload::lowerlimb {
namespace {

void expect_golden(const std::string& subject) {
  const std::filesystem::path root(JOINTLOAD_SOURCE_DIR);
  const LoadedSubject s = load_subject((root / "data/subjects" / (subject + ".yaml")).string());
  const NumericTable loads = run_inverse(s.subject, s.kinematics, {}).result.table();
  const Table golden =
      read_csv((root / "tests/lowerlimb/data/golden" / (subject + "_loads.csv")).string());
  // Columns added since (the compartment split, lowerlimb/compartment_split.hpp) are checked by
  // their own tests; every golden column must still be there, in the same order.
  std::vector<std::size_t> index;
  std::size_t next = 0;
  for (const std::string& name : golden.columns) {
    while (next < loads.columns.size() && loads.columns[next] != name) ++next;
    ASSERT_LT(next, loads.columns.size()) << "column " << name << " missing or out of order";
    index.push_back(next++);
  }
  ASSERT_EQ(loads.columns.size(), golden.columns.size() + 7);  // 5 columns and 2 _bw copies
  ASSERT_EQ(loads.rows.size(), golden.rows());
  double worst = 0.0;
  std::string worst_column;
  for (std::size_t c = 0; c < golden.columns.size(); ++c) {
    const std::string& name = golden.columns[c];
    const bool normalised = name.size() > 3 && (name.compare(name.size() - 3, 3, "_bw") == 0 ||
                                                name.compare(name.size() - 4, 4, "_bwm") == 0);
    double scale = normalised ? 1.0 / s.subject.body_weight_N : 1.0;
    for (std::size_t r = 0; r < golden.rows(); ++r)
      scale = std::max(scale, std::abs(golden.number(r, static_cast<int>(c))));
    for (std::size_t r = 0; r < golden.rows(); ++r) {
      const double error =
          std::abs(loads.rows[r][index[c]] - golden.number(r, static_cast<int>(c))) / scale;
      if (error > worst) worst = error, worst_column = name;
      EXPECT_LE(error, 1e-12) << subject << " " << name << " frame " << r;
    }
  }
  std::cout << subject << ": worst relative difference " << worst << " (" << worst_column << ")\n";
}

TEST(GoldenOutten, SampleNormalMatchesTheHandWiredModel) { expect_golden("sample_normal"); }
TEST(GoldenOutten, SampleTkaLeftKneeMatchesTheHandWiredModel) { expect_golden("sample_tka"); }
TEST(GoldenOutten, CohortTka03MatchesTheHandWiredModel) { expect_golden("cohort_tka_03"); }

}  // namespace
}  // namespace jointload::lowerlimb
