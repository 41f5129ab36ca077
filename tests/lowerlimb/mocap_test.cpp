// The gait-lab pipeline (lowerlimb/mocap_trial.hpp, mocap_run.hpp, data/models/mocap_knee.yaml) on
// a synthetic trial made from KNOWN poses (markers on known rigid clusters,
// tests/kinematics_input/synthetic_leg.hpp) and a KNOWN ground-reaction record: poses and loads
// come back before filtering; body mass and time enter the dynamics as they must; bad input is
// one clear error.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "common/error.hpp"
#include "lowerlimb/mocap_run.hpp"
#include "lowerlimb/mocap_trial.hpp"
#include "lowerlimb/patellar_curves.hpp"
#include "tests/kinematics_input/synthetic_leg.hpp"

namespace jointload::lowerlimb {
namespace {

namespace synthetic = kin::synthetic;
using Eigen::Vector3d;

constexpr int kFrames = 240;
constexpr double kRate = 120.0;

// The known ground reaction on the foot at t: under the foot's marker centroid, on the floor.
struct KnownReaction {
  Vector3d force, cop, free_moment;
};
KnownReaction known_reaction(const synthetic::Leg& leg, double t) {
  const synthetic::ConstructionPoses p = synthetic::construction_poses(leg, t);
  Vector3d centroid = Vector3d::Zero();
  int n = 0;
  for (const synthetic::Marker& m : leg.markers)
    if (m.segment == 3) {
      centroid += p.foot.apply(m.local);
      ++n;
    }
  centroid /= n;
  KnownReaction r;
  r.force = Vector3d(60.0 * std::sin(3.0 * t), 15.0 * std::cos(2.0 * t),
                     650.0 + 80.0 * std::sin(5.0 * t));
  r.cop = Vector3d(centroid.x() + 0.03 * std::sin(4.0 * t), centroid.y(), 0.0);
  r.free_moment = Vector3d(0.0, 0.0, 2.0 * std::sin(t));
  return r;
}

// A trial of the synthetic leg with its markers and, when `plates`, the known reaction as a
// GRF series at 10x the marker rate (the .mot route).
kin::MotionCaptureTrial synthetic_trial(const synthetic::Leg& leg, bool plates) {
  kin::MotionCaptureTrial trial;
  trial.source = "synthetic.c3d";
  trial.markers = synthetic::make_trial(leg, kFrames, kRate);
  trial.vertical_axis = 2;
  kin::GroundReactionSeries s;
  s.name = "FP1";
  s.rate_hz = 10 * kRate;
  const int samples = (kFrames - 1) * 10 + 1;
  for (int k = 0; k < samples; ++k) {
    const KnownReaction r = known_reaction(leg, k / s.rate_hz);
    s.force_N.push_back(plates ? r.force : Vector3d::Zero());
    s.cop_m.push_back(r.cop);
    s.free_moment_Nm.push_back(plates ? r.free_moment : Vector3d::Zero());
    s.loaded.push_back(plates);
  }
  trial.ground_reactions.push_back(s);
  return trial;
}

kin::MocapSubject subject(double mass_kg = 70.0) {
  kin::MocapSubject s = kin::parse_mocap_subject(synthetic::subject_yaml(), "synthetic.yaml");
  s.mass_kg = mass_kg;
  return s;
}

MocapTrialOptions unfiltered(bool require_plate = true) {
  MocapTrialOptions o;
  o.filter = false;
  o.require_plate = require_plate;
  return o;
}

// Five-point derivatives of the TRUE poses at a fine step (truncation ~1e-13): the reference.
OriginMotion exact_motion(const synthetic::Leg& leg, double t, int segment) {
  const double h = 1e-3;
  std::vector<kin::RigidTransform> poses;
  for (int k = -2; k <= 2; ++k) {
    const synthetic::TruePose p = synthetic::true_pose(leg, t + k * h);
    poses.push_back(segment == 1 ? p.femur : p.tibia);
  }
  OriginMotion m;
  EXPECT_TRUE(differentiate_pose(poses, std::vector<bool>(5, true), 2, h, m));
  return m;
}

std::shared_ptr<MocapTrialData> exact_copy(const MocapTrialData& from, const synthetic::Leg& leg,
                                           bool plates) {
  auto exact = std::make_shared<MocapTrialData>(from);
  for (MocapFrame& f : exact->frames) {
    const synthetic::TruePose p = synthetic::true_pose(leg, f.time_s);
    f.femur = exact_motion(leg, f.time_s, 1);
    f.tibia = exact_motion(leg, f.time_s, 2);
    f.foot = p.foot;
    f.pelvis = p.pelvis;
    f.ankle_centre = p.ankle;
    const KnownReaction r = known_reaction(leg, f.time_s);
    f.ground_force_N = plates ? r.force : Vector3d::Zero();
    f.ground_moment_Nm =
        plates ? Vector3d((r.cop - p.ankle).cross(r.force) + r.free_moment) : Vector3d::Zero();
  }
  return exact;
}

double max_abs_difference(const model::RunResult& a, const model::RunResult& b,
                          const std::string& column) {
  const std::vector<double> x = a.column(column), y = b.column(column);
  double d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) d = std::max(d, std::abs(x[i] - y[i]));
  return d;
}

const char* kForceColumns[] = {
    "tf_ap_N",     "tf_axial_N",   "tf_ml_N",        "hip_ap_N",
    "hip_si_N",    "hip_ml_N",     "quadriceps_N",   "patellar_ligament_N",
    "pf_normal_N", "hamstrings_N", "gastrocnemius_N"};
const char* kTorqueColumns[] = {"tf_torque_valgus_Nm", "tf_torque_internal_Nm",
                                "hip_torque_extension_Nm", "knee_extension_moment_Nm"};

TEST(MocapPipeline, KnownPosesAndLoadsComeBackBeforeFiltering) {
  const synthetic::Leg leg;
  const MocapTrialData data =
      prepare_mocap_trial(synthetic_trial(leg, true), subject(), unfiltered());
  ASSERT_EQ(data.frames.size(), static_cast<std::size_t>(kFrames - 4));
  ASSERT_EQ(data.stances.size(), 1u);
  double pose_error = 0.0;
  for (const MocapFrame& f : data.frames) {
    const synthetic::TruePose p = synthetic::true_pose(leg, f.time_s);
    pose_error = std::max({pose_error, (f.femur.pose.translation - p.femur.translation).norm(),
                           (f.tibia.pose.translation - p.tibia.translation).norm(),
                           (f.ankle_centre - p.ankle).norm(),
                           (f.tibia.pose.rotation - p.tibia.rotation).norm(),
                           (f.femur.pose.rotation - p.femur.rotation).norm()});
  }
  EXPECT_LT(pose_error, 1e-9);

  auto measured = std::make_shared<MocapTrialData>(data);
  const auto exact = exact_copy(data, leg, true);
  // Morrison's single group, and the gastrocnemius carrying a share of the ankle moment.
  for (const double share : {0.0, 0.387}) {
    MocapModelOptions options;
    options.gastrocnemius_ankle_share = share;
    const MocapRun got = run_mocap_model(measured, kin::Sex::Male, options);
    const MocapRun want = run_mocap_model(exact, kin::Sex::Male, options);
    ASSERT_EQ(got.result.frames, want.result.frames);
    const double bw = got.body_weight_N;
    for (const char* c : kForceColumns)
      EXPECT_LT(max_abs_difference(got.result, want.result, c) / bw, 1e-6) << c << share;
    for (const char* c : kTorqueColumns)
      EXPECT_LT(max_abs_difference(got.result, want.result, c) / bw, 1e-6) << c << share;
    EXPECT_EQ(max_abs_difference(got.result, want.result, "muscle_group"), 0.0);
  }
  const MocapRun want = run_mocap_model(exact, kin::Sex::Male);
  const double bw = want.body_weight_N;

  // The net knee moment against an independent Newton-Euler balance of the shank about the
  // contact point (true motion, de Leva shank, ground reaction at the centre of pressure).
  const model::Model& m = *want.model;
  const kane::Body& shank = m.kane.body(m.kane.load(m.kane.unknown_load(kane::UnknownId{6})).on);
  const double contact_below = data.segment_model.tibia_length_m / 0.387057 * 0.02;
  const std::vector<double> moment = want.result.column("knee_extension_moment_Nm");
  const std::vector<double> group = want.result.column("muscle_group");
  const std::vector<double> flexion = want.result.column("flexion_deg");
  const std::vector<double> tf_ap = want.result.column("tf_ap_N");
  const std::vector<double> tf_axial = want.result.column("tf_axial_N");
  const std::vector<double> tf_ml = want.result.column("tf_ml_N");
  const std::vector<double> ligament = want.result.column("patellar_ligament_N");
  int extensor_frames = 0;
  const double com = 0.4459 * data.segment_model.tibia_length_m;
  for (std::size_t i = 0; i < want.times.size(); i += 7) {
    const double t = want.times[i];
    const synthetic::TruePose p = synthetic::true_pose(leg, t);
    const OriginMotion o = exact_motion(leg, t, 2);
    const Eigen::Matrix3d& r = o.pose.rotation;
    const Vector3d u = r * Vector3d(0, -com, 0);
    const Vector3d a_g = o.acceleration + o.angular_acceleration.cross(u) +
                         o.angular_velocity.cross(o.angular_velocity.cross(u));
    const KnownReaction g = known_reaction(leg, t);
    const Vector3d weight(0, 0, -9.80665 * shank.mass);
    const Vector3d knee_force = shank.mass * a_g - g.force - weight;  // thigh on shank
    const Vector3d c = p.knee + r * Vector3d(0, -contact_below, 0);
    const Eigen::Matrix3d inertia = r * shank.central_inertia * r.transpose();
    // Sum of moments about the contact point = rate of angular momentum about it.
    const Vector3d h_dot = inertia * o.angular_acceleration +
                           o.angular_velocity.cross(inertia * o.angular_velocity) +
                           (p.knee + u - c).cross(shank.mass * a_g);
    const Vector3d external =
        (g.cop - c).cross(g.force) + g.free_moment + (p.knee + u - c).cross(weight);
    const double expected = (h_dot - external).dot(r.col(2));
    EXPECT_NEAR(moment[i], expected, 1e-9 * bw) << t;
    // Where the extensors carry, the thigh's whole force on the shank is the tibiofemoral force
    // plus the patellar ligament's pull along the van Eijden line (tibia axes, x anterior).
    if (group[i] != 1.0) continue;
    ++extensor_frames;
    const double pl = patellar_ligament_angle(flexion[i] * M_PI / 180.0).value;
    // Femur on tibia from the columns' signs (right leg: z lateral): tf_ap = F_TF1, tf_axial =
    // -F_TF2, tf_ml = F_TF3.
    const Vector3d tf_on_tibia(tf_ap[i], -tf_axial[i], tf_ml[i]);  // right leg: z lateral
    const Vector3d total = tf_on_tibia + ligament[i] * Vector3d(std::sin(pl), std::cos(pl), 0.0);
    EXPECT_LT((r * total - knee_force).norm(), 1e-9 * bw) << t;
  }
  EXPECT_GT(extensor_frames, 0);
}

TEST(MocapPipeline, DoublingTheMassDoublesInertialAndGravitationalLoads) {
  const synthetic::Leg leg;
  const MocapRun light =
      run_mocap_model(std::make_shared<MocapTrialData>(prepare_mocap_trial(
                          synthetic_trial(leg, false), subject(70.0), unfiltered(false))),
                      kin::Sex::Male);
  const MocapRun heavy =
      run_mocap_model(std::make_shared<MocapTrialData>(prepare_mocap_trial(
                          synthetic_trial(leg, false), subject(140.0), unfiltered(false))),
                      kin::Sex::Male);
  ASSERT_EQ(light.result.frames, heavy.result.frames);
  for (const char* c : kForceColumns) {
    const std::vector<double> a = light.result.column(c), b = heavy.result.column(c);
    double scale = 0.0;
    for (const double x : a) scale = std::max(scale, std::abs(x));
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], 2.0 * a[i], 1e-9 * scale) << c;
  }
  // Not trivially zero: the swinging leg's knee carries tens of newtons.
  double peak = 0.0;
  for (const double x : light.result.column("tf_resultant_N")) peak = std::max(peak, x);
  EXPECT_GT(peak, 10.0);
}

