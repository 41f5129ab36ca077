// Two systems checked by hand through the generic route (a description + a motion table, as
// `jointload kane` runs them): a pendulum against its closed form, and a two-body chain in a
// prescribed spatial motion against per-body Newton-Euler solved independently here.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>
#include <Eigen/Dense>

#include "common/error.hpp"
#include "common/output.hpp"
#include "common/table.hpp"
#include "model/compile.hpp"
#include "model/motion_table.hpp"
#include "model/solve.hpp"

namespace jointload::model {
namespace {

namespace fs = std::filesystem;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path path =
      fs::temp_directory_path() / ("jointload_kane_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

RunResult solve(const std::string& description, const std::string& motion_csv) {
  const std::string model_path = write_temp("model.yaml", description);
  const Table table = parse_csv(motion_csv, "motion.csv");
  ElementRegistry registry;
  register_motion_table(registry, table);
  const Model m = compile_model(model_path, registry);
  fs::remove(model_path);
  return run_frames(m, motion_table_times(table), {});
}

std::string row(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) out += (out.empty() ? "" : ",") + format_number(v);
  return out + "\n";
}

// A rod of mass m and length 2a hangs from a pivot at N's origin and turns about N3 with
// theta(t) = 0.3 + 0.8 t + 1.5 t^2 (prescribed, with exact rates in the table).
TEST(KaneSystems, PendulumPivotReactionMatchesTheClosedForm) {
  const double m = 1.7, a = 0.4, g = 9.81;
  const double i_g = m * (2 * a) * (2 * a) / 12.0;
  std::ostringstream yaml;
  yaml << "format: jointload-model-1\nname: pendulum\ngravity_m_s2: [0, -9.81, 0]\n"
       << "bodies:\n  rod: {mass_kg: " << format_number(m) << ", mass_centre_m: [0, -"
       << format_number(a) << ", 0], inertia_kg_m2: [" << format_number(i_g) << ", 1e-6, "
       << format_number(i_g) << "]}\n"
       << "points:\n  pivot: {body: rod, at_m: [0, 0, 0]}\n"
       << "speeds:\n";
  for (int i = 1; i <= 3; ++i)
    yaml << "  - {name: R" << i << ", rotate: [rod], about: N" << i << ", through: pivot}\n"
         << "  - {name: S" << i << ", translate: [rod], along: N" << i << "}\n";
  yaml << "unknowns:\n";
  for (int i = 1; i <= 3; ++i)
    yaml << "  - {name: F" << i << ", force: rod, at: pivot, along: N" << i << "}\n"
         << "  - {name: T" << i << ", torque: rod, about: N" << i << "}\n";
  yaml << "motion: {type: motion_table, orientation: BodyXYZ}\n";
  std::string csv =
      "time_s,rod_x_m,rod_y_m,rod_z_m,rod_angle1_rad,rod_angle2_rad,rod_angle3_rad,"
      "rod_vx_m_s,rod_vy_m_s,rod_vz_m_s,rod_ax_m_s2,rod_ay_m_s2,rod_az_m_s2,rod_wx_rad_s,"
      "rod_wy_rad_s,rod_wz_rad_s,rod_alphax_rad_s2,rod_alphay_rad_s2,rod_alphaz_rad_s2\n";
  std::vector<double> times;
  for (int f = 0; f <= 10; ++f) {
    const double t = 0.1 * f, theta = 0.3 + 0.8 * t + 1.5 * t * t, w = 0.8 + 3 * t;
    times.push_back(t);
    csv += row({t, 0, 0, 0, 0, 0, theta, 0, 0, 0, 0, 0, 0, 0, 0, w, 0, 0, 3.0});
  }
  const RunResult r = solve(yaml.str(), csv);
  ASSERT_EQ(r.frames, times.size());
  for (std::size_t f = 0; f < times.size(); ++f) {
    const double t = times[f], theta = 0.3 + 0.8 * t + 1.5 * t * t, w = 0.8 + 3 * t, alpha = 3.0;
    // G at a (sin theta, -cos theta); a_G = alpha a (cos, sin) - w^2 a (sin, -cos).
    const double ax = alpha * a * std::cos(theta) - w * w * a * std::sin(theta);
    const double ay = alpha * a * std::sin(theta) + w * w * a * std::cos(theta);
    const double t3 = (i_g + m * a * a) * alpha + m * g * a * std::sin(theta);  // about the pivot
    EXPECT_NEAR(r.value(f, 0), m * ax, 1e-11) << t;                             // F1
    EXPECT_NEAR(r.value(f, 2), m * ay + m * g, 1e-11) << t;                     // F2
    EXPECT_NEAR(r.value(f, 4), 0.0, 1e-11) << t;                                // F3
    EXPECT_NEAR(r.value(f, 1), 0.0, 1e-11) << t;                                // T1
    EXPECT_NEAR(r.value(f, 3), 0.0, 1e-11) << t;                                // T2
    EXPECT_NEAR(r.value(f, 5), t3, 1e-11) << t;                                 // T3
  }
  EXPECT_EQ(r.schema.columns[0].name, "F1_N");  // the default outputs: every unknown
  EXPECT_EQ(r.schema.columns[5].name, "T3_Nm");
}

// Two bodies in a prescribed spatial motion: body 1 with origin O1(t) and body-fixed XYZ angles
// q1(t), body 2 hinged at a point of body 1 (its origin stays on body 1's point E) with angles
// q2(t); a known force at a point of body 2. Reference: per-body Newton-Euler, 12 linear
// equations solved here, with w and alpha from central differences of the analytic rotations.
struct Chain {
  double m1 = 2.3, m2 = 1.1;
  Eigen::Matrix3d i1 = Eigen::Vector3d(0.03, 0.01, 0.025).asDiagonal();
  Eigen::Matrix3d i2 =
      (Eigen::Matrix3d() << 0.012, 0.001, 0.0, 0.001, 0.004, 0.0005, 0.0, 0.0005, 0.011).finished();
  Eigen::Vector3d g1{0.02, -0.16, 0.01};  // G1 from O1 (body 1 axes)
  Eigen::Vector3d e1{0.01, -0.31, 0.02};  // the joint E on body 1, from O1
  Eigen::Vector3d g2{-0.01, -0.13, 0.0};  // G2 from O2 = E (body 2 axes)
  Eigen::Vector3d h2{0.0, -0.26, 0.01};   // load point on body 2, from O2
  Eigen::Vector3d load{3.0, -25.0, 4.0};  // N, ground axes
  Eigen::Vector3d gravity{0, -9.81, 0};

