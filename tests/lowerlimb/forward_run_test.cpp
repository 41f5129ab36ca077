// Forward knee model responses (lowerlimb/forward_run.hpp) against the report's findings
// (Engin & Moeinzadeh 1982, pp. 108-131) and against the integrator's own properties.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "lowerlimb/forward_run.hpp"
#include "numerics/newmark.hpp"

namespace jointload::lowerlimb {
namespace {

ForwardCase bundled() {
  return read_forward_case(std::string(JOINTLOAD_SOURCE_DIR) + "/data/forward/default_case.yaml");
}

ForwardCase with_pulse(PulseShape shape, double amplitude, double duration) {
  ForwardCase c = bundled();
  c.pulse.shape = shape;
  c.pulse.amplitude_N = amplitude;
  c.pulse.duration_s = duration;
  return c;
}

int column(const ForwardRun& run, const std::string& name) {
  const auto& names = run.table.columns;
  const auto at = std::find(names.begin(), names.end(), name);
  EXPECT_NE(at, names.end()) << name;
  return static_cast<int>(at - names.begin());
}

TEST(ForwardRun, TableHasTheDocumentedColumnsAndStartsAtRest) {
  const ForwardRun run = run_forward(bundled());
  ASSERT_TRUE(run.ok()) << run.message;
  const std::vector<std::string> expected = {"t_s",
                                             "flexion_deg",
                                             "x0_m",
                                             "y0_m",
                                             "x0_acc_mps2",
                                             "y0_acc_mps2",
                                             "alpha_acc_radps2",
                                             "xc_m",
                                             "xpc_m",
                                             "contact_N",
                                             "lig_MC_N",
                                             "lig_LC_N",
                                             "lig_AC_N",
                                             "lig_PC_N",
                                             "iterations",
                                             "energy_internal_J",
                                             "work_external_J"};
  EXPECT_EQ(run.table.columns, expected);
  const auto& first = run.table.rows.front();
  EXPECT_EQ(first[0], 0.0);
  EXPECT_NEAR(first[1], 54.794, 1e-3);
  EXPECT_NEAR(first[2], -0.20156, 1e-5);
  EXPECT_EQ(first[column(run, "contact_N")], 0.0);
  EXPECT_EQ(first[column(run, "work_external_J")], 0.0);
  EXPECT_EQ(run.summary.steps + 1, static_cast<int>(run.table.rows.size()));
}

TEST(ForwardRun, InternalEnergyEqualsExternalWorkAtEveryStep) {
  for (PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine}) {
    const ForwardRun run = run_forward(with_pulse(shape, 100.0, 0.10));
    ASSERT_TRUE(run.ok()) << run.message;
    const int internal = column(run, "energy_internal_J"),
              external = column(run, "work_external_J");
    double worst = 0.0;
    for (const auto& row : run.table.rows) {
      if (row[external] <= 0.0) continue;
      worst = std::max(worst, std::abs(row[internal] - row[external]) / row[external]);
    }
    EXPECT_LT(worst, 1e-4) << pulse_shape_name(shape);  // under 0.01 %
    EXPECT_NEAR(run.summary.max_drift_pct, 100.0 * worst, 1e-12);
    EXPECT_GT(run.table.rows.back()[external], 0.5);  // a real amount of work was done
  }
}

TEST(ForwardRun, HalvingTheStepIsSecondOrder) {
  // The sine pulse is continuous (the rectangle's edges are resolved to the grid: first order).
  for (const bool damped : {false, true}) {
    ForwardCase c = with_pulse(PulseShape::DecayingSine, 100.0, 0.05);
    if (damped) c.newton = numerics::generalized_alpha(0.8, c.newton);
    c.stop_rule = StopRule::EndTime;
    c.end_time_s = 0.1;
    const auto end_state = [&](double dt) {
      c.dt_s = dt;
      const ForwardRun run = run_forward(c);
      EXPECT_TRUE(run.ok()) << run.message;
      const auto& last = run.table.rows.back();
      EXPECT_NEAR(last[0], 0.1, 1e-12);
      return Eigen::Vector3d(last[2], last[3], last[1] * M_PI / 180.0);
    };
    const Eigen::Vector3d reference = end_state(1.25e-5);
    double previous = 0.0;
    for (double dt : {8e-4, 4e-4, 2e-4, 1e-4}) {
      const double error = (end_state(dt) - reference).norm();
      if (previous > 0.0) {
        EXPECT_GT(previous / error, 3.4) << "dt = " << dt << " damped " << damped;
        EXPECT_LT(previous / error, 4.6) << "dt = " << dt << " damped " << damped;
      }
      previous = error;
    }
  }
}

TEST(ForwardBehaviour, PulseExtendsTheKneeAndStopsAtTheTurningPoint) {
  const ForwardRun run = run_forward(bundled());
  ASSERT_EQ(run.summary.stop, ForwardStop::TurningPoint);
  const int flexion = column(run, "flexion_deg");
  EXPECT_LT(run.summary.min_flexion_deg, run.summary.start_flexion_deg - 20.0);
  // JNTMDL's rule: the last row is the most extended one, reached after 0.05 s.
  EXPECT_DOUBLE_EQ(run.table.rows.back()[flexion], run.summary.min_flexion_deg);
  EXPECT_GT(run.summary.turning_time_s, 0.05);
  EXPECT_DOUBLE_EQ(run.summary.turning_time_s, run.table.rows.back()[0]);
}

TEST(ForwardBehaviour, LigamentLengtheningSettlesTheLabels) {
  // Report p. 109: as the knee extends, LC, MC and AC lengthen and PC shortens. With the listing's
  // labels (AC = tibia (0.025, 0.208)) this holds; with Table 10's it would not. Within the
  // report's range (up to 6 deg hyperextension, p. 118; PC lengthens again beyond about -15 deg).
  for (PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine})
    for (double amplitude : {60.0, 180.0}) {
      ForwardCase c = with_pulse(shape, amplitude, 0.10);
      c.hyperextension_limit_deg = 6.0;
      c.record_ligament_lengths = true;
      const ForwardRun run = run_forward(c);
      ASSERT_TRUE(run.ok()) << run.message;
      ASSERT_EQ(run.ligament_lengths.rows.size(), run.table.rows.size());
      const auto& start = run.ligament_lengths.rows.front();
      const auto& turn = run.ligament_lengths.rows.back();
      EXPECT_GT(turn[1 + kMC], start[1 + kMC]);
      EXPECT_GT(turn[1 + kLC], start[1 + kLC]);
      EXPECT_GT(turn[1 + kAC], start[1 + kAC]);
      EXPECT_LT(turn[1 + kPC], start[1 + kPC]);
    }
}

