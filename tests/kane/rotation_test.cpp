// Rotation sequences: matrices against Eigen's AngleAxis, space-fixed vs body-fixed, angular
// velocity and acceleration against forward-mode derivatives (ceres::Jet, exact) and central
// finite differences.
#include "kane/rotation.hpp"

#include <cmath>
#include <random>
#include <set>
#include <string>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace jointload::kane {
namespace {

using Jet1 = ceres::Jet<double, 1>;

struct AngleSample {
  Eigen::Vector3d angles, rates, accelerations;
};

AngleSample random_sample(std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::uniform_real_distribution<double> rate(-5.0, 5.0);
  AngleSample s;
  for (int i = 0; i < 3; ++i) {
    s.angles(i) = angle(rng);
    s.rates(i) = rate(rng);
    s.accelerations(i) = rate(rng);
  }
  return s;
}

// Angles along q(t) = q + qd t + qdd t^2 / 2, evaluated at time t.
Eigen::Vector3d angles_at(const AngleSample& s, double t) {
  return s.angles + s.rates * t + 0.5 * s.accelerations * t * t;
}

TEST(Rotation, SequencesHaveDistinctNamesAndReverseInvolutively) {
  std::set<std::string> names;
  for (RotationSequence seq : kAllRotationSequences) {
    names.insert(to_string(seq));
    const RotationSequence reversed = equivalent_reversed(seq);
    EXPECT_NE(is_body_fixed(seq), is_body_fixed(reversed)) << to_string(seq);
    EXPECT_EQ(equivalent_reversed(reversed), seq) << to_string(seq);
  }
  EXPECT_EQ(names.size(), 24u);
}

TEST(Rotation, MatchesEigenAngleAxisProducts) {
  std::mt19937 rng(11);
  for (RotationSequence seq : kAllRotationSequences) {
    const AngleSample s = random_sample(rng);
    const std::array<int, 3> axes = sequence_axes(seq);
    const Eigen::AngleAxisd r1(s.angles(0), Eigen::Vector3d::Unit(axes[0]));
    const Eigen::AngleAxisd r2(s.angles(1), Eigen::Vector3d::Unit(axes[1]));
    const Eigen::AngleAxisd r3(s.angles(2), Eigen::Vector3d::Unit(axes[2]));
    // Body-fixed: later rotations about the rotated axes (right-multiplied); space-fixed: about
    // the fixed axes (left-multiplied).
    const Eigen::Matrix3d expected =
        is_body_fixed(seq) ? Eigen::Matrix3d(r1 * r2 * r3) : Eigen::Matrix3d(r3 * r2 * r1);
    const Eigen::Matrix3d r = rotation_matrix(seq, s.angles);
    EXPECT_LT((r - expected).cwiseAbs().maxCoeff(), 1e-14) << to_string(seq);
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
  }
}

TEST(Rotation, SpaceFixedEqualsBodyFixedReversed) {
  std::mt19937 rng(12);
  for (RotationSequence seq : kAllRotationSequences) {
    const AngleSample s = random_sample(rng);
    const RotationSequence other = equivalent_reversed(seq);
    const Eigen::Vector3d reversed(s.angles(2), s.angles(1), s.angles(0));
    const Eigen::Vector3d reversed_rates(s.rates(2), s.rates(1), s.rates(0));
    const Eigen::Vector3d reversed_acc(s.accelerations(2), s.accelerations(1), s.accelerations(0));
    EXPECT_LT(
        (rotation_matrix(seq, s.angles) - rotation_matrix(other, reversed)).cwiseAbs().maxCoeff(),
        1e-14)
        << to_string(seq);
    EXPECT_LT((angular_velocity(seq, s.angles, s.rates) -
               angular_velocity(other, reversed, reversed_rates))
                  .norm(),
              1e-13)
        << to_string(seq);
    EXPECT_LT((angular_acceleration(seq, s.angles, s.rates, s.accelerations) -
               angular_acceleration(other, reversed, reversed_rates, reversed_acc))
                  .norm(),
              1e-12)
        << to_string(seq);
  }
}

// R and Rdot at time t, Rdot exact by forward-mode differentiation along q(t).
void dcm_and_derivative(RotationSequence seq, const AngleSample& s, double t, Eigen::Matrix3d& r,
                        Eigen::Matrix3d& r_dot) {
  Vec3<Jet1> angles;
  for (int i = 0; i < 3; ++i) {
    angles(i) = Jet1(angles_at(s, t)(i));
    angles(i).v(0) = s.rates(i) + s.accelerations(i) * t;
  }
  const Mat3<Jet1> r_jet = rotation_matrix(seq, angles);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r(i, j) = r_jet(i, j).a;
      r_dot(i, j) = r_jet(i, j).v(0);
    }
  }
}