TEST(MocapPipeline, SlowerTrialScalesInertialLoadsByTheInverseSquare) {
  const synthetic::Leg leg;
  MocapModelOptions no_gravity;
  no_gravity.gravity_m_s2 = 0.0;
  const auto run_at = [&](double rate) {
    kin::MotionCaptureTrial trial = synthetic_trial(leg, false);
    trial.markers.rate_hz = rate;  // the same poses, on a clock `kRate / rate` times slower
    trial.ground_reactions.front().rate_hz = 10 * rate;
    return run_mocap_model(
        std::make_shared<MocapTrialData>(prepare_mocap_trial(trial, subject(), unfiltered(false))),
        kin::Sex::Male, no_gravity);
  };
  const MocapRun fast = run_at(kRate), slow = run_at(kRate / 2.0);
  ASSERT_EQ(fast.result.frames, slow.result.frames);
  const std::vector<double> tf = fast.result.column("t"), ts = slow.result.column("t");
  EXPECT_NEAR(ts[10], 2.0 * tf[10], 1e-12);
  for (const char* c : kForceColumns) {
    const std::vector<double> a = fast.result.column(c), b = slow.result.column(c);
    double scale = 0.0;
    for (const double x : a) scale = std::max(scale, std::abs(x));
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], a[i] / 4.0, 1e-9 * scale) << c;
  }
}