TEST(ForwardBehaviour, AnteriorCruciateCarriesTheLargestLoad) {
  for (PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine})
    for (double amplitude : {60.0, 140.0}) {
      const ForwardRun run = run_forward(with_pulse(shape, amplitude, 0.15));
      const auto& peak = run.summary.peak_ligament_N;
      EXPECT_GT(peak[kAC], 2.0 * std::max({peak[kMC], peak[kLC], peak[kPC]}));
      // Contact and ligament forces are of comparable size (report p. 118).
      EXPECT_GT(run.summary.peak_contact_N, 0.5 * peak[kAC]);
      EXPECT_LT(run.summary.peak_contact_N, 2.0 * peak[kAC]);
    }
}

TEST(ForwardBehaviour, LargerOrLongerPulsesExtendFurtherAndTurnSooner) {
  for (PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine}) {
    double previous_flexion = 1e9, previous_time = 1e9;
    for (double amplitude : {60.0, 100.0, 140.0, 180.0}) {
      ForwardCase c = with_pulse(shape, amplitude, 0.10);
      c.hyperextension_limit_deg = std::numeric_limits<double>::quiet_NaN();  // to the turn
      const ForwardRun run = run_forward(c);
      EXPECT_LT(run.summary.min_flexion_deg, previous_flexion) << amplitude;
      EXPECT_LT(run.summary.turning_time_s, previous_time) << amplitude;
      previous_flexion = run.summary.min_flexion_deg;
      previous_time = run.summary.turning_time_s;
    }
    previous_flexion = 1e9;
    for (double duration : {0.05, 0.10, 0.15}) {
      ForwardCase c = with_pulse(shape, 100.0, duration);
      c.hyperextension_limit_deg = std::numeric_limits<double>::quiet_NaN();
      const ForwardRun run = run_forward(c);
      EXPECT_LT(run.summary.min_flexion_deg, previous_flexion) << duration;
      previous_flexion = run.summary.min_flexion_deg;
    }
  }
}

