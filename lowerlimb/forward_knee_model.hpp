#pragma once
// The 2-D forward dynamic knee model of Engin & Moeinzadeh (1982), "Modeling of human joint
// structures", report pp. 64-79 and 95-131, program JNTMDL (Appendix C). This header owns its
// conventions; the other lowerlimb/forward_* files point here.
//
// Frames and signs (all SI: m, rad, kg, N, s):
//  - Femur fixed, frame (x, y): y along the femoral long axis, x posterior-anterior (report Fig.
//  31;
//    origin 4.01 cm from the articular surface). The femur occupies y < f1(x) near the joint.
//  - Tibia moving, frame (x', y') at its centre of mass, y' along the tibial long axis.
//    A tibia point rho' is at r = r0 + T(alpha) rho', r0 = (x0, y0),
//    T = [[cos a, -sin a], [sin a, cos a]]; alpha is the angle from x to x' (counter-clockwise +).
//  - Flexion angle = alpha - 180 deg. The report's start: alpha = 234.79 deg, flexion 54.79 deg;
//    the load pulse extends the knee (flexion decreases, below 0 = hyperextension).
//  - Articular profiles: femur y = f1(x), tibia y' = f2(x'), polynomials in metres.
//  - Contact (rigid, frictionless, one point C): r0 + T (x'c, f2(x'c)) = (xc, f1(xc)) and the
//    normals are colinear, sin a (1 + P Q) - cos a (P - Q) = 0 with P = f1'(xc), Q = f2'(x'c)
//    (eq. 14, 36). The contact force on the tibia is N m, m = (-P, 1)/sqrt(1 + P^2) (the femur's
//    outward normal; identical to the report's gamma N n1 with gamma = sign f1'' and n1 toward
//    the centre of curvature, eq. 27, 41-42, wherever f1'' != 0). N > 0 pushes (compression).
//  - Ligaments: straight springs from tibial insertion (x', y') to femoral origin (x, y), tension
//    only, |F| = k (L - l)^2 for L > l, else 0 (eq. 3-4); l = length in the initial configuration.
//    The listing's slack branch (F = -k (L - l)^2, a compressive spring) is not followed.
//  - Ligament labels. Table 10 calls the (-0.005, 0.213)/(-0.023, 0.019) spring AC and the
//    (0.025, 0.208)/(-0.032, 0.024) spring PC; JNTMDL's output columns swap the two names. The
//    report's text (p. 109: when the pulse extends the knee, LC, MC and AC lengthen and PC
//    shortens) decides the NAMES: running the model, the (0.025, 0.208) spring lengthens and the
//    (-0.005, 0.213) spring shortens as the knee extends, so the listing's labels are the
//    anatomical ones: AC = tibia (0.025, 0.208), femur (-0.032, 0.024); PC = tibia
//    (-0.005, 0.213), femur (-0.023, 0.019)
//    (ForwardKneeBehaviour.LigamentLengtheningSettlesTheLabels).
//  - Cruciate STIFFNESS (Table 8: AC 30, PC 35 N/mm^2) is another matter: the report's legible
//    turning times (Figs 49, 50, 52) are reproduced within 1 % only when Table 8's stiffness goes
//    by Table 10's labels, i.e. the lengthening spring (our AC) has 35 and the shortening one (our
//    PC) 30 (CruciateStiffness::Table10Labels, the default; ForwardSweepAgainstTheReport checks
//    it). By the listing's labels (AC 30, PC 35; ListingLabels, the earlier default) the turning
//    times come out 1-12 % late.
//  - Tibia: mass 3.1479 kg, Iz 4.93719e-2 kg m^2 about its centre of mass; no gravity.
#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <string>

namespace jointload::lowerlimb {

// y = sum_i c_i x^i, degree <= kMaxDegree. Templated on the scalar for automatic differentiation.
struct Polynomial {
  static constexpr int kMaxDegree = 8;
  std::array<double, kMaxDegree + 1> c{};
  int degree = 0;

