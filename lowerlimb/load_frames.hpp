#pragma once
// The tibiofemoral load in a frame of the user's choice (`jointload inverse --frame`): OpenSim
// users' most common joint-reaction question is which frame a load is in, so the frame is part of
// every column name added here.
//
// The standard columns (tf_ap_N, tf_axial_N, tf_ml_N, tf_torque_*) stay as they are: tibia axes
// with the thesis's signs (lowerlimb/conventions.hpp section 4). With a frame other than `tibia`,
// six columns are appended: the femur's force and torque ON THE TIBIA (at the model's contact
// point), as components along the chosen frame's axes, with no sign flips:
//   femur   tf_on_tibia_femur_{x,y,z}_N, tf_torque_on_tibia_femur_{x,y,z}_Nm: femur axes of the
//           canonical model frame (x posterior, y superior along the femur, z lateral)
//   ground  tf_on_tibia_ground_{n1,n2,n3}_N, ...: the model's ground frame N (canonical:
//           N1 posterior, N2 superior, N3 lateral of the image, lowerlimb/conventions.hpp)
//   jcs     tf_on_tibia_jcs_{e1,e2,e3}_N, ...: Grood & Suntay (1983) joint coordinate system,
//           e1 the femur's flexion axis (femur z, lateral), e3 the tibia's long axis (tibia y,
//           superior), e2 = e3 x e1 / |e3 x e1| the floating axis (posterior, canonical x,
//           when the bones are aligned); components are the projections F . e_i (the axes are not
//           orthogonal, so the components do not add up as a vector in general).
// Needs the run's audit tables (model/run_result.hpp) for the bodies' orientations.
#include <string>

#include "model/run_result.hpp"

namespace jointload::lowerlimb {

enum class LoadFrame { tibia, femur, ground, jcs };

// "tibia" | "femur" | "ground" | "jcs"; throws InputError naming `option` otherwise.
LoadFrame load_frame_from_text(const std::string& text, const std::string& option);
const char* load_frame_name(LoadFrame frame);

// Appends the columns above to `result` (nothing for `tibia`). Throws std::invalid_argument when
// the audit tables or the tf columns are missing.
void add_load_frame_columns(model::RunResult& result, LoadFrame frame);

}  // namespace jointload::lowerlimb
