#pragma once
// The medial/lateral compartment split of the tibiofemoral load, shared by every knee model
// (data/models/outten2005_knee.yaml, data/models/mocap_knee.yaml): the determinate two-point
// split of Schipplein & Andriacchi (1991) and Winby et al. (2009). Two contacts on the plateau,
// at ML positions a_m (medial) and a_l (lateral) from the point where the model's tibiofemoral
// force and torque act (a + lateral), carry the axial compression C and the torque about the
// tibia's AP axis by statics alone:
//   C_m + C_l = C,   s (a_m C_m + a_l C_l) = T_1,
// with T_1 the femur's torque on the tibia about the tibia's 1 (AP) axis and s = +1 when the
// tibia's 3 axis points lateral (-1 when medial). The AP and ML shear and the torque about the
// long axis are not split. Nothing keeps a compartment from going negative: a negative C_m or
// C_l is where that contact would have to pull (lift-off), and `tf_lift_off` says so per frame.
//
// Element type compartment_split (model/compile.hpp), keys:
//   axial_force   quantity: the force along the tibia's 2 axis on the tibia by the femur
//                 (compression is its negative), e.g. F_TF2
//   ap_torque     quantity: the torque about the tibia's 1 axis on the tibia by the femur, T_TF1
//   lateral_sign  +1 when the tibia's 3 axis points lateral, -1 when medial
//   reference_ml_m    ML position (+ lateral) of the point where axial_force and ap_torque act
//   medial_ml_m, lateral_ml_m   the contacts' ML positions (+ lateral), same origin as
//                 reference_ml_m; used unless the motion provides the quantities
//                 contact_medial_ml and contact_lateral_ml (the registration's fitted
//                 contact_*_ml_mm channels, + lateral), which then win.
// Quantities: tf_medial, tf_lateral [N, + compressive], tf_lift_off (0 both compressed,
//   1 the medial contact would pull, 2 the lateral, 3 both: the axial force itself pulls),
//   compartment.medial_ml, compartment.lateral_ml [m, + lateral, the positions used],
//   compartment.ml_from_registration (1 when the registration gave them, 0 parameters).
#include <string>
#include <vector>

#include "model/compile.hpp"
#include "model/run_result.hpp"

namespace jointload::lowerlimb {

// Medial and lateral compressions from the axial compression and the AP-axis torque (above).
// `medial_ml`, `lateral_ml`: positions relative to the force's point of action, + lateral;
// requires lateral_ml > medial_ml.
struct CompartmentLoads {
  double medial = 0.0, lateral = 0.0;
};
CompartmentLoads split_compartments(double compression, double ap_torque, double lateral_sign,
                                    double medial_ml, double lateral_ml);

// 0 none, 1 medial would pull, 2 lateral, 3 both (as tf_lift_off above).
int lift_off_code(const CompartmentLoads& loads);

void register_compartment_element(model::ElementRegistry& registry);

// One warning per compartment that would pull in some frames of `result` (none when the result has
// no tf_lift_off column): "compartment lift-off: the medial contact would pull in 12 of 101
// frames (flexion_deg 3.6 to 14.4)", the range in the `located_by` column.
std::vector<std::string> lift_off_warnings(const model::RunResult& result,
                                           const std::string& located_by);

}  // namespace jointload::lowerlimb