  template <class T>
  T value(const T& x) const {
    T y = T(c[degree]);
    for (int i = degree - 1; i >= 0; --i) y = y * x + c[i];
    return y;
  }
  template <class T>
  T slope(const T& x) const {
    T y = T(degree * c[degree]);
    for (int i = degree - 1; i >= 1; --i) y = y * x + i * c[i];
    return degree >= 1 ? y : T(0.0);
  }
  double curvature(double x) const;  // second derivative
};

enum Ligament { kMC = 0, kLC = 1, kAC = 2, kPC = 3 };
inline constexpr int kLigamentCount = 4;
inline constexpr std::array<const char*, kLigamentCount> kLigamentNames = {"MC", "LC", "AC", "PC"};

// Which labelling carries Table 8's cruciate stiffness onto the two cruciate springs (above).
enum class CruciateStiffness {
  Table10Labels,  // AC (lengthening, tibia (0.025, 0.208)) 35 N/mm^2, PC 30 (reproduces the report)
  ListingLabels,  // AC 30, PC 35 (stiffness follows JNTMDL's labels)
};
inline constexpr double kNewtonPerMm2 = 1e6;  // 1 N/mm^2 in N/m^2
// Stiffness of the AC or PC spring (N/m^2) under an assignment; other springs: NaN.
double cruciate_stiffness(CruciateStiffness assignment, Ligament ligament);

struct LigamentSpring {
  Eigen::Vector2d tibia_insertion = Eigen::Vector2d::Zero();  // (x', y'), m
  Eigen::Vector2d femur_origin = Eigen::Vector2d::Zero();     // (x, y), m
  double stiffness_N_per_m2 = 0.0;                            // k in |F| = k (L - l)^2
  double slack_length_m = 0.0;                                // l (set from the start pose)
  // Strain (L - l) / l at the start pose (the report: 0, l = the start length). Non-zero values
  // start a run from the static equilibrium of the pre-strained ligaments
  // (lowerlimb/forward_knee_static.hpp).
  double initial_strain = 0.0;
};

struct ForwardKneeModel {
  Polynomial femur_profile;                              // f1(x)
  Polynomial tibia_profile;                              // f2(x')
  std::array<LigamentSpring, kLigamentCount> ligaments;  // indexed by Ligament
  double tibia_mass_kg = 0.0;
  double tibia_inertia_kgm2 = 0.0;  // about the centre of mass, out of plane
};

// Pose of the tibia and its contact point.
struct KneePose {
  double x0 = 0, y0 = 0, alpha = 0;  // tibial centre of mass (m) and orientation (rad)
  double xc = 0, xpc = 0;            // contact point abscissae on femur (x) and tibia (x'), m
  double flexion_deg() const;
};

// JNTMDL's start: from given contact abscissae, the pose that satisfies compatibility and
// colinearity: alpha = atan((P - Q)/(1 + P Q)) + pi, x0 = xc - x'c cos a + f2(x'c) sin a,
// y0 = f1(xc) - x'c sin a - f2(x'c) cos a.
KneePose initial_pose(const ForwardKneeModel& model, double xc, double xpc);

// Sets every ligament's slack length l from its length L in `pose` and its initial strain:
// l = L / (1 + initial_strain) (the report: zero initial strain, l = L).
void set_slack_lengths(ForwardKneeModel& model, const KneePose& pose);

// Tibial insertion in the femur frame.
template <class T>
Eigen::Matrix<T, 2, 1> tibia_point(const Eigen::Vector2d& rho, const T& x0, const T& y0,
                                   const T& alpha) {
  using std::cos;
  using std::sin;
  const T c = cos(alpha), s = sin(alpha);
  return Eigen::Matrix<T, 2, 1>(x0 + c * rho.x() - s * rho.y(), y0 + s * rho.x() + c * rho.y());
}

// Force of one spring on the tibia (toward the femoral origin) and its current length.
template <class T>
Eigen::Matrix<T, 2, 1> ligament_force(const LigamentSpring& spring,
                                      const Eigen::Matrix<T, 2, 1>& insertion, T& length) {
  using std::sqrt;
  const Eigen::Matrix<T, 2, 1> d = spring.femur_origin.cast<T>() - insertion;
  length = sqrt(d.squaredNorm());
  const T stretch = length - spring.slack_length_m;
  if (!(stretch > 0.0)) return Eigen::Matrix<T, 2, 1>::Zero();
  return (spring.stiffness_N_per_m2 * stretch * stretch / length) * d;
}

// Tension of one spring in the given pose (N) and its strain energy k (L - l)^3 / 3 (J).
double ligament_tension(const LigamentSpring& spring, const KneePose& pose);
double ligament_energy(const LigamentSpring& spring, const KneePose& pose);
double ligament_length(const LigamentSpring& spring, const KneePose& pose);

}  // namespace jointload::lowerlimb
