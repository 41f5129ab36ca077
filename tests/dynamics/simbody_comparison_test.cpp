// dynamics::ForwardModel against an independent engine, Simbody (Debian libsimbody-dev, a
// test-only dependency): accelerations at a state, and trajectories. Simbody integrates with
// Runge-Kutta-Merson at accuracy 1e-12; our Newmark runs at dt and dt/2 and, the trapezoidal
// rule's global error being an expansion in even powers of dt, their Richardson extrapolation
// (4 q_{dt/2} - q_dt)/3 is fourth order: that is what is compared at 1e-8. The raw Newmark error
// is printed too.
#include <gtest/gtest.h>

#include <cstdio>

#include "integrate.hpp"
#include "test_models.hpp"

#ifdef JOINTLOAD_HAVE_SIMBODY
#include <Simbody.h>
#endif

namespace jointload::dynamics {
namespace {

using Eigen::VectorXd;

#ifdef JOINTLOAD_HAVE_SIMBODY
SimTK::Body::Rigid simbody_body(const testing::LinkData& d) {
  const Matrix3& i = d.inertia;
  return SimTK::Body::Rigid(
      SimTK::MassProperties(d.mass, SimTK::Vec3(0),
                            SimTK::Inertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2))));
}
SimTK::Vec3 to_simtk(const Vector3& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

void simbody_integrate(const SimTK::MultibodySystem& system, SimTK::State& state, double t_end) {
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-12);
  integrator.setConstraintTolerance(1e-13);
  integrator.setAllowInterpolation(false);
  integrator.initialize(state);
  while (integrator.getTime() < t_end) integrator.stepTo(t_end);
  state = integrator.getState();
}

struct PendulumSimbody {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::UniformGravity gravity{forces, matter, SimTK::Vec3(0, -9.81, 0)};
  SimTK::MobilizedBody::Gimbal first, second;
  SimTK::State state;
  PendulumSimbody(const VectorXd& q, const VectorXd& qd) {
    const testing::LinkData a = testing::link1(), b = testing::link2();
    first = SimTK::MobilizedBody::Gimbal(matter.Ground(), SimTK::Transform(), simbody_body(a),
                                         SimTK::Transform(SimTK::Vec3(0, a.upper, 0)));
    second =
        SimTK::MobilizedBody::Gimbal(first, SimTK::Transform(SimTK::Vec3(0, -a.lower, 0)),
                                     simbody_body(b), SimTK::Transform(SimTK::Vec3(0, b.upper, 0)));
    state = system.realizeTopology();
    for (int i = 0; i < 3; ++i) {
      first.setOneQ(state, i, q[i]);
      second.setOneQ(state, i, q[3 + i]);
      first.setOneU(state, i, qd[i]);  // Gimbal: u = qdot
      second.setOneU(state, i, qd[3 + i]);
    }
  }
  VectorXd q() const {
    VectorXd out(6);
    for (int i = 0; i < 3; ++i) {
      out[i] = first.getOneQ(state, i);
      out[3 + i] = second.getOneQ(state, i);
    }
    return out;
  }
};
#endif

TEST(SimbodyComparison, DoublePendulumAccelerations) {
#ifndef JOINTLOAD_HAVE_SIMBODY
  GTEST_SKIP() << "Simbody (libsimbody-dev) not found at configure time";
#else
  const ForwardModel model = testing::double_pendulum();
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = testing::pendulum_q0() * (1.0 - 0.4 * trial);
    const VectorXd qd = testing::pendulum_qd0() * (1.0 + trial);
    PendulumSimbody sim(q, qd);
    sim.system.realize(sim.state, SimTK::Stage::Acceleration);
    VectorXd qdd_simbody(6), qdd, lambda;
    for (int i = 0; i < 6; ++i) qdd_simbody[i] = sim.state.getQDotDot()[i];
    accelerations(model, q, qd, 0.0, qdd, lambda);
    std::printf("state %d: |qdd - qdd_simbody| = %.3e of %.3e\n", trial, (qdd - qdd_simbody).norm(),
                qdd_simbody.norm());
    EXPECT_LT((qdd - qdd_simbody).norm(), 1e-11 * qdd_simbody.norm());
  }
