#pragma once
// Registration table: what 3-D/2-D fluoroscopic registration gives at each analysed image of a
// deep knee bend (Outten 2005, 2.2.1-2.2.4). CSV (common/table.hpp: comma, semicolon or tab
// delimited, quoted fields, any line ends, '#' comment lines), one row per image, rows in strictly
// increasing flexion.
//
// Frames (defined exactly, with side/facing mirroring and the sign of every angle, by the inverse
// model in lowerlimb/conventions.hpp; Outten's model frame, Table A.2: left leg facing left):
//   N    ground (fluoroscope) frame;  Tib, Fem  tibia- and femur-fixed frames with
//   axis 1 = anterior-posterior (+ posterior), axis 2 = superior along the long axis, 3 = 1 x 2.
//
// clang-format off
// | column                        | unit | meaning                                                  |
// | ----------------------------- | ---- | -------------------------------------------------------- |
// | flexion_deg                   | deg  | knee flexion: first femur-on-tibia angle, about Tib3;    |
// |                               |      | strictly increasing down the table; the abscissa of fits |
// | tibia_rot_n1_deg              | deg  | tibia in N: space-fixed rotation about N1, applied first |
// | tibia_rot_n2_deg              | deg  | ... then about N2                                        |
// | tibia_rot_n3_deg              | deg  | ... then about N3                                        |
// | femur_rot_2_deg               | deg  | femur on tibia, body-fixed 3-2-1: 2nd angle, about the   |
// |                               |      | once-rotated 2 axis                                      |
// | femur_rot_1_deg               | deg  | 3rd angle, about the twice-rotated 1 axis                |
// | femur_pos_x_mm/_y_mm/_z_mm    | mm   | femoral reference point (femoral component centroid)     |
// |                               |      | minus tibial reference point (tibial component           |
// |                               |      | centroid), components in Tib                             |
// | contact_medial_ap_mm          | mm   | medial femorotibial contact projected on the plateau,    |
// |                               |      | AP position: 0 = plateau midpoint, + anterior            |
// | contact_lateral_ap_mm         | mm   | same, lateral compartment                                |
// | patellar_ligament_angle_deg   | deg  | patellar ligament from the tibial long axis, in the      |
// |                               |      | tibia's sagittal plane                                   |
// | patella_tilt_deg              | deg  | patella (apex to base) from the tibial long axis, same   |
// |                               |      | plane                                                    |
// | contact_medial_ml_mm          | mm   | optional: ML position of the medial contact              |
// | contact_lateral_ml_mm         | mm   | optional: ML position of the lateral contact             |
// | time_s                        | s    | optional: image time; when present the temporal function |
// |                               |      | flexion(t) is fitted instead of the deep-knee-bend one   |
// clang-format on
//
// The model uses one mobile contact, the average of medial and lateral (Outten 2.1.3); the
// medial/lateral compartment split (lowerlimb/compartment_split.hpp) places its two contacts at
// contact_medial_ml_mm / contact_lateral_ml_mm when the table has both (0 = plateau midpoint,
// image-frame Tib 3 components like femur_pos_z_mm).
// Unknown extra columns are ignored. Every error names the file, the line and the column.
// An OpenSim .mot/.sto file (an IK result through a coordinate map) gives the same table:
// kinematics_input/opensim_storage.hpp and coordinate_map.hpp.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "common/table.hpp"
#include "kinematics_input/channel.hpp"

namespace jointload::kin {

struct RegistrationTable {
  std::string source;                                      // file name used in messages
  std::vector<long> line_numbers;                          // file line of each row
  std::vector<double> flexion_deg;                         // strictly increasing
  std::array<std::vector<double>, kChannelCount> channel;  // column units, one value per row
  std::optional<std::vector<double>> contact_medial_ml_mm;
  std::optional<std::vector<double>> contact_lateral_ml_mm;
  std::optional<std::vector<double>> time_s;  // strictly increasing when present

  std::size_t frames() const { return flexion_deg.size(); }
  const std::vector<double>& values(Channel c) const { return channel[index(c)]; }
};

// Column names in table order (required first, then optional).
const std::array<const char*, 1 + kChannelCount>& required_registration_columns();
const std::array<const char*, 3>& optional_registration_columns();

// Validates and converts a parsed CSV table. Throws InputError naming file, line and column for a
// missing column, an empty or non-finite cell, non-increasing or duplicated flexion (or time_s), or
// fewer than `min_frames` rows.
RegistrationTable registration_from_table(const Table& table, std::size_t min_frames = 3);

// read_csv + registration_from_table.
RegistrationTable read_registration(const std::string& path, std::size_t min_frames = 3);

}  // namespace jointload::kin
