#pragma once
// C3D motion-capture files (https://www.c3d.org, "The C3D File Format User Guide"), read into a
// MotionCaptureTrial (motion_capture.hpp owns the frames, units and sign conventions). Written here
// from the specification: Debian packages no C3D library (ezc3d, btk and c3dserver are not in it).
//
// What is read:
//  - Header section (block 1): parameter-block pointer (byte 1) and key 0x50 (byte 2), point count,
//    analog values per frame, first/last frame, POINT scale, data start block, frame rate. The
//    header is decoded in the processor format named by the parameter section.
//  - Parameter section: every group and parameter (names case-insensitive, locked ones too: a
//    negative name length marks them locked; groups have negative ids, their parameters the
//    positive id), all data types (-1 char, 1 byte, 2 int16, 4 float) and arrays of up to 7
//    dimensions stored first-index-fastest; char arrays are strings of dimension 1's length,
//    trailing blanks trimmed. Byte 4 of the first parameter block is the processor type: 84 Intel
//    (little-endian IEEE), 85 DEC (little-endian 16-bit words, VAX F-floating reals), 86 MIPS/SGI
//    (big-endian IEEE). Byte values are read signed.
//  - 3-D point data: integer (POINT:SCALE > 0: int16 times SCALE) or floating point (SCALE < 0:
//    reals already in POINT:UNITS). Word 4 of each point, read as a signed integer (the float
//    converted to an integer in float files), is negative for an invalid point -> a gap (NaN);
//    otherwise its low byte times |POINT:SCALE| is the residual (0: interpolated or filtered, still
//    valid). In float files 32768-65535 (the word's sign bit) and NaN are gaps too, and a value
//    beyond 65535 (no 16-bit word) is refused naming the frame and the point. POINT:UNITS mm, cm, m
//    or in are converted to metres (absent: mm).
//  - Marker names: POINT:LABELS (LABELS2 ...), Vicon subject prefixes removed ("JW:RHeel" ->
//    "RHeel", see C3dReadOptions).
//  - Frame count: POINT:FRAMES (int16 read unsigned, or float); when it is 65535 the count is taken
//    from POINT:LONG_FRAMES or TRIAL:ACTUAL_START_FIELD/ACTUAL_END_FIELD (each two int16 words,
//    low word first, forming an unsigned 32-bit frame number), as c3d.org's "Reading the frame
//    count" rules say. Without POINT:FRAMES: header words 4-5.
//  - Analog data: ANALOG:USED channels, ANALOG:RATE / POINT:RATE samples per frame (an integer),
//    value = (raw - ANALOG:OFFSET) x ANALOG:SCALE x ANALOG:GEN_SCALE, raw read signed or
//    unsigned by ANALOG:FORMAT ("UNSIGNED"; default signed), LABELS/SCALE/OFFSET/UNITS continued
//    by LABELS2, SCALE2 ... past 255 channels. Units: N, kN, lbf -> N; N.mm, Nmm, N*mm, N-mm,
//    N.m, Nm, kN.m -> N m; V, mV, uV -> V; mm, cm, m -> m; others left as the file gives them.
//  - FORCE_PLATFORM:USED/TYPE/CORNERS/ORIGIN/CHANNEL (and CAL_MATRIX) for types 2 (Fx Fy Fz Mx My
//    Mz), 3 (Kistler: Fx12 Fx34 Fy14 Fy23 Fz1 Fz2 Fz3 Fz4, with ORIGIN = (a, b, az0)) and 4 (six
//    channels times the 6 x 6 CAL_MATRIX, stored by columns). Plate force channels are read in
//    their ANALOG:UNITS (blank: N), moment channels likewise (blank: N x POINT:UNITS, i.e. N mm in
//    a millimetre file); type-4 outputs are N and N x POINT:UNITS as the C3D guide prescribes.
//  - Load sign: C3D plates measure the load ON the plate (F_z > 0 in plate axes, z down, for a
//    subject standing on it). Some writers store the reaction on the subject instead (Vicon Nexus
//    1.7, as in the Grand Challenge files: F_z < 0 under load). By default the reader detects it
//    per plate from the sign of F_z over the samples loaded beyond 5 % of the plate's peak (at
//    least 20 N), negates force and moment of such a plate so that ForcePlateRecord always holds
//    the load on the plate, and sets file_holds_reaction; C3dReadOptions can impose either sign.
//    FORCE_PLATFORM:ZERO (baseline frames) is not applied: the plates are taken as the file stores
//    them (Vicon Nexus, for one, stores processed, already zeroed data).
//
// Not read: header events, the ANALOG:BITS resolution (informational), camera masks, plate
// types 1, 5, 6, 7 (a trial with one of them is refused naming the plate).
//
// Bad input -> one-line InputError naming the file and the field: a file shorter than its data
// ("truncated"), a parameter-block pointer that does not lead to a parameter section, a processor
// byte other than 84-86, a missing POINT group or parameter, a parameter array too short for what
// it describes, a plate channel outside ANALOG:USED.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "kinematics_input/motion_capture.hpp"