TEST(ForwardBehaviour, TibialContactSlidesThenRolls) {
  // Report p. 118, on its axes (flexion decreasing to the right): the femoral contact point moves
  // steadily; the tibial one first has a positive slope (sliding), and predominantly negative
  // slopes toward the end of the extension (rolling).
  for (PulseShape shape : {PulseShape::Rectangular, PulseShape::DecayingSine})
    for (double amplitude : {20.0, 100.0, 180.0}) {
      const ForwardRun run = run_forward(with_pulse(shape, amplitude, 0.15));
      const int flexion = column(run, "flexion_deg"), xc = column(run, "xc_m"),
                xpc = column(run, "xpc_m");
      const auto& rows = run.table.rows;
      const double f0 = rows.front()[flexion], range = f0 - run.summary.min_flexion_deg;
      const auto at_fraction = [&](double fraction) {
        std::size_t k = 0;
        while (k + 1 < rows.size() && rows[k][flexion] > f0 - fraction * range) ++k;
        return k;
      };
      double early_max = rows.front()[xpc];
      for (std::size_t k = 0; k <= at_fraction(0.03); ++k)
        early_max = std::max(early_max, rows[k][xpc]);
      EXPECT_GT(early_max, rows.front()[xpc] + 1e-4) << pulse_shape_name(shape) << amplitude;
      // Least-squares slope of x'c against flexion over the second half of the extension: on the
      // report's reversed axis a negative slope is a positive d x'c / d flexion.
      double sf = 0, sx = 0, sff = 0, sfx = 0, count = 0;
      for (std::size_t k = at_fraction(0.5); k < rows.size(); ++k) {
        sf += rows[k][flexion];
        sx += rows[k][xpc];
        sff += rows[k][flexion] * rows[k][flexion];
        sfx += rows[k][flexion] * rows[k][xpc];
        ++count;
      }
      const double slope = (count * sfx - sf * sx) / (count * sff - sf * sf);
      EXPECT_GT(slope, 0.0) << pulse_shape_name(shape) << amplitude;
      EXPECT_GT(rows[at_fraction(0.5)][xc], rows.front()[xc]);
      EXPECT_GT(rows.back()[xc], rows[at_fraction(0.5)][xc]);
    }
}

TEST(ForwardContact, BilateralContactDipsBelowZeroAndIsReported) {
  const ForwardRun run = run_forward(bundled());
  EXPECT_LT(run.summary.min_contact_N, 0.0);  // the springs engage late (digest)
  const auto n = run.table.column("contact_N");
  EXPECT_DOUBLE_EQ(run.summary.min_contact_N, *std::min_element(n.begin(), n.end()));
}

TEST(ForwardContact, UnilateralContactThatWouldPullStopsWithTimeAndState) {
  ForwardCase c = bundled();
  c.unilateral_contact = true;
  const ForwardRun run = run_forward(c);
  ASSERT_EQ(run.summary.stop, ForwardStop::ContactWouldPull);
  EXPECT_FALSE(run.ok());
  EXPECT_NE(run.message.find("contact would have to pull"), std::string::npos) << run.message;
  EXPECT_NE(run.message.find("t = "), std::string::npos);
  EXPECT_NE(run.message.find("flexion = "), std::string::npos);
  for (double n : run.table.column("contact_N")) EXPECT_GE(n, 0.0);  // never a pulling row
}

ForwardCase separating(double restitution) {
  ForwardCase c = bundled();
  c.unilateral_contact = c.separation = true;
  c.impact.law = ImpactLaw::Restitution;
  c.impact.restitution = restitution;
  return c;
}