#endif
}

TEST(SimbodyComparison, DoublePendulumTrajectory) {
#ifndef JOINTLOAD_HAVE_SIMBODY
  GTEST_SKIP() << "Simbody (libsimbody-dev) not found at configure time";
#else
  const ForwardModel model = testing::double_pendulum();
  const VectorXd q0 = testing::pendulum_q0(), qd0 = testing::pendulum_qd0();
  const double t_end = 1.0, dt = 5e-4;
  PendulumSimbody sim(q0, qd0);
  simbody_integrate(sim.system, sim.state, t_end);
  const VectorXd reference = sim.q();
  const auto coarse = testing::integrate<6, 0>(model, q0, qd0, dt, 2000);
  const auto fine = testing::integrate<6, 0>(model, q0, qd0, dt / 2, 4000);
  const VectorXd extrapolated = (4.0 * fine.q - coarse.q) / 3.0;
  std::printf("pendulum at %.1f s: Newmark dt %.1e |dq| %.3e, dt %.1e |dq| %.3e, Richardson %.3e\n",
              t_end, dt, (coarse.q - reference).cwiseAbs().maxCoeff(), dt / 2,
              (fine.q - reference).cwiseAbs().maxCoeff(),
              (extrapolated - reference).cwiseAbs().maxCoeff());
  EXPECT_LT((extrapolated - reference).cwiseAbs().maxCoeff(), 1e-8);
#endif
}

TEST(SimbodyComparison, HingePairTrajectory) {
#ifndef JOINTLOAD_HAVE_SIMBODY
  GTEST_SKIP() << "Simbody (libsimbody-dev) not found at configure time";
#else
  const ForwardModel model = testing::hinge_pair();
  VectorXd q0(2), qd0(2);
  q0 << 1.0, -0.6;
  qd0 << -0.5, 2.0;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, -9.81, 0));
  const testing::LinkData a = testing::link1(), b = testing::link2();
  // Pin turns about the z of its frames; F and M turned by +90 deg about y put it on link1's x.
  const SimTK::Rotation z_to_x(SimTK::Pi / 2, SimTK::YAxis);
  SimTK::MobilizedBody::Pin first(matter.Ground(), SimTK::Transform(), simbody_body(a),
                                  SimTK::Transform(SimTK::Vec3(0, a.upper, 0)));
  SimTK::MobilizedBody::Pin second(first, SimTK::Transform(z_to_x, SimTK::Vec3(0, -a.lower, 0)),
                                   simbody_body(b),
                                   SimTK::Transform(z_to_x, SimTK::Vec3(0, b.upper, 0)));
  SimTK::State state = system.realizeTopology();
  first.setOneQ(state, 0, q0[0]);
  second.setOneQ(state, 0, q0[1]);
  first.setOneU(state, 0, qd0[0]);
  second.setOneU(state, 0, qd0[1]);
  system.realize(state, SimTK::Stage::Acceleration);
  VectorXd qdd, lambda;
  accelerations(model, q0, qd0, 0.0, qdd, lambda);
  const double acceleration_error =
      std::max(std::abs(qdd[0] - state.getQDotDot()[0]), std::abs(qdd[1] - state.getQDotDot()[1]));
  const double t_end = 1.0, dt = 5e-4;
  simbody_integrate(system, state, t_end);
  const VectorXd reference =
      (VectorXd(2) << first.getOneQ(state, 0), second.getOneQ(state, 0)).finished();
  const auto coarse = testing::integrate<2, 0>(model, q0, qd0, dt, 2000);
  const auto fine = testing::integrate<2, 0>(model, q0, qd0, dt / 2, 4000);
  const VectorXd extrapolated = (4.0 * fine.q - coarse.q) / 3.0;
  std::printf(
      "hinge pair: |qdd - simbody| %.3e; at %.1f s Newmark dt %.1e |dq| %.3e, dt %.1e "
      "|dq| %.3e, Richardson %.3e\n",
      acceleration_error, t_end, dt, (coarse.q - reference).cwiseAbs().maxCoeff(), dt / 2,
      (fine.q - reference).cwiseAbs().maxCoeff(), (extrapolated - reference).cwiseAbs().maxCoeff());
  EXPECT_LT(acceleration_error, 1e-11);
  EXPECT_LT((extrapolated - reference).cwiseAbs().maxCoeff(), 1e-8);
