#include "lowerlimb/load_frames.hpp"

#include <Eigen/Dense>
#include <stdexcept>

#include "common/error.hpp"

namespace jointload::lowerlimb {

LoadFrame load_frame_from_text(const std::string& text, const std::string& option) {
  if (text == "tibia") return LoadFrame::tibia;
  if (text == "femur") return LoadFrame::femur;
  if (text == "ground") return LoadFrame::ground;
  if (text == "jcs") return LoadFrame::jcs;
  throw InputError(option + " '" + text + "': expected tibia, femur, ground or jcs");
}

const char* load_frame_name(LoadFrame frame) {
  switch (frame) {
    case LoadFrame::tibia:
      return "tibia";
    case LoadFrame::femur:
      return "femur";
    case LoadFrame::ground:
      return "ground";
    case LoadFrame::jcs:
      return "jcs";
  }
  return "?";
}

namespace {

std::size_t column_index(const NumericTable& t, const std::string& name) {
  for (std::size_t c = 0; c < t.columns.size(); ++c)
    if (t.columns[c] == name) return c;
  throw std::invalid_argument("load frames: no column '" + name + "'");
}

int body_index(const model::RunResult& r, const std::string& name) {
  for (std::size_t b = 0; b < r.audit_body_names.size(); ++b)
    if (r.audit_body_names[b] == name) return static_cast<int>(b);
  throw std::invalid_argument("load frames: no body '" + name + "' in the audit");
}

}  // namespace

void add_load_frame_columns(model::RunResult& result, LoadFrame frame) {
  if (frame == LoadFrame::tibia) return;
  if (result.audit_bodies.rows.empty())
    throw std::invalid_argument("load frames: the run has no audit tables");
  const NumericTable& bodies = result.audit_bodies;
  const std::size_t frame_col = column_index(bodies, "frame");
  const std::size_t body_col = column_index(bodies, "body_id");
  const std::size_t r11 = column_index(bodies, "R11");
  const int tibia = body_index(result, "tibia"), femur = body_index(result, "femur");
  std::vector<Eigen::Matrix3d> r_tibia(result.frames), r_femur(result.frames);
  for (const std::vector<double>& row : bodies.rows) {
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = row[r11 + static_cast<std::size_t>(3 * i + j)];
    const std::size_t f = static_cast<std::size_t>(row[frame_col]);
    if (static_cast<int>(row[body_col]) == tibia) r_tibia.at(f) = r;
    if (static_cast<int>(row[body_col]) == femur) r_femur.at(f) = r;
  }
  const std::vector<double> ap = result.column("tf_ap_N"), axial = result.column("tf_axial_N"),
                            ml = result.column("tf_ml_N"),
                            valgus = result.column("tf_torque_valgus_Nm"),
                            internal = result.column("tf_torque_internal_Nm");
  const char* name = load_frame_name(frame);
  const char* axes[3] = {"x", "y", "z"};
  const char* ground_axes[3] = {"n1", "n2", "n3"};
  const char* jcs_axes[3] = {"e1", "e2", "e3"};
  const char* const* axis = frame == LoadFrame::ground ? ground_axes
                            : frame == LoadFrame::jcs  ? jcs_axes
                                                       : axes;
  const std::string meaning =
      frame == LoadFrame::jcs
          ? "femur on tibia, projection on the Grood & Suntay axis (e1 femur flexion axis, e3 "
            "tibia "
            "long axis, e2 floating)"
          : std::string("femur on tibia, component along the ") + name + " axis";
  std::vector<model::OutputColumn> added;
  for (int k = 0; k < 3; ++k)
    added.push_back({std::string("tf_on_tibia_") + name + "_" + axis[k] + "_N", "N",
                     model::Normalisation::BodyWeight, meaning, name});
  for (int k = 0; k < 3; ++k)
    added.push_back({std::string("tf_torque_on_tibia_") + name + "_" + axis[k] + "_Nm", "Nm",
                     model::Normalisation::BodyWeightMetre, meaning, name});
  const std::size_t old_width = result.schema.columns.size();
  const std::size_t width = old_width + added.size();
  std::vector<double> values;
  values.reserve(result.frames * width);
  for (std::size_t f = 0; f < result.frames; ++f) {
    // Femur on tibia in tibia axes (undoing the standard columns' signs, conventions.hpp s. 4).
    const Eigen::Vector3d force(-ap[f], -axial[f], ml[f]);
    const Eigen::Vector3d torque(-valgus[f], -internal[f], 0.0);
    const Eigen::Matrix3d& rt = r_tibia[f];
    const Eigen::Matrix3d& rf = r_femur[f];
    Eigen::Vector3d out_force, out_torque;
    if (frame == LoadFrame::ground) {
      out_force = rt * force;
      out_torque = rt * torque;
    } else if (frame == LoadFrame::femur) {
      out_force = rf.transpose() * rt * force;
      out_torque = rf.transpose() * rt * torque;
    } else {
      const Eigen::Vector3d e1 = rf.col(2), e3 = rt.col(1), e2 = e3.cross(e1).normalized();
      const Eigen::Vector3d fn = rt * force, tn = rt * torque;
      out_force = Eigen::Vector3d(fn.dot(e1), fn.dot(e2), fn.dot(e3));
      out_torque = Eigen::Vector3d(tn.dot(e1), tn.dot(e2), tn.dot(e3));
    }
    for (std::size_t c = 0; c < old_width; ++c) values.push_back(result.value(f, c));
    for (int k = 0; k < 3; ++k) values.push_back(out_force[k]);
    for (int k = 0; k < 3; ++k) values.push_back(out_torque[k]);
  }
  for (model::OutputColumn& c : added) result.schema.columns.push_back(std::move(c));
  result.values = std::move(values);
}

}  // namespace jointload::lowerlimb