// Every row balances (internal + lost = external work to 0.01 %), the contact never pulls, the
// bodies never overlap, and each impact takes exactly the law's (1 - e^2) m_eff v^2 / 2.
void expect_separation_accounted(const ForwardRun& run, double restitution) {
  const auto t = run.table.column("t_s"), n = run.table.column("contact_N"),
             gap = run.table.column("gap_m"), lost = run.table.column("energy_lost_J"),
             internal = run.table.column("energy_internal_J"),
             work = run.table.column("work_external_J");
  ASSERT_EQ(n.size(), t.size());
  std::size_t impact = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_GE(n[k], 0.0) << t[k];
    EXPECT_GE(gap[k], -1e-12) << t[k];
    EXPECT_TRUE(n[k] == 0.0 || gap[k] == 0.0) << t[k];
    if (work[k] > 0.0) {
      EXPECT_LT(std::abs(internal[k] + lost[k] - work[k]), 1e-4 * work[k]) << t[k];
    }
    if (k == 0) continue;
    EXPECT_GT(t[k], t[k - 1]);
    // Energy leaves only at an impact: between rows, by the impacts that lie between them.
    double taken = 0.0;
    while (impact < run.impacts.size() && run.impacts[impact].t_s < t[k]) {
      taken += run.impacts[impact].energy_lost_J;
      ++impact;
    }
    EXPECT_NEAR(lost[k] - lost[k - 1], taken, 1e-15) << t[k];
  }
  double total = 0.0;
  for (const ImpactRecord& i : run.impacts) {
    const double v = i.approach_speed_m_per_s;
    EXPECT_GT(v, 0.0);
    const double e = v >= 1e-3 ? restitution : 0.0;  // the capture speed
    EXPECT_EQ(i.restitution, e);
    // Tolerances: rounding of G qd (|qd| < 10) and of a difference of kinetic energies (< 1 J).
    EXPECT_NEAR(i.rebound_speed_m_per_s, e * v, 1e-12 * v + 1e-15);
    EXPECT_NEAR(i.energy_lost_J, 0.5 * (1.0 - e * e) * i.effective_mass_kg * v * v,
                1e-9 * i.energy_lost_J + 1e-15);
    EXPECT_GT(i.effective_mass_kg, 0.0);
    EXPECT_LE(i.effective_mass_kg, 3.1479);  // at most the tibia's mass
    total += i.energy_lost_J;
  }
  EXPECT_DOUBLE_EQ(run.summary.energy_lost_J, total);
}

TEST(ForwardSeparation, TibiaLiftsOffFliesAndRecontactsPlastically) {
  // The default pulse: with every spring slack at the start the contact would pull (the bilateral
  // run's N dips below 0); separating, the tibia flies until the springs bring it back.
  const ForwardRun run = run_forward(separating(0.0));
  ASSERT_TRUE(run.ok()) << run.message;
  EXPECT_EQ(run.summary.stop, ForwardStop::TurningPoint);
  EXPECT_GE(run.summary.lift_offs, 1);
  EXPECT_GE(run.summary.impacts, 1);
  EXPECT_GT(run.summary.max_gap_m, 1e-6);
  EXPECT_GT(run.summary.flight_time_s, 0.01);
  EXPECT_GT(run.summary.energy_lost_J, 0.0);
  EXPECT_EQ(run.summary.min_contact_N, 0.0);
  ASSERT_FALSE(run.impacts.empty());
  EXPECT_TRUE(run.impacts.back().captured);  // plastic: the contact closes again...
  const auto t = run.table.column("t_s"), n = run.table.column("contact_N");
  bool loaded_after = false;
  for (std::size_t k = 0; k < t.size(); ++k)
    loaded_after = loaded_after || (t[k] > run.impacts.back().t_s && n[k] > 100.0);
  EXPECT_TRUE(loaded_after);  // ...and carries the load to the turning point
  expect_separation_accounted(run, 0.0);
  // The bilateral run never separates and has no extra columns.
  const ForwardRun bilateral = run_forward(bundled());
  EXPECT_EQ(bilateral.table.columns, forward_columns());
  EXPECT_EQ(bilateral.summary.impacts, 0);
}