#endif
}

TEST(SimbodyComparison, SlidingContactTrajectory) {
#ifndef JOINTLOAD_HAVE_SIMBODY
  GTEST_SKIP() << "Simbody (libsimbody-dev) not found at configure time";
#else
  for (bool sphere : {false, true}) {
    const ForwardModel model = testing::sliding_body(sphere);
    VectorXd q0, qd0;
    testing::sliding_start(sphere, q0, qd0);
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::Force::UniformGravity gravity(forces, matter, SimTK::Vec3(0, -9.81, 0));
    SimTK::MobilizedBody::Free block(matter.Ground(), SimTK::Transform(),
                                     simbody_body(testing::link1()), SimTK::Transform());
    if (sphere)
      SimTK::Constraint::Rod(matter.Ground(), SimTK::Vec3(0, -1.0, 0), block,
                             to_simtk(testing::slider_point()), 1.0);
    else
      SimTK::Constraint::PointInPlane(matter.Ground(), SimTK::UnitVec3(0, 1, 0), 0.0, block,
                                      to_simtk(testing::slider_point()));
    SimTK::State state = system.realizeTopology();
    const Matrix3 r0 =
        kane::rotation_matrix(kane::RotationSequence::BodyXYZ, Vector3(q0.segment<3>(3)));
    SimTK::Mat33 r_simtk;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r_simtk(i, j) = r0(i, j);
    block.setQToFitTransform(
        state, SimTK::Transform(SimTK::Rotation(r_simtk, true), to_simtk(q0.head<3>())));
    Matrix3 e;
    for (int i = 0; i < 3; ++i)
      e.col(i) = kane::angular_velocity<double>(kane::RotationSequence::BodyXYZ,
                                                Vector3(q0.segment<3>(3)), Vector3::Unit(i));
    const Vector3 w0 = e * qd0.segment<3>(3);
    block.setUToFitVelocity(state, SimTK::SpatialVec(to_simtk(w0), to_simtk(qd0.head<3>())));
    const double t_end = 0.5, dt = 5e-4;
    simbody_integrate(system, state, t_end);
    system.realize(state, SimTK::Stage::Position);
    const SimTK::Transform x = block.getBodyTransform(state);
    const auto pose_error = [&](const VectorXd& q) {
      const Matrix3 r =
          kane::rotation_matrix(kane::RotationSequence::BodyXYZ, Vector3(q.segment<3>(3)));
      double worst = 0.0;
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst, std::abs(q[i] - x.p()[i]));
        for (int j = 0; j < 3; ++j)
          worst = std::max(worst, std::abs(r(i, j) - x.R().asMat33()(i, j)));
      }
      return worst;
    };
    const auto coarse = testing::integrate<6, 1>(model, q0, qd0, dt, 1000);
    const auto fine = testing::integrate<6, 1>(model, q0, qd0, dt / 2, 2000);
    const VectorXd extrapolated = (4.0 * fine.q - coarse.q) / 3.0;
    std::printf("%s at %.1f s: pose error Newmark dt %.1e %.3e, dt %.1e %.3e, Richardson %.3e\n",
                sphere ? "point on sphere" : "point on plane", t_end, dt, pose_error(coarse.q),
                dt / 2, pose_error(fine.q), pose_error(extrapolated));
    EXPECT_LT(pose_error(extrapolated), 1e-8);
  }
#endif
}

}  // namespace
}  // namespace jointload::dynamics