  static Eigen::Matrix3d rotation(const Eigen::Vector3d& q) {
    return (Eigen::AngleAxisd(q.x(), Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(q.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(q.z(), Eigen::Vector3d::UnitZ()))
        .toRotationMatrix();
  }
  static Eigen::Vector3d q1(double t) {
    return {0.3 * std::sin(1.3 * t), 0.2 * std::cos(0.7 * t) - 0.2, 0.5 * t + 0.1 * t * t};
  }
  static Eigen::Vector3d q2(double t) {
    return {0.4 * std::sin(2.1 * t) + 0.1, -0.3 * t, 0.2 * std::sin(0.9 * t)};
  }
  static Eigen::Vector3d o1(double t) {
    return {0.05 * std::sin(2 * t), 0.02 * t * t, -0.03 * std::cos(1.5 * t)};
  }
  Eigen::Vector3d o2(double t) const { return o1(t) + rotation(q1(t)) * e1; }
};

// Position-level function -> value, first and second derivative by 5-point central differences.
template <typename F>
std::array<Eigen::Vector3d, 3> differentiate(const F& f, double t) {
  const double h = 1e-3;
  const Eigen::Vector3d a = f(t - 2 * h), b = f(t - h), c = f(t), d = f(t + h), e = f(t + 2 * h);
  return {c, (a - 8 * b + 8 * d - e) / (12 * h),
          (-a + 16 * b - 30 * c + 16 * d - e) / (12 * h * h)};
}

// w and alpha of R(t) (ground axes): skew(w) = R' R^T, alpha from differencing w.
template <typename F>
std::array<Eigen::Vector3d, 2> angular(const F& rot, double t) {
  const auto w_at = [&](double s) {
    const double h = 1e-4;
    const Eigen::Matrix3d rdot =
        (rot(s - 2 * h) - 8 * rot(s - h) + 8 * rot(s + h) - rot(s + 2 * h)) / (12 * h);
    const Eigen::Matrix3d w = rdot * rot(s).transpose();
    return Eigen::Vector3d(w(2, 1), w(0, 2), w(1, 0));
  };
  return {w_at(t), differentiate(w_at, t)[1]};
}

std::string chain_description(const Chain& c) {
  std::ostringstream y;
  const auto v = [](const Eigen::Vector3d& x) {
    return "[" + format_number(x.x()) + ", " + format_number(x.y()) + ", " + format_number(x.z()) +
           "]";
  };
  y << "format: jointload-model-1\nname: chain\ngravity_m_s2: " << v(c.gravity) << "\nbodies:\n"
    << "  one: {mass_kg: " << format_number(c.m1) << ", mass_centre_m: " << v(c.g1)
    << ", inertia_kg_m2: [" << v(c.i1.row(0).transpose()) << ", " << v(c.i1.row(1).transpose())
    << ", " << v(c.i1.row(2).transpose()) << "]}\n"
    << "  two: {mass_kg: " << format_number(c.m2) << ", mass_centre_m: " << v(c.g2)
    << ", inertia_kg_m2: [" << v(c.i2.row(0).transpose()) << ", " << v(c.i2.row(1).transpose())
    << ", " << v(c.i2.row(2).transpose()) << "]}\n"
    << "points:\n  base: {body: one, at_m: [0, 0, 0]}\n  joint: {body: two, at_m: [0, 0, 0]}\n"
    << "  hand: {body: two, at_m: " << v(c.h2) << "}\nspeeds:\n";
  for (int i = 1; i <= 3; ++i)
    y << "  - {name: A" << i << ", rotate: [one, two], about: N" << i << ", through: base}\n"
      << "  - {name: B" << i << ", translate: [one, two], along: N" << i << "}\n"
      << "  - {name: C" << i << ", rotate: [two], about: one." << i << ", through: joint}\n"
      << "  - {name: D" << i << ", translate: [two], along: two." << i << "}\n";
  y << "unknowns:\n";
  for (int i = 1; i <= 3; ++i)
    y << "  - {name: F0_" << i << ", force: one, at: base, along: N" << i << "}\n"
      << "  - {name: T0_" << i << ", torque: one, about: N" << i << "}\n"
      << "  - {name: FJ_" << i << ", force: two, reaction_on: one, at: joint, along: N" << i
      << "}\n"
      << "  - {name: TJ_" << i << ", torque: two, reaction_on: one, about: N" << i << "}\n";
  y << "known_loads:\n  - {name: hand_load, force: two, at: hand, input: hand_load}\n"
    << "motion: {type: motion_table, orientation: BodyXYZ, cutoff_hz: 12}\n";
  return y.str();
}

std::string chain_motion(const Chain& c, const std::vector<double>& times, bool derivatives) {
  std::string csv = "time_s";
  for (const char* b : {"one", "two"}) {
    for (const char* s : {"_x_m", "_y_m", "_z_m", "_angle1_rad", "_angle2_rad", "_angle3_rad"})
      csv += std::string(",") + b + s;
    if (derivatives)
      for (const char* s :
           {"_vx_m_s", "_vy_m_s", "_vz_m_s", "_ax_m_s2", "_ay_m_s2", "_az_m_s2", "_wx_rad_s",
            "_wy_rad_s", "_wz_rad_s", "_alphax_rad_s2", "_alphay_rad_s2", "_alphaz_rad_s2"})
        csv += std::string(",") + b + s;
  }
  csv += ",hand_load_x_N,hand_load_y_N,hand_load_z_N\n";
  for (const double t : times) {
    std::vector<double> r = {t};
    const std::function<Eigen::Vector3d(double)> origins[2] = {Chain::o1,
                                                               [&](double s) { return c.o2(s); }};
    const std::function<Eigen::Matrix3d(double)> rotations[2] = {
        [](double s) { return Chain::rotation(Chain::q1(s)); },
        [](double s) { return Chain::rotation(Chain::q2(s)); }};
    const std::function<Eigen::Vector3d(double)> angles[2] = {Chain::q1, Chain::q2};
    for (int b = 0; b < 2; ++b) {
      const auto o = differentiate(origins[b], t);
      const Eigen::Vector3d q = angles[b](t);
      r.insert(r.end(), {o[0].x(), o[0].y(), o[0].z(), q.x(), q.y(), q.z()});
      if (derivatives) {
        const auto w = angular(rotations[b], t);
        for (const Eigen::Vector3d* v : {&o[1], &o[2], &w[0], &w[1]})
          r.insert(r.end(), {v->x(), v->y(), v->z()});
      }
    }
    r.insert(r.end(), {c.load.x(), c.load.y(), c.load.z()});
    csv += row(r);
  }
  return csv;
}

// Newton-Euler of both bodies at t: x = (F0, T0, FJ, TJ), ground axes.
Eigen::Matrix<double, 12, 1> chain_newton_euler(const Chain& c, double t) {
  const auto r1 = [](double s) { return Chain::rotation(Chain::q1(s)); };
  const auto r2 = [](double s) { return Chain::rotation(Chain::q2(s)); };
  const Eigen::Matrix3d R1 = r1(t), R2 = r2(t);
  const auto G1 = [&](double s) { return Eigen::Vector3d(Chain::o1(s) + r1(s) * c.g1); };
  const auto G2 = [&](double s) { return Eigen::Vector3d(c.o2(s) + r2(s) * c.g2); };
  const auto a1 = differentiate(G1, t), a2 = differentiate(G2, t);
  const auto w1 = angular(r1, t), w2 = angular(r2, t);
  const Eigen::Matrix3d I1 = R1 * c.i1 * R1.transpose(), I2 = R2 * c.i2 * R2.transpose();
  const Eigen::Vector3d base = Chain::o1(t), joint = c.o2(t), hand = c.o2(t) + R2 * c.h2;
  const auto skew = [](const Eigen::Vector3d& v) {
    Eigen::Matrix3d s;
    s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return s;
  };
  Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Zero();
  Eigen::Matrix<double, 12, 1> b;
  const Eigen::Matrix3d I3 = Eigen::Matrix3d::Identity();
  // Body 1: F0 - FJ + m1 g = m1 a1; T0 - TJ + (base - G1) x F0 - (joint - G1) x FJ = I1 al + w x Iw
  A.block<3, 3>(0, 0) = I3;
  A.block<3, 3>(0, 6) = -I3;
  b.segment<3>(0) = c.m1 * a1[2] - c.m1 * c.gravity;
  A.block<3, 3>(3, 0) = skew(base - a1[0]);
  A.block<3, 3>(3, 3) = I3;
  A.block<3, 3>(3, 6) = -skew(joint - a1[0]);
  A.block<3, 3>(3, 9) = -I3;
  b.segment<3>(3) = I1 * w1[1] + w1[0].cross(I1 * w1[0]);
  // Body 2: FJ + load + m2 g = m2 a2; TJ + (joint - G2) x FJ + (hand - G2) x load = I2 al + ...
  A.block<3, 3>(6, 6) = I3;
  b.segment<3>(6) = c.m2 * a2[2] - c.m2 * c.gravity - c.load;
  A.block<3, 3>(9, 6) = skew(joint - a2[0]);
  A.block<3, 3>(9, 9) = I3;
  b.segment<3>(9) = I2 * w2[1] + w2[0].cross(I2 * w2[0]) - (hand - a2[0]).cross(c.load);
  return A.fullPivLu().solve(b);
}

TEST(KaneSystems, TwoBodyChainInSpatialMotionMatchesNewtonEuler) {
  const Chain c;
  std::vector<double> times;
  for (int f = 0; f <= 20; ++f) times.push_back(0.05 * f);
  const RunResult r = solve(chain_description(c), chain_motion(c, times, true));
  // Default output order: F0_1, T0_1, FJ_1, TJ_1, F0_2, ... (the unknowns' order).
  double worst = 0;
  for (std::size_t f = 0; f < times.size(); ++f) {
    const Eigen::Matrix<double, 12, 1> x = chain_newton_euler(c, times[f]);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 4; ++k) {
        const double kane = r.value(f, static_cast<std::size_t>(4 * i + k));
        const double reference = x[3 * k + i];
        worst = std::max(worst, std::abs(kane - reference));
        EXPECT_NEAR(kane, reference, 1e-7 * (1 + std::abs(reference)))
            << r.schema.columns[static_cast<std::size_t>(4 * i + k)].name << " t=" << times[f];
      }
  }
  std::cout << "two-body chain: largest |Kane - Newton-Euler| " << worst << " (N, N m)\n";
}

// The same chain with poses only, densely sampled: the smoothing spline's derivatives give loads
// close to the exact ones away from the ends (its end conditions are free, so the first and last
// frames differ more).
TEST(KaneSystems, PosesAloneAreDifferentiatedBySmoothingSpline) {
  const Chain c;
  std::vector<double> times;
  for (int f = 0; f <= 200; ++f) times.push_back(0.005 * f);  // 200 Hz, 1 s
  const RunResult r = solve(chain_description(c), chain_motion(c, times, false));
  double worst = 0;
  for (std::size_t f = 40; f + 40 < times.size(); ++f) {
    const Eigen::Matrix<double, 12, 1> x = chain_newton_euler(c, times[f]);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 4; ++k)
        worst = std::max(worst,
                         std::abs(r.value(f, static_cast<std::size_t>(4 * i + k)) - x[3 * k + i]));
  }
  EXPECT_LT(worst, 1e-3);  // N or N m, on loads of 30-40 N
  std::cout << "poses only, 200 Hz, cut-off 12 Hz: largest error " << worst << "\n";
}

TEST(KaneSystems, MotionTableErrorsNameFileRowAndColumn) {
  const Chain c;
  const std::string description = chain_description(c);
  std::string csv = chain_motion(c, {0.0, 0.1, 0.2}, true);
  const auto error_of = [&](const std::string& table) {
    try {
      solve(description, table);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A missing column.
  std::string missing = csv;
  missing.replace(missing.find("hand_load_y_N"), 13, "hand_load_q_N");
  EXPECT_NE(error_of(missing).find("hand_load"), std::string::npos) << error_of(missing);
  // Time that does not increase.
  std::string backwards = csv;
  backwards.replace(backwards.find("\n0.2,"), 5, "\n0.05,");
  EXPECT_NE(error_of(backwards).find("motion.csv:4: 'time_s': times must increase strictly"),
            std::string::npos)
      << error_of(backwards);
  // Some derivative columns but not all.
  std::string partial = chain_motion(c, {0.0, 0.1, 0.2}, true);
  partial.replace(partial.find("one_alphaz_rad_s2"), 17, "one_alphaq_rad_s2");
  EXPECT_NE(error_of(partial).find("give all twelve"), std::string::npos) << error_of(partial);
}

TEST(KaneSystems, UndeterminedUnknownsAreNamed) {
  const Chain c;
  std::string description = chain_description(c);
  // Without the speed that turns body two about one.3, the joint torques have one equation too
  // few: the solve names them instead of returning numbers.
  const std::string speed = "  - {name: C3, rotate: [two], about: one.3, through: joint}\n";
  description.erase(description.find(speed), speed.size());
  try {
    solve(description, chain_motion(c, {0.0, 0.1}, true));
    FAIL() << "no error";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("frame 0 (t = 0)"), std::string::npos) << what;
    EXPECT_NE(what.find("rank"), std::string::npos) << what;
    EXPECT_NE(what.find("TJ_"), std::string::npos) << what;
  }
}

// Issue 16, found by fuzz_model_description: what kane::Model refuses (here a torque acting and
// reacting on one body) escaped as std::invalid_argument; it is an InputError at the entry.
TEST(KaneSystems, ALoadReactingOnItsOwnBodyIsRefusedAtItsLine) {
  std::ifstream in(data_dir() / "models" / "two_link_arm.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string description = text.str();
  const std::string entry = "{name: T_elbow1, torque: forearm, reaction_on: upper_arm,";
  ASSERT_NE(description.find(entry), std::string::npos);
  description.replace(description.find(entry), entry.size(),
                      "{name: T_elbow1, torque: forearm, reaction_on: forearm,");
  const std::string path = write_temp("self_reaction.yaml", description);
  std::string message;
  try {
    compile_model(path, ElementRegistry{});
  } catch (const InputError& e) {
    message = e.what();
  }
  fs::remove(path);
  EXPECT_NE(message.find("self_reaction.yaml:51: 'unknowns[9]'"), std::string::npos) << message;
  EXPECT_NE(message.find("acts on and reacts on the same body"), std::string::npos) << message;
}

}  // namespace
}  // namespace jointload::model