TEST(ForwardSeparation, ElasticReboundsLoseTheLawsEnergyAndEndCaptured) {
  const ForwardRun run = run_forward(separating(0.5));
  ASSERT_TRUE(run.ok()) << run.message;
  ASSERT_GE(run.summary.impacts, 2);  // at least one rebound, then capture
  EXPECT_EQ(run.impacts.front().restitution, 0.5);
  EXPECT_TRUE(run.impacts.back().captured);
  expect_separation_accounted(run, 0.5);
  // The rebound costs less than the plastic impact at the same first approach.
  const ForwardRun plastic = run_forward(separating(0.0));
  ASSERT_FALSE(plastic.impacts.empty());
  EXPECT_NEAR(run.impacts.front().approach_speed_m_per_s,
              plastic.impacts.front().approach_speed_m_per_s, 1e-12);
  EXPECT_NEAR(run.impacts.front().energy_lost_J, 0.75 * plastic.impacts.front().energy_lost_J,
              1e-12 * plastic.impacts.front().energy_lost_J);
}

TEST(ForwardSeparation, HuntCrossleyRestitutionFollowsTheImpactSpeed) {
  ForwardCase c = separating(0.0);
  c.impact.law = ImpactLaw::HuntCrossley;
  c.impact.hunt_crossley_alpha_s_per_m = 0.4;  // e = 1 - alpha v for small alpha v
  const ForwardRun run = run_forward(c);
  ASSERT_TRUE(run.ok()) << run.message;
  ASSERT_FALSE(run.impacts.empty());
  const ImpactRecord& first = run.impacts.front();
  ASSERT_GT(first.approach_speed_m_per_s, 1e-3);
  EXPECT_NEAR(first.restitution, 1.0 - 0.4 * first.approach_speed_m_per_s,
              0.1 * 0.4 * first.approach_speed_m_per_s);
  EXPECT_NEAR(first.rebound_speed_m_per_s, first.restitution * first.approach_speed_m_per_s, 1e-12);
  EXPECT_TRUE(run.impacts.back().captured);
}

TEST(ForwardSeparation, GeneralizedAlphaDampsTheContactForceOscillationAfterRecontact) {
  // After the re-contact the trapezoidal rule's contact force carries a period-two-steps
  // oscillation that grows with the load (about 1 % of N at the turning point); generalized-alpha
  // (rho_inf = 0.8) damps it and leaves the motion alone.
  const auto run_with = [](const numerics::NewmarkOptions* damped) {
    ForwardCase c = separating(0.0);
    if (damped) c.newton = *damped;
    const ForwardRun run = run_forward(c);
    EXPECT_EQ(run.summary.stop, ForwardStop::TurningPoint) << run.message;
    return run;
  };
  // Third difference of N over the last 50 rows, relative to N (smooth part ~ dt^3).
  const auto oscillation = [](const ForwardRun& run) {
    const auto n = run.table.column("contact_N");
    double worst = 0.0;
    for (std::size_t k = n.size() - 50; k < n.size(); ++k)
      worst = std::max(worst, std::abs(n[k] - 3.0 * n[k - 1] + 3.0 * n[k - 2] - n[k - 3]) / n[k]);
    return worst;
  };
  const ForwardRun trapezoidal = run_with(nullptr);
  const numerics::NewmarkOptions options = numerics::generalized_alpha(0.8, bundled().newton);
  const ForwardRun damped = run_with(&options);
  EXPECT_GT(oscillation(trapezoidal), 1e-2);
  EXPECT_LT(oscillation(damped), 1e-5);
  EXPECT_NEAR(damped.summary.turning_time_s, trapezoidal.summary.turning_time_s, 2e-4);
  EXPECT_NEAR(damped.summary.min_flexion_deg, trapezoidal.summary.min_flexion_deg, 1e-3);
  // Numerical damping takes little energy at the motion's frequencies.
  const auto internal = damped.table.column("energy_internal_J"),
             lost = damped.table.column("energy_lost_J"),
             work = damped.table.column("work_external_J");
  EXPECT_LT(std::abs(internal.back() + lost.back() - work.back()), 1e-5 * work.back());
}

