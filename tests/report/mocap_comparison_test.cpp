// Predicted-versus-measured agreement numbers (report/mocap_comparison.hpp) on series whose RMS
// error, peak error and R^2 are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "report/mocap_comparison.hpp"

namespace jointload::report {
namespace {

TEST(MocapComparison, KnownOffsetAndScale) {
  // measured m = 1000 + 500 sin, predicted p = 1.1 m + 50: error = 0.1 m + 50.
  std::vector<double> t, p, m;
  for (int i = 0; i <= 1000; ++i) {
    t.push_back(i * 0.001);
    m.push_back(1000.0 + 500.0 * std::sin(2 * M_PI * t.back()));
    p.push_back(1.1 * m.back() + 50.0);
  }
  const ForceAgreement a = compare_force(t, p, m, 0.0, 1.0, 500.0, "m.csv");
  EXPECT_EQ(a.frames, 1001);
  double sum = 0.0;
  for (int i = 0; i <= 1000; ++i) sum += std::pow(0.1 * m[i] + 50.0, 2);
  EXPECT_NEAR(a.rms_error_bw, std::sqrt(sum / 1001.0) / 500.0, 1e-12);
  EXPECT_NEAR(a.peak_measured_bw, 3.0, 1e-9);
  EXPECT_NEAR(a.peak_error_percent, (1.1 * 1500.0 + 50.0 - 1500.0) / 1500.0 * 100.0, 1e-9);
  EXPECT_NEAR(a.r_squared, 1.0, 1e-12);  // a linear map: perfect correlation
}

TEST(MocapComparison, UncorrelatedShapesAndTheInterval) {
  std::vector<double> t, p, m;
  for (int i = 0; i < 400; ++i) {
    t.push_back(i / 400.0);
    p.push_back(std::sin(2 * M_PI * t.back()));
    m.push_back(std::cos(2 * M_PI * t.back()));
  }
  EXPECT_NEAR(compare_force(t, p, m, 0.0, 1.0, 1.0, "m.csv").r_squared, 0.0, 1e-12);
  // Only the frames inside [0.25, 0.5] count.
  EXPECT_EQ(compare_force(t, p, m, 0.25, 0.5, 1.0, "m.csv").frames, 101);
  EXPECT_THROW(compare_force(t, p, m, 2.0, 3.0, 1.0, "m.csv"), InputError);
}

TEST(MocapComparison, MeasuredInterpolatedAtPredictedTimes) {
  MeasuredForce f;
  f.time_s = {1.0, 2.0, 3.0};
  f.total_N = {10.0, 30.0, 20.0};
  const std::vector<double> at = measured_at(f, {0.5, 1.0, 1.25, 2.5, 3.0, 3.5});
  EXPECT_TRUE(std::isnan(at[0]));
  EXPECT_DOUBLE_EQ(at[1], 10.0);
  EXPECT_DOUBLE_EQ(at[2], 15.0);
  EXPECT_DOUBLE_EQ(at[3], 25.0);
  EXPECT_DOUBLE_EQ(at[4], 20.0);
  EXPECT_TRUE(std::isnan(at[5]));
}

}  // namespace
}  // namespace jointload::report
