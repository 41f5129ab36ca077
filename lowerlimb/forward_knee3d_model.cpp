#include "lowerlimb/forward_knee3d_model.hpp"

#include <ceres/jet.h>

#include <cmath>

#include "common/error.hpp"
#include "common/output.hpp"
#include "dynamics/equations.hpp"
#include "kane/rotation.hpp"

namespace jointload::lowerlimb {
namespace {

constexpr double kDegree = M_PI / 180.0;
constexpr kane::RotationSequence kSequence = kane::RotationSequence::BodyZXY;

}  // namespace

Knee3dAngles anatomical_angles(const Knee3dModel& model, const Eigen::Matrix<double, 6, 1>& q) {
  Knee3dAngles a;
  a.flexion_deg = model.flexion_sign * (q[3] - model.flexion_zero_rad) / kDegree;
  a.varus_deg = model.varus_sign * q[4] / kDegree;
  a.internal_rotation_deg = model.internal_sign * q[5] / kDegree;
  return a;
}

Eigen::Vector3d tibia_point_in_femur(const Eigen::Matrix<double, 6, 1>& q,
                                     const Eigen::Vector3d& rho) {
  const Eigen::Matrix3d r = kane::rotation_matrix(kSequence, Eigen::Vector3d(q[3], q[4], q[5]));
  return q.head<3>() + r * rho;
}

std::vector<double> ligament_lengths(const Knee3dModel& model,
                                     const Eigen::Matrix<double, 6, 1>& q) {
  std::vector<double> out;
  out.reserve(model.ligaments.size());
  // tibia_point_in_femur with the rotation formed once.
  const Eigen::Matrix3d r = kane::rotation_matrix(kSequence, Eigen::Vector3d(q[3], q[4], q[5]));
  for (const Knee3dLigament& l : model.ligaments)
    out.push_back((Eigen::Vector3d(q.head<3>() + r * l.tibia_insertion) - l.femur_origin).norm());
  return out;
}

Knee3dSystem build_knee3d(const Knee3dModel& model, const Knee3dPulse& pulse) {
  Knee3dSystem out;
  dynamics::ForwardModel& m = out.model;
  out.tibia = m.add_body("tibia", model.tibia_mass_kg, model.tibia_inertia_kgm2);
  dynamics::Joint joint;
  joint.name = "femur_tibia";
  joint.kind = dynamics::JointKind::Free;
  joint.child = out.tibia;
  joint.sequence = kSequence;
  m.add_joint(joint);
  for (int c = 0; c < kCondyleCount; ++c) {
    dynamics::Constraint contact;
    contact.name = kCondyleNames[c];
    contact.kind = dynamics::ConstraintKind::SurfaceContact;
    contact.surface_a.body = dynamics::kGround;
    contact.surface_a.polynomial = model.femur_surfaces[c];
    contact.surface_b.body = out.tibia;
    contact.surface_b.polynomial = model.tibia_surfaces[c];
    m.add_constraint(contact);
  }
  for (const Knee3dLigament& l : model.ligaments) {
    const dynamics::PointId f = m.add_point(l.name + "_femur", dynamics::kGround, l.femur_origin);
    const dynamics::PointId t = m.add_point(l.name + "_tibia", out.tibia, l.tibia_insertion);
    out.femur_points.push_back(f);
    out.tibia_points.push_back(t);
    m.add_ligament({l.name, f, t, l.law});
  }
  const LoadPulse shape = pulse.shape;
  if (pulse.force_N.squaredNorm() > 0.0) {
    dynamics::KnownLoad force;
    force.name = "pulse_force";
    force.in_body_axes = true;
    force.point = m.mass_centre(out.tibia);
    const Eigen::Vector3d amplitude = pulse.force_N;
    force.value = [shape, amplitude](double t) -> dynamics::Vector3 {
      return amplitude * shape.shape_at(t);
    };
    m.add_known_load(force);
  }
  if (pulse.torque_Nm.squaredNorm() > 0.0) {
    dynamics::KnownLoad torque;
    torque.name = "pulse_torque";
    torque.is_torque = true;
    torque.in_body_axes = true;
    torque.body = out.tibia;
    const Eigen::Vector3d amplitude = pulse.torque_Nm;
    torque.value = [shape, amplitude](double t) -> dynamics::Vector3 {
      return amplitude * shape.shape_at(t);
    };
    m.add_known_load(torque);
  }
  m.check_complete();
  return out;
}

// Unknowns z = (q (6), patch medial (4), patch lateral (4)); rows: the 10 contact rows of the
// engine's residual (dynamics::kane_residual rows 6..15 at lambda = 0), then the 4 pins.
Knee3dPose solve_contact_pose(const Knee3dModel& model, const Knee3dStartSpec& spec,
                              const Knee3dPose& guess, const std::string& what) {
  using Jet = ceres::Jet<double, 14>;
  using Vector14 = Eigen::Matrix<double, 14, 1>;
  using JetVector6 = Eigen::Matrix<Jet, 6, 1>;
  using JetVector10 = Eigen::Matrix<Jet, 10, 1>;
  const Knee3dSystem system = build_knee3d(model, Knee3dPulse{});
  const double a1 = model.flexion_zero_rad + spec.flexion_deg * kDegree / model.flexion_sign;
  const double a3 = spec.internal_rotation_deg * kDegree / model.internal_sign;
  Vector14 z;
  z.head<6>() = guess.q;
  z.segment<4>(6) = guess.patch[kMedial];
  z.segment<4>(10) = guess.patch[kLateral];
  z[3] = a1;
  z[5] = a3;
  z[2] = spec.tibia_z_m;
  const auto evaluate = [&](const Vector14& at, Vector14& r, Eigen::Matrix<double, 14, 14>& jac) {
    JetVector6 q, zero6;
    JetVector10 x;
    for (int i = 0; i < 6; ++i) {
      q[i] = Jet(at[i], i);
      zero6[i] = Jet(0.0);
    }
    for (int c = 0; c < kCondyleCount; ++c) {
      x[5 * c] = Jet(0.0);
      for (int i = 0; i < 4; ++i) x[5 * c + 1 + i] = Jet(at[6 + 4 * c + i], 6 + 4 * c + i);
    }
    Eigen::Matrix<Jet, 16, 1> res;
    dynamics::kane_residual<Jet>(system.model, q, zero6, zero6, x, 0.0, res);
    Eigen::Matrix<Jet, 14, 1> rows;
    for (int i = 0; i < 10; ++i) rows[i] = res[6 + i];
    rows[10] = q[3] - a1;
    rows[11] = q[5] - a3;
    rows[12] = q[2] - spec.tibia_z_m;
    rows[13] = spec.pin_tibia_x ? q[0] - spec.tibia_x_m
                                : Jet(0.5) * (x[3] + x[8]) - spec.tibia_contact_x_m;
    for (int i = 0; i < 14; ++i) {
      r[i] = rows[i].a;
      jac.row(i) = rows[i].v.transpose();
    }
  };
  Vector14 r;
  Eigen::Matrix<double, 14, 14> jac;
  bool converged = false;
  for (int iteration = 0; iteration < 60 && !converged; ++iteration) {
    evaluate(z, r, jac);
    if (!r.allFinite()) break;
    const Vector14 step = jac.fullPivLu().solve(r);
    if (!step.allFinite()) break;
    // Damped: at most 1 cm or 0.2 rad per iteration (the quartic fits are steep off their patch).
    const double biggest = step.cwiseAbs().maxCoeff();
    z -= biggest > 0.01 ? (0.01 / biggest) * step : step;
    converged = biggest < 1e-13;
  }
  evaluate(z, r, jac);
  if (!converged && !(r.cwiseAbs().maxCoeff() < 1e-12))
    throw InputError(what + ": no pose with both condyles in contact at flexion " +
                     format_significant(spec.flexion_deg, 4) +
                     " deg (Newton did not converge; residual " +
                     format_significant(r.cwiseAbs().maxCoeff(), 3) + " m)");
  Knee3dPose out;
  out.q = z.head<6>();
  out.patch[kMedial] = z.segment<4>(6);
  out.patch[kLateral] = z.segment<4>(10);
  for (int c = 0; c < kCondyleCount; ++c) {
    if (!model.femur_surfaces[c].in_patch(out.patch[c][0], out.patch[c][1]) ||
        !model.tibia_surfaces[c].in_patch(out.patch[c][2], out.patch[c][3]))
      throw InputError(
          what + ": at flexion " + format_significant(spec.flexion_deg, 4) + " deg the " +
          kCondyleNames[c] + " contact lies outside its surface patch (femur x, z = " +
          format_significant(out.patch[c][0], 4) + ", " + format_significant(out.patch[c][1], 4) +
          " m; tibia x', z' = " + format_significant(out.patch[c][2], 4) + ", " +
          format_significant(out.patch[c][3], 4) + " m)");
  }
  return out;
}

}  // namespace jointload::lowerlimb