TEST(MocapPipeline, ASegmentWithoutMarkersIsOneLineNamingIt) {
  const synthetic::Leg leg;
  kin::MotionCaptureTrial trial = synthetic_trial(leg, true);
  for (std::size_t m = 0; m < trial.markers.names.size(); ++m)
    if (trial.markers.names[m].rfind("RShank", 0) == 0)
      for (Vector3d& x : trial.markers.positions[m]) x.setConstant(std::nan(""));
  try {
    prepare_mocap_trial(trial, subject(), unfiltered());
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find("RShank"), std::string::npos) << what;
  }
}

TEST(MocapPipeline, NoPlateUnderTheFootIsAnError) {
  const synthetic::Leg leg;
  kin::MotionCaptureTrial trial = synthetic_trial(leg, true);
  trial.ground_reactions.front().cop_m.assign(trial.ground_reactions.front().cop_m.size(),
                                              Vector3d(50.0, 50.0, 0.0));  // far from the foot
  try {
    prepare_mocap_trial(trial, subject(), unfiltered());
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_NE(what.find("right"), std::string::npos) << what;
  }
}

// The mirror image of the right-leg trial, read as a LEFT leg, gives the same anatomical loads:
// every side-dependent sign (ML forces, valgus and rotation torques, the flexor lines) is right.
TEST(MocapPipeline, MirroredTrialGivesTheSameLoadsOnTheLeft) {
  const synthetic::Leg leg;
  const kin::MotionCaptureTrial right = synthetic_trial(leg, true);
  kin::MotionCaptureTrial left = right;
  for (auto& marker : left.markers.positions)
    for (Vector3d& p : marker) p.y() = -p.y();  // lab y is the subject's left
  for (std::string& n : left.markers.names) {
    if (n == "RAsis" || n == "RPsis")
      n[0] = 'L';
    else if (n == "LAsis" || n == "LPsis")
      n[0] = 'R';
    else if (n[0] == 'R')
      n[0] = 'L';
  }
  kin::GroundReactionSeries& g = left.ground_reactions.front();
  for (std::size_t k = 0; k < g.force_N.size(); ++k) {
    g.force_N[k].y() = -g.force_N[k].y();
    g.cop_m[k].y() = -g.cop_m[k].y();
    // A moment is a pseudovector: under the reflection y -> -y it becomes (-x, y, -z).
    g.free_moment_Nm[k] =
        Vector3d(-g.free_moment_Nm[k].x(), g.free_moment_Nm[k].y(), -g.free_moment_Nm[k].z());
  }
  std::string yaml = synthetic::subject_yaml();
  yaml.replace(yaml.find("side: right"), 11, "side: left");
  yaml.replace(yaml.find("\nright:"), 7, "\nleft:");
  std::string mirrored;
  const std::size_t pelvis_end = yaml.find('\n', yaml.find("pelvis:"));
  for (std::size_t i = 0; i < yaml.size(); ++i) {  // leg marker names R... -> L...
    const bool starts_name = yaml[i] == 'R' && i > 0 && (yaml[i - 1] == ' ' || yaml[i - 1] == '[');
    mirrored += starts_name && i > pelvis_end ? 'L' : yaml[i];
  }
  const kin::MocapSubject left_subject = kin::parse_mocap_subject(mirrored, "left.yaml");
  ASSERT_EQ(left_subject.side, kin::Side::Left);
  for (const double share : {0.0, 0.387}) {
    MocapModelOptions options;
    options.gastrocnemius_ankle_share = share;
    const MocapRun r = run_mocap_model(
        std::make_shared<MocapTrialData>(prepare_mocap_trial(right, subject(), unfiltered())),
        kin::Sex::Male, options);
    const MocapRun l = run_mocap_model(
        std::make_shared<MocapTrialData>(prepare_mocap_trial(left, left_subject, unfiltered())),
        kin::Sex::Male, options);
    ASSERT_EQ(r.result.frames, l.result.frames);
    const double bw = r.body_weight_N;
    for (const model::OutputColumn& c : r.result.schema.columns) {
      const double scale = c.unit == "N" || c.unit == "Nm" ? bw : 1.0;
      EXPECT_LT(max_abs_difference(r.result, l.result, c.name) / scale, 1e-9) << c.name << share;
    }
    double ml = 0.0;  // not vacuous: the side-dependent columns are not zero
    for (const double x : r.result.column("tf_ml_N")) ml = std::max(ml, std::abs(x));
    EXPECT_GT(ml, 1.0);
  }
}

}  // namespace
}  // namespace jointload::lowerlimb
