#pragma once
// OpenSim motion/storage files (.mot, .sto), read by the rules of OpenSim's own legacy reader
// (OpenSim/Common/Storage.cpp, Storage(fileName) and parseHeaders(), which OpenSim uses for every
// .mot/.sto of version 0 or 1):
//
//  Header, up to a line `endheader`:
//   - lines end in LF, CRLF or CR; each is trimmed of spaces and tabs; blank lines are skipped;
//   - a line's key is its text up to the first space, tab or '='; its value is the rest after the
//     spaces, tabs and '=' that follow the key, so `inDegrees=yes`, `inDegrees = yes` and
//     `inDegrees yes` are the same. Keys are matched without regard to case (OpenSim itself needs
//     the exact spelling below; we are lenient so a mis-cased key is never silently ignored);
//   - `nRows` (or `nr`, `datarows`), `nColumns` (or `nc`, `datacolumns`) and `version` are whole
//     numbers in 0..2147483647 (OpenSim's int). OpenSim reads them with atoi, which takes
//     `nRows=1e308` as 1; we refuse anything but a whole number with an error naming the line;
//   - `inDegrees`: yes, y, no or n in any case (OpenSim takes yes/y as yes and anything else as no;
//     we refuse anything else); `Angles are in degrees.` / `Angles are in radians.` in a
//     version-0 file say the same;
//   - `name` gives the name; otherwise the first line is the name; other lines are free text.
//  Angle unit (StorageTable::in_degrees), as OpenSim decides it:
//   - a version-0 `.mot` file (no `version` line, or version=0) is in degrees (OpenSim: "Motion
//     files from SIMM are in degrees", whatever inDegrees says). A version-0 .mot whose header says
//     inDegrees=no is refused, since OpenSim would read it in degrees against its own word: add
//     `version=1` to read it in radians;
//   - otherwise inDegrees (or the Angles line) decides, and without one the file is in radians.
//  Data, after endheader: blank lines skipped; the first other line holds the column labels, every
//  later line one row of numbers; labels and numbers are separated by runs of spaces and tabs
//  (both, as OpenSim's reader). Labels must be distinct; every row has one number per label
//  (finite, locale-free); nRows and nColumns, when given, must match the rows and labels found.
// The file kind (.mot or .sto) comes from the extension of `source`.
//
// registration_from_storage() turns a storage file into a RegistrationTable: each registration
// column (registration_table.hpp) comes from the coordinate map's entry for it (coordinate_map.hpp:
// OpenSim IK coordinates such as knee_angle_r, with units and signs) or else from a storage column
// of the same name (angle columns *_deg converted from radians when the file is in radians); the
// first column `time` becomes time_s.
#include <string>
#include <vector>

#include "kinematics_input/coordinate_map.hpp"
#include "kinematics_input/registration_table.hpp"

namespace jointload::kin {

struct StorageTable {
  std::string source;
  std::string name;                  // `name` key or first header line
  int version = 0;                   // `version`; 0 when absent
  bool in_degrees = false;           // angle unit by the rules above
  bool in_degrees_given = false;     // header had an inDegrees or Angles line
  std::string angle_unit_reason;     // e.g. "inDegrees=yes (line 3)", for reports
  std::vector<std::string> columns;  // labels, first = time
  std::vector<std::vector<double>> rows;
  std::vector<long> line_numbers;  // file line of each row

  int column_index(const std::string& label) const;  // -1 when absent
};

// Throws InputError naming the file, line and column on a missing endheader, a malformed header
// value, a repeated label, a ragged row, a non-numeric cell, or nRows/nColumns that disagree with
// the file.
StorageTable parse_storage(const std::string& text, const std::string& source);
StorageTable read_storage(const std::string& path);

// `map` == nullptr: the registration columns are taken by name; when the file has no flexion_deg
// column but has the default map's coordinate, default_coordinate_map(side) is used.
RegistrationTable registration_from_storage(const StorageTable& storage, std::size_t min_frames = 3,
                                            const CoordinateMap* map = nullptr,
                                            Side side = Side::Right);

// A registration table from a CSV, or from an OpenSim .mot/.sto file (chosen by extension, case
// ignored) through `map` as registration_from_storage().
RegistrationTable read_kinematics_table(const std::string& path, std::size_t min_frames = 3,
                                        const CoordinateMap* map = nullptr,
                                        Side side = Side::Right);

}  // namespace jointload::kin