TEST(ForwardSeparation, TheWholeSweepRunsWithSeparationAndRebounds) {
  // Every pulse of the report separates and re-contacts without a solver failure or chatter,
  // plastic and with rebounds (coarse dt: the events' bookkeeping is under test).
  ForwardCase bilateral_case = bundled();
  bilateral_case.dt_s = 4e-4;
  const ForwardSweep bilateral = run_sweep(bilateral_case, 2, nullptr);
  for (double restitution : {0.0, 0.5}) {
    ForwardCase c = separating(restitution);
    c.dt_s = 4e-4;
    const ForwardSweep sweep = run_sweep(c, 2, nullptr);
    for (std::size_t i = 0; i < sweep.entries.size(); ++i) {
      const SweepEntry& e = sweep.entries[i];
      EXPECT_TRUE(e.summary.stop == ForwardStop::TurningPoint ||
                  e.summary.stop == ForwardStop::Hyperextension)
          << pulse_shape_name(e.shape) << " " << e.amplitude_N << " N " << e.duration_s
          << " s: " << e.message;
      EXPECT_GE(e.summary.min_contact_N, 0.0);
      // It separates where the bilateral contact would pull.
      EXPECT_EQ(e.summary.lift_offs > 0, bilateral.entries[i].summary.min_contact_N < 0.0) << i;
      // The balance is as good as the bilateral run's at this dt (the integrator's O(dt^2)
      // error, 16 times the report's dt's): separating adds no error of its own.
      EXPECT_LT(e.summary.max_drift_pct, 1.01 * bilateral.entries[i].summary.max_drift_pct + 1e-4)
          << i;
    }
  }
}

TEST(ForwardSolver, NonConvergenceStopsWithTimeAndStateAndNoUnconvergedRow) {
  ForwardCase c = bundled();
  c.newton.max_iterations = 1;
  c.newton.max_halvings = 0;
  c.newton.increment_tolerance = 1e-14;
  c.pulse.amplitude_N = 180.0;
  const ForwardRun run = run_forward(c);
  ASSERT_EQ(run.summary.stop, ForwardStop::SolverFailure) << run.message;
  EXPECT_NE(run.message.find("iteration limit"), std::string::npos) << run.message;
  EXPECT_NE(run.message.find("last converged state: t = "), std::string::npos) << run.message;
  EXPECT_EQ(static_cast<int>(run.table.rows.size()), run.summary.steps + 1);
}

// The report's legible turning times of the decaying-sine pulses (Figs 49, 50, 52): 0.10 s
// pulses of 60/100/180 N and 0.15 s pulses of 60/140/180 N.
struct PublishedTurn {
  double duration_s, amplitude_N, turning_time_s;
};
constexpr std::array<PublishedTurn, 6> kPublishedTurns = {{{0.10, 60.0, 0.433},
                                                           {0.10, 100.0, 0.361},
                                                           {0.10, 180.0, 0.278},
                                                           {0.15, 60.0, 0.379},
                                                           {0.15, 140.0, 0.271},
                                                           {0.15, 180.0, 0.240}}};

// Largest relative miss of the six (and each one's message on failure).
double worst_turning_miss(CruciateStiffness assignment) {
  double worst = 0.0;
  for (const PublishedTurn& p : kPublishedTurns) {
    ForwardCase c = with_pulse(PulseShape::DecayingSine, p.amplitude_N, p.duration_s);
    c.model.ligaments[kAC].stiffness_N_per_m2 = cruciate_stiffness(assignment, kAC);
    c.model.ligaments[kPC].stiffness_N_per_m2 = cruciate_stiffness(assignment, kPC);
    const ForwardRun run = run_forward(c);
    EXPECT_EQ(run.summary.stop, ForwardStop::TurningPoint) << run.message;
    worst = std::max(worst, std::abs(run.summary.turning_time_s / p.turning_time_s - 1.0));
  }
  return worst;
}

TEST(ForwardSweepAgainstTheReport, SineTurningTimesWithinTwoPercent) {
  // The default (Table 8's stiffness by Table 10's labels) reproduces all six within 2 % (about
  // 0.9 % at worst); the listing's labelling misses the 60 N / 0.10 s one by 11 %.
  EXPECT_LT(worst_turning_miss(CruciateStiffness::Table10Labels), 0.02);
  EXPECT_GT(worst_turning_miss(CruciateStiffness::ListingLabels), 0.10);
}

TEST(ForwardSweepAgainstTheReport, DefaultCaseUsesTheReproducingAssignment) {
  const ForwardCase c = bundled();
  for (Ligament j : {kAC, kPC})
    EXPECT_EQ(c.model.ligaments[j].stiffness_N_per_m2,
              cruciate_stiffness(CruciateStiffness::Table10Labels, j));
}

