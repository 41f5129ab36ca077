#include "kane/data.hpp"

#include <algorithm>

namespace jointload::kane {

Data::Data(const Model& model) {
  const int bodies = model.body_count();
  const int speeds = model.speed_count();
  const int unknowns_count = model.unknown_count();
  motion.assign(bodies, BodyMotion{});
  point_position.reserve(model.point_count());
  for (int p = 0; p < model.point_count(); ++p) {
    point_position.push_back(model.point(PointId{p}).position);
  }
  load_vector.reserve(model.load_count());
  load_vector_frame.reserve(model.load_count());
  for (int l = 0; l < model.load_count(); ++l) {
    const Load& load = model.load(LoadId{l});
    load_vector.push_back(load.direction.components);
    load_vector_frame.push_back(load.direction.frame);
  }
  dependent_known = Eigen::VectorXd::Zero(model.dependent_count());
  dependent_coefficient = Eigen::MatrixXd::Zero(model.dependent_count(), unknowns_count);

  point_in_ground.assign(model.point_count(), Vector3::Zero());
  load_in_ground.assign(model.load_count(), Vector3::Zero());
  partial_twist = PartialTwistMatrix::Zero(speeds, 6 * bodies);
  unknown_wrench = WrenchMatrix::Zero(6 * bodies, unknowns_count);
  known_wrench = WrenchVector::Zero(6 * bodies);
  inertia_wrench = WrenchVector::Zero(6 * bodies);
  generalized_active_known = SpeedVector::Zero(speeds);
  generalized_inertia = SpeedVector::Zero(speeds);
  system_matrix = SystemMatrix::Zero(speeds, unknowns_count);
  system_rhs = SpeedVector::Zero(speeds);
  unknowns = UnknownVector::Zero(unknowns_count);
  solve_work = SpeedVector::Zero(speeds);
  factorization.qr = SystemMatrix::Zero(speeds, unknowns_count);
  factorization.tau = PivotedQr::Diagonal::Zero(std::min(speeds, unknowns_count));
}

}  // namespace jointload::kane
