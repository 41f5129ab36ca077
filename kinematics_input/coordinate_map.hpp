#pragma once
// Coordinate map: how the registration columns (registration_table.hpp) are taken from an OpenSim
// storage file whose columns are a model's coordinates, such as an inverse-kinematics result
// (IK .mot: time, pelvis_tilt, ..., hip_flexion_r, knee_angle_r, ankle_angle_r, ...).
//
// Map file (YAML), one entry per registration column that is not in the file under its own name:
//
//   # gait2392-family model: knee_angle_r counts flexion negative (range -120..10 deg)
//   flexion_deg: {coordinate: knee_angle_r, scale: -1}
//   femur_pos_y_mm: {coordinate: knee_ty_r, unit: m, offset: 21.5}
//   tibia_rot_n1_deg: {value: 0}
//
//   coordinate  the storage column label to read
//   unit        the coordinate's unit: deg or rad for *_deg columns (default: the file's angle
//   unit,
//               opensim_storage.hpp), m or mm for *_mm columns (default m, OpenSim's SI), s for
//               time_s (default s)
//   scale       factor after the unit conversion (default 1; -1 flips the sign)
//   offset      added last, in the registration column's unit (default 0)
//   value       instead of coordinate: the same number at every frame, in the column's unit
// column value = scale * (coordinate converted to the column's unit) + offset.
// A key that is not a registration column, or an entry key other than those above, is an error
// naming the key and the closest valid one. The frames, axes and signs of the registration columns
// are Outten's (registration_table.hpp), not OpenSim's: a map translates a model's coordinates into
// them only as far as a per-column sign, scale and offset can; a rotation sequence or frame change
// is not expressed by a map.
//
// Built-in default map (used when a storage file has no flexion_deg column and no map is given):
//   flexion_deg: {coordinate: knee_angle_r, scale: 1}     (knee_angle_l for a left knee)
// i.e. knee flexion positive, as in the Rajagopal 2015 and Lai-Arnold models; gait2392-family
// models count it negative and need a map with scale: -1. The other registration columns must then
// be in the file under their own names or come from a map file: a gait model's IK does not give
// them.
#include <map>
#include <optional>
#include <string>

#include "kinematics_input/subject.hpp"

namespace jointload::kin {

enum class SourceUnit { FileAngle, Degrees, Radians, Metres, Millimetres, Seconds };

struct CoordinateSource {
  std::string coordinate;  // storage column label; empty when `value` is set
  SourceUnit unit = SourceUnit::FileAngle;
  double scale = 1.0;
  double offset = 0.0;
  std::optional<double> value;  // constant instead of a coordinate
  long line = 0;                // line in the map file (0 for the built-in map)
};

struct CoordinateMap {
  std::string source;                               // map file, or a description of the built-in
  std::map<std::string, CoordinateSource> columns;  // registration column -> source
};

// Throws InputError naming the file, line and key for an unknown column or entry key, a unit that
// does not fit the column, a scale that is 0 or not finite, or an entry with neither or both of
// coordinate and value.
CoordinateMap parse_coordinate_map(const std::string& yaml_text, const std::string& source);
CoordinateMap read_coordinate_map(const std::string& path);

// The built-in map above for the given knee.
CoordinateMap default_coordinate_map(Side side);

}  // namespace jointload::kin
