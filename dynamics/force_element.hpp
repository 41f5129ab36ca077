#pragma once
// dynamics::ForceElement — the generic force-element hook of the forward engine: a load computed
// from the poses and velocities of one to three bodies (and the time), added to Kane's equations
// of any ForwardModel (ForwardModel::add_force_element). Ligaments along straight or wrapped paths
// with damping, deformable contact between body-fixed surfaces and linear springs are provided in
// dynamics/force_elements.hpp; a model may add its own.
//
// Body state. Body i of the element (ground allowed: identity pose, zero twist) is given as
// forces::RigidPose (R_NB, position of the mass centre G) and forces::RigidTwist (w, v_G), N
// components, SI: the body frame of a ForwardModel has its origin at G (forward_model.hpp).
//
// Loads. On each body: the resultant force (N components) and its moment about G. Besides them an
// element reports its stored (elastic) energy, the power it dissipates (>= 0 for a passive
// element) and one scalar for outputs (a bundle's tension, a contact's normal force), so that a
// run can keep the energy books: work of drives = kinetic + gravity + stored + dissipated.
//
// Derivatives (the choice for this hook). Newton in the Newmark step needs the Jacobian of Kane's
// residual; the engine evaluates the residual with ceres::Jet<double, n + m> whose size depends on
// the model, which a virtual function cannot be templated on. So an element returns, besides the
// loads, their Jacobian with respect to its bodies' states, perturbed as
//     p + dp,  (I + [dtheta]x) R,  v + dv,  w + dw      (dtheta: a small rotation, N components)
// (12 columns per body: dp, dtheta, dv, dw; rows: force and moment of body 0, then body 1, ...),
// and the engine chains it with the Jet derivatives of the body states (dynamics/equations.hpp).
// JetForceElement below gets that Jacobian exactly by evaluating the element's own templated
// load function once with ceres::Jet<double, 12 x bodies>: the element is written once,
// templated on the scalar, like the force laws, contact geometry and wrapping of forces/.
//
// Workspace. Elements may keep a warm start (contact Newton, ellipsoid wrapping) in mutable
// members; a ForwardModel copied with its elements shares them (single-threaded use).
#include <ceres/jet.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "forces/rigid_motion.hpp"
#include "forces/scalar.hpp"
#include "kane/model.hpp"

namespace jointload::dynamics {

inline constexpr int kMaxElementBodies = 3;
inline constexpr int kElementStateSize = 12;  // per body: dp, dtheta, dv, dw

using ElementJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                                      6 * kMaxElementBodies, kElementStateSize * kMaxElementBodies>;

struct ElementBodyState {
  forces::RigidPose<double> pose;    // R_NB, p_G
  forces::RigidTwist<double> twist;  // w_NB, v_G
};

struct ElementLoads {
  std::array<Eigen::Vector3d, kMaxElementBodies> force{}, moment{};  // at / about each body's G
  double stored_energy_J = 0.0;
  double dissipated_power_W = 0.0;
  double magnitude_N = 0.0;  // tension or normal force, for outputs
  // Set by an element whose loads are zero throughout a neighbourhood of these states (a slack
  // tension-only bundle, a separated contact): its Jacobian is zero, and evaluate() and the
  // engine skip the derivative pass.
  bool inactive = false;
};

class ForceElement {
 public:
  ForceElement(std::string name, std::vector<kane::BodyId> bodies)
      : name_(std::move(name)), bodies_(std::move(bodies)) {}
  virtual ~ForceElement() = default;
  const std::string& name() const { return name_; }
  const std::vector<kane::BodyId>& bodies() const { return bodies_; }
  int body_count() const { return static_cast<int>(bodies_.size()); }

  // Loads at time t; with `jacobian` also their derivative (6 x bodies rows, 12 x bodies columns).
  virtual void evaluate(double t, const std::array<ElementBodyState, kMaxElementBodies>& states,
                        ElementLoads& loads, ElementJacobian* jacobian) const = 0;

 private:
  std::string name_;
  std::vector<kane::BodyId> bodies_;
};

// An element written once as a template: Derived provides
//   template <typename T>
//   void loads(double t, const std::array<forces::RigidPose<T>, NB>& poses,
//              const std::array<forces::RigidTwist<T>, NB>& twists,
//              std::array<forces::Vec3<T>, NB>& force, std::array<forces::Vec3<T>, NB>& moment,
//              ElementLoads* books) const;   // books: energies and magnitude (value pass only),
//                                                // and `inactive` where the loads vanish nearby
// and gets evaluate() with the exact Jacobian by one Jet<double, 12 NB> pass.
template <class Derived, int NB>
class JetForceElement : public ForceElement {
 public:
  using ForceElement::ForceElement;

  void evaluate(double t, const std::array<ElementBodyState, kMaxElementBodies>& states,
                ElementLoads& out, ElementJacobian* jacobian) const override {
    const Derived& self = static_cast<const Derived&>(*this);
    {
      std::array<forces::RigidPose<double>, NB> poses;
      std::array<forces::RigidTwist<double>, NB> twists;
      std::array<forces::Vec3<double>, NB> force, moment;
      for (int i = 0; i < NB; ++i) {
        poses[i] = states[i].pose;
        twists[i] = states[i].twist;
      }
      out.inactive = false;
      self.template loads<double>(t, poses, twists, force, moment, &out);
      for (int i = 0; i < NB; ++i) {
        out.force[i] = force[i];
        out.moment[i] = moment[i];
      }
    }
    if (!jacobian) return;
    if (out.inactive) {
      jacobian->setZero(6 * NB, kElementStateSize * NB);
      return;
    }
    using Jet = ceres::Jet<double, kElementStateSize * NB>;
    std::array<forces::RigidPose<Jet>, NB> poses;
    std::array<forces::RigidTwist<Jet>, NB> twists;
    std::array<forces::Vec3<Jet>, NB> force, moment;
    for (int i = 0; i < NB; ++i) {
      const int c = kElementStateSize * i;
      forces::Vec3<Jet> dtheta;
      for (int k = 0; k < 3; ++k) {
        poses[i].translation[k] = Jet(states[i].pose.translation[k], c + k);
        dtheta[k] = Jet(0.0, c + 3 + k);
        twists[i].linear[k] = Jet(states[i].twist.linear[k], c + 6 + k);
        twists[i].angular[k] = Jet(states[i].twist.angular[k], c + 9 + k);
      }
      forces::Mat3<Jet> skew;
      skew << Jet(0.0), -dtheta[2], dtheta[1], dtheta[2], Jet(0.0), -dtheta[0], -dtheta[1],
          dtheta[0], Jet(0.0);
      const forces::Mat3<Jet> r = states[i].pose.rotation.template cast<Jet>();
      poses[i].rotation = r + skew * r;
    }
    self.template loads<Jet>(t, poses, twists, force, moment, nullptr);
    jacobian->resize(6 * NB, kElementStateSize * NB);
    for (int i = 0; i < NB; ++i)
      for (int k = 0; k < 3; ++k) {
        jacobian->row(6 * i + k) = force[i][k].v.transpose();
        jacobian->row(6 * i + 3 + k) = moment[i][k].v.transpose();
      }
  }
};

}  // namespace jointload::dynamics