namespace jointload::kin {

enum class C3dProcessor { Intel = 84, Dec = 85, Mips = 86 };
const char* processor_name(C3dProcessor processor);

// One parameter as stored: type -1 char, 1 byte, 2 int16, 4 float; dimensions first-fastest.
struct C3dParameter {
  std::string group;  // upper case
  std::string name;   // upper case
  std::string description;
  int type = 0;
  std::vector<int> dimensions;
  bool locked = false;
  std::vector<double> numbers;       // types 1, 2, 4 (int16 as signed)
  std::vector<std::string> strings;  // type -1: one per string, trailing blanks trimmed

  std::size_t count() const { return type == -1 ? strings.size() : numbers.size(); }
};

class C3dParameters {
 public:
  // Case-insensitive lookup; nullptr when absent.
  const C3dParameter* find(const std::string& group, const std::string& name) const;
  bool has_group(const std::string& group) const;
  void add_group(const std::string& group, const std::string& description);
  void add(C3dParameter parameter);
  const std::map<std::string, C3dParameter>& all() const { return parameters_; }

 private:
  std::map<std::string, C3dParameter> parameters_;  // "GROUP:NAME"
  std::map<std::string, std::string> groups_;       // name -> description
};

struct C3dFormat {
  C3dProcessor processor = C3dProcessor::Intel;
  bool float_data = false;
  double point_scale = 0.0;  // POINT:SCALE as stored (negative for float data)
  int analog_samples_per_frame = 0;
  std::string point_units;  // POINT:UNITS as stored
};

enum class PlateLoadSign { Detect, OnPlate, OnSubject };

struct C3dReadOptions {
  PlateLoadSign plate_sign = PlateLoadSign::Detect;
  // Vicon subject prefixes removed from POINT:LABELS ("JW:RHeel" -> "RHeel") when the labels stay
  // unique (SUBJECTS:USES_PREFIXES = 1, prefixes from SUBJECTS:LABEL_PREFIXES).
  bool strip_subject_prefixes = true;
};

struct C3dContents {
  MotionCaptureTrial trial;
  C3dParameters parameters;
  C3dFormat format;
};

// Parses a C3D file held in memory; `source` names it in messages.
C3dContents parse_c3d(const std::string& bytes, const std::string& source,
                      const C3dReadOptions& options = {});
C3dContents read_c3d_file(const std::string& path, const C3dReadOptions& options = {});
// The trial only.
MotionCaptureTrial read_c3d(const std::string& path, const C3dReadOptions& options = {});

// Metres per unit of a length unit ("mm", "cm", "m", "in", case-insensitive); 0 when unknown.
double metres_per_unit(const std::string& unit);

}  // namespace jointload::kin
