#include "lowerlimb/forward_knee_model.hpp"

#include <limits>

namespace jointload::lowerlimb {

double Polynomial::curvature(double x) const {
  double y = 0.0;
  for (int i = degree; i >= 2; --i) y = y * x + i * (i - 1) * c[i];
  return y;
}

double cruciate_stiffness(CruciateStiffness assignment, Ligament ligament) {
  constexpr double table8_ac = 30.0 * kNewtonPerMm2, table8_pc = 35.0 * kNewtonPerMm2;
  const bool by_table10 = assignment == CruciateStiffness::Table10Labels;
  // Table 10 prints our AC's attachments under "PC": by its labels our AC gets Table 8's PC value.
  if (ligament == kAC) return by_table10 ? table8_pc : table8_ac;
  if (ligament == kPC) return by_table10 ? table8_ac : table8_pc;
  return std::numeric_limits<double>::quiet_NaN();
}

double KneePose::flexion_deg() const { return (alpha - M_PI) * 180.0 / M_PI; }

KneePose initial_pose(const ForwardKneeModel& model, double xc, double xpc) {
  const double p = model.femur_profile.slope(xc);
  const double q = model.tibia_profile.slope(xpc);
  KneePose pose;
  pose.xc = xc;
  pose.xpc = xpc;
  pose.alpha = std::atan((p - q) / (1.0 + p * q)) + M_PI;
  const double c = std::cos(pose.alpha), s = std::sin(pose.alpha);
  const double f2 = model.tibia_profile.value(xpc);
  pose.x0 = xc - xpc * c + f2 * s;
  pose.y0 = model.femur_profile.value(xc) - xpc * s - f2 * c;
  return pose;
}

double ligament_length(const LigamentSpring& spring, const KneePose& pose) {
  const Eigen::Vector2d insertion =
      tibia_point(spring.tibia_insertion, pose.x0, pose.y0, pose.alpha);
  return (spring.femur_origin - insertion).norm();
}

void set_slack_lengths(ForwardKneeModel& model, const KneePose& pose) {
  for (auto& spring : model.ligaments)
    spring.slack_length_m = ligament_length(spring, pose) / (1.0 + spring.initial_strain);
}

double ligament_tension(const LigamentSpring& spring, const KneePose& pose) {
  const double stretch = ligament_length(spring, pose) - spring.slack_length_m;
  return stretch > 0.0 ? spring.stiffness_N_per_m2 * stretch * stretch : 0.0;
}

double ligament_energy(const LigamentSpring& spring, const KneePose& pose) {
  const double stretch = ligament_length(spring, pose) - spring.slack_length_m;
  return stretch > 0.0 ? spring.stiffness_N_per_m2 * stretch * stretch * stretch / 3.0 : 0.0;
}

}  // namespace jointload::lowerlimb
