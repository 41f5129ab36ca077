// `jointload compare` end to end: RMS per component after resampling to the experiment's times
// (a hand-computed value), the Butterworth option, and one-line errors.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "common/table.hpp"
#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

class CompareCli : public CliTest {
 protected:
  CompareCli() : CliTest("compare ") {}
};

TEST_F(CompareCli, RmsAfterLinearResamplingMatchesAHandValue) {
  // Simulation x = t on 0, 0.5, 1 (interpolated exactly), experiment x = t + e at t = 0.25, 0.75
  // and 2 (outside: left out) with e = 0.1, -0.3: RMS = sqrt((0.01 + 0.09) / 2).
  const auto sim = write("sim.csv", "t_s,x_mm,only_sim\n0,0,1\n0.5,0.5,1\n1,1,1\n");
  const auto exp = write("exp.csv", "t_s,x_mm\n0.25,0.35\n0.75,0.45\n2,9\n");
  const CommandResult r = run("'" + sim.string() + "' '" + exp.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const Table t = parse_csv(r.out, "stdout");
  ASSERT_EQ(t.rows(), 1u);
  EXPECT_EQ(t.text(0, 0), "x_mm");
  EXPECT_EQ(t.number(0, 1), 2.0);
  EXPECT_NEAR(t.number(0, 2), std::sqrt(0.05), 1e-12);
}

TEST_F(CompareCli, ButterworthRemovesHighFrequencyNoiseFromTheExperiment) {
  // 1 kHz samples of a slow sine plus 100 Hz noise; the simulation is the slow sine. Unfiltered
  // RMS = noise amplitude / sqrt(2); a 4 Hz filter removes nearly all of it.
  std::ostringstream s, e;
  s << "t_s,f_N\n";
  e << "t_s,f_N\n";
  for (int i = 0; i <= 2000; ++i) {
    const double t = i * 1e-3, slow = std::sin(2 * M_PI * 0.5 * t);
    s << t << ',' << slow << '\n';
    e << t << ',' << slow + 0.2 * std::sin(2 * M_PI * 100 * t) << '\n';
  }
  const auto sim = write("sim.csv", s.str()), exp = write("exp.csv", e.str());
  const CommandResult raw = run("'" + sim.string() + "' '" + exp.string() + "'");
  const CommandResult filtered =
      run("'" + sim.string() + "' '" + exp.string() + "' --butterworth 4");
  ASSERT_EQ(raw.status, 0) << raw.err;
  ASSERT_EQ(filtered.status, 0) << filtered.err;
  const double rms_raw = parse_csv(raw.out, "raw").number(0, 2);
  const double rms_filtered = parse_csv(filtered.out, "filtered").number(0, 2);
  EXPECT_NEAR(rms_raw, 0.2 / std::sqrt(2.0), 2e-3);
  EXPECT_LT(rms_filtered, 0.01);
}

TEST_F(CompareCli, BadInputIsOneLine) {
  const auto sim = write("sim.csv", "t_s,x_mm\n0,0\n1,1\n");
  const auto back = write("back.csv", "t_s,x_mm\n0,0\n1,1\n0.5,2\n");
  const auto other = write("other.csv", "t_s,y_mm\n0,0\n1,1\n");
  expect_one_line_error("'" + sim.string() + "' '" + back.string() + "'", "does not increase");
  expect_one_line_error("'" + sim.string() + "' '" + other.string() + "'", "share no column");
}

}  // namespace
}  // namespace jointload