TEST(ForwardStopRules, HyperextensionLimitReproducesTheReportsEndTimes) {
  // Fig. 52(a), rectangular pulses of 0.15 s: the motion ends at 0.144, 0.121 and 0.106 s for
  // 100, 140 and 180 N (the report let the knee hyperextend up to 6 deg, p. 118).
  const std::array<std::pair<double, double>, 3> published = {
      {{100.0, 0.144}, {140.0, 0.121}, {180.0, 0.106}}};
  // Exact to the printed digits: the time the flexion crosses -6 deg (linear between the last two
  // steps) rounds to the published value, under either cruciate stiffness assignment (they do
  // not discriminate, digest).
  for (CruciateStiffness assignment :
       {CruciateStiffness::Table10Labels, CruciateStiffness::ListingLabels})
    for (const auto& [amplitude, end] : published) {
      ForwardCase c = with_pulse(PulseShape::Rectangular, amplitude, 0.15);
      for (Ligament j : {kAC, kPC})
        c.model.ligaments[j].stiffness_N_per_m2 = cruciate_stiffness(assignment, j);
      const ForwardRun run = run_forward(c);
      ASSERT_EQ(run.summary.stop, ForwardStop::Hyperextension);
      const auto& rows = run.table.rows;
      ASSERT_GE(rows.size(), 2u);
      const auto& before = rows[rows.size() - 2];
      const auto& last = rows.back();
      ASSERT_GE(before[1], -6.0);
      ASSERT_LT(last[1], -6.0);
      const double crossing =
          before[0] + (before[1] + 6.0) / (before[1] - last[1]) * (last[0] - before[0]);
      EXPECT_NEAR(crossing, end, 0.0005) << amplitude;
      EXPECT_EQ(std::round(crossing * 1000.0) / 1000.0, end) << amplitude;
    }
}

TEST(ForwardStopRules, EndTimeAndHyperextensionLimit) {
  ForwardCase c = bundled();
  c.stop_rule = StopRule::EndTime;
  c.end_time_s = 0.02;
  const ForwardRun short_run = run_forward(c);
  EXPECT_EQ(short_run.summary.stop, ForwardStop::EndTime);
  EXPECT_NEAR(short_run.table.rows.back()[0], 0.02, 1e-12);
  c = with_pulse(PulseShape::Rectangular, 180.0, 0.15);
  c.hyperextension_limit_deg = 6.0;
  const ForwardRun limited = run_forward(c);
  EXPECT_EQ(limited.summary.stop, ForwardStop::Hyperextension);
  EXPECT_LT(limited.summary.min_flexion_deg, -6.0);
  EXPECT_GT(limited.summary.min_flexion_deg, -6.5);
}

TEST(ForwardSweep, RunsTheReportsThirtyCases) {
  ForwardCase c = bundled();
  c.dt_s = 4e-4;  // coarse: the sweep's bookkeeping is under test here
  int calls = 0;
  const ForwardSweep sweep = run_sweep(c, 2, [&](const SweepEntry&, int done, int total) {
    ++calls;
    EXPECT_LE(done, total);
  });
  EXPECT_EQ(calls, 30);
  ASSERT_EQ(sweep.entries.size(), 30u);
  ASSERT_EQ(sweep.table.rows.size(), 30u);
  for (const auto& e : sweep.entries)
    EXPECT_TRUE(e.summary.stop == ForwardStop::TurningPoint ||
                e.summary.stop == ForwardStop::Hyperextension);
  // Serial and threaded sweeps agree exactly (runs share nothing).
  const ForwardSweep serial = run_sweep(c, 1, nullptr);
  ASSERT_EQ(serial.table.rows.size(), sweep.table.rows.size());
  for (std::size_t i = 0; i < serial.table.rows.size(); ++i)
    for (std::size_t k = 0; k < serial.table.rows[i].size(); ++k) {
      const double a = serial.table.rows[i][k], b = sweep.table.rows[i][k];
      EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << i << ", " << k;
    }
}

}  // namespace
}  // namespace jointload::lowerlimb