TEST(Rotation, AngularVelocityAndAccelerationMatchExactDerivatives) {
  std::mt19937 rng(13);
  for (RotationSequence seq : kAllRotationSequences) {
    const AngleSample s = random_sample(rng);
    Eigen::Matrix3d r, r_dot;
    dcm_and_derivative(seq, s, 0.0, r, r_dot);
    const Eigen::Vector3d w = angular_velocity(seq, s.angles, s.rates);
    // Rdot R^T is skew-symmetric (eq. 2.2.3) and equals skew(w).
    const Eigen::Matrix3d w_tilde = r_dot * r.transpose();
    EXPECT_LT((w_tilde + w_tilde.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((skew(w) - w_tilde).cwiseAbs().maxCoeff(), 1e-12) << to_string(seq);
    EXPECT_LT((angular_velocity_from_dcm(r, r_dot) - w).norm(), 1e-12) << to_string(seq);

    // alpha = dw/dt exactly: differentiate w(q(t), qdot(t)) with Jets.
    Vec3<Jet1> angles, rates;
    for (int i = 0; i < 3; ++i) {
      angles(i) = Jet1(s.angles(i));
      angles(i).v(0) = s.rates(i);
      rates(i) = Jet1(s.rates(i));
      rates(i).v(0) = s.accelerations(i);
    }
    const Vec3<Jet1> w_jet = angular_velocity(seq, angles, rates);
    const Eigen::Vector3d alpha = angular_acceleration(seq, s.angles, s.rates, s.accelerations);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(w_jet(i).a, w(i), 1e-13);
      EXPECT_NEAR(w_jet(i).v(0), alpha(i), 1e-12 * (1 + alpha.norm())) << to_string(seq);
    }
    // The acceleration also works on Jets (its derivative is the angular jerk).
    const Vec3<Jet1> alpha_jet = angular_acceleration(seq, angles, rates, Vec3<Jet1>(rates));
    EXPECT_TRUE(std::isfinite(alpha_jet(0).v(0)));
  }
}

TEST(Rotation, AngularAccelerationFromDcmMatchesSequence) {
  std::mt19937 rng(15);
  const double h = 1e-5;
  for (RotationSequence seq : kAllRotationSequences) {
    const AngleSample s = random_sample(rng);
    Eigen::Matrix3d r, r_dot, r_plus, r_dot_plus, r_minus, r_dot_minus;
    dcm_and_derivative(seq, s, 0.0, r, r_dot);
    dcm_and_derivative(seq, s, h, r_plus, r_dot_plus);
    dcm_and_derivative(seq, s, -h, r_minus, r_dot_minus);
    const Eigen::Matrix3d r_ddot = (r_dot_plus - r_dot_minus) / (2 * h);
    const Eigen::Vector3d alpha = angular_acceleration(seq, s.angles, s.rates, s.accelerations);
    EXPECT_LT((angular_acceleration_from_dcm(r, r_dot, r_ddot) - alpha).norm(),
              1e-7 * (1 + alpha.norm()))
        << to_string(seq);
  }
}

TEST(Rotation, AngularVelocityAndAccelerationMatchFiniteDifferences) {
  std::mt19937 rng(14);
  const double h = 1e-5;
  for (RotationSequence seq : kAllRotationSequences) {
    const AngleSample s = random_sample(rng);
    const Eigen::Matrix3d r_plus = rotation_matrix(seq, angles_at(s, h));
    const Eigen::Matrix3d r_minus = rotation_matrix(seq, angles_at(s, -h));
    const Eigen::Matrix3d r = rotation_matrix(seq, s.angles);
    const Eigen::Matrix3d r_dot = (r_plus - r_minus) / (2 * h);
    const Eigen::Vector3d w = angular_velocity(seq, s.angles, s.rates);
    EXPECT_LT((angular_velocity_from_dcm(r, r_dot) - w).norm(), 1e-8 * (1 + w.norm()))
        << to_string(seq);

    auto w_at = [&](double t) {
      return angular_velocity(seq, angles_at(s, t), Eigen::Vector3d(s.rates + s.accelerations * t));
    };
    const Eigen::Vector3d alpha_fd = (w_at(h) - w_at(-h)) / (2 * h);
    const Eigen::Vector3d alpha = angular_acceleration(seq, s.angles, s.rates, s.accelerations);
    EXPECT_LT((alpha - alpha_fd).norm(), 1e-7 * (1 + alpha.norm())) << to_string(seq);
  }
}

// rotation_motion (one evaluation of each simple rotation) agrees with the separate functions.
TEST(Rotation, RotationMotionAgreesWithMatrixAndRates) {
  std::mt19937 rng(5);
  for (RotationSequence seq : kAllRotationSequences) {
    const AngleSample s = random_sample(rng);
    const RotationMotion<double> m = rotation_motion(seq, s.angles, s.rates, s.accelerations);
    Eigen::Vector3d alpha;
    const Eigen::Vector3d w =
        angular_velocity_and_acceleration(seq, s.angles, s.rates, s.accelerations, alpha);
    EXPECT_LT((m.rotation - rotation_matrix(seq, s.angles)).norm(), 1e-15) << to_string(seq);
    EXPECT_EQ(m.angular_velocity, w) << to_string(seq);
    EXPECT_EQ(m.angular_acceleration, alpha) << to_string(seq);
  }
}

TEST(Rotation, SkewAndVeeAreInverse) {
  const Eigen::Vector3d v(0.3, -1.2, 2.5);
  const Eigen::Vector3d u(-0.7, 0.4, 1.1);
  EXPECT_LT((skew(v) * u - v.cross(u)).norm(), 1e-15);
  EXPECT_LT((vee(skew(v)) - v).norm(), 1e-15);
}

}  // namespace
}  // namespace jointload::kane
