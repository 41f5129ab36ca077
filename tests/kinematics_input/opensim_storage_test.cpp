// OpenSim .mot/.sto files read by OpenSim's own rules (Storage.cpp), and IK results through a
// coordinate map (issue 16).
#include "kinematics_input/opensim_storage.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/table.hpp"
#include "kinematics_input/coordinate_map.hpp"
#include "kinematics_input/registration_table.hpp"

namespace jointload::kin {
namespace {

const std::string kData = std::string(JOINTLOAD_SOURCE_DIR) + "/tests/kinematics_input/data/";

// The registration fixture's rows as a storage body (time first, then the registration columns).
std::string storage_body() {
  const Table csv = read_csv(kData + "registration_9.csv");
  std::string out = "time";
  for (const char* name : required_registration_columns()) out += std::string("\t") + name;
  out += "\n";
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    out += csv.text(r, csv.require_column("time_s"));
    for (const char* name : required_registration_columns())
      out += "\t" + csv.text(r, csv.require_column(name));
    out += "\n";
  }
  return out;
}

std::string storage_error(const std::string& text, const std::string& source) {
  try {
    parse_storage(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OpenSimRules, VersionZeroMotWithoutInDegreesIsInDegrees) {
  const std::string text = "knee bend\nnRows=9\nnColumns=14\nendheader\n" + storage_body();
  const StorageTable mot = parse_storage(text, "bend.mot");
  EXPECT_TRUE(mot.in_degrees);
  EXPECT_FALSE(mot.in_degrees_given);
  EXPECT_EQ(mot.version, 0);
  // The same table read back: flexion 0..120 deg, not 120 rad read as 6875 deg.
  const RegistrationTable t = registration_from_storage(mot);
  EXPECT_EQ(t.flexion_deg.back(), 120.0);
  EXPECT_EQ(t.values(Channel::TibiaRotN3),
            read_registration(kData + "registration_9.csv").values(Channel::TibiaRotN3));
  // A .sto (or a version-1 .mot) without inDegrees is in radians, as OpenSim reads it.
  EXPECT_FALSE(parse_storage(text, "bend.sto").in_degrees);
  EXPECT_FALSE(parse_storage("x\nversion=1\nendheader\n" + storage_body(), "bend.mot").in_degrees);
}

TEST(OpenSimRules, InDegreesWithSpacesAndShortAnswers) {
  for (const char* line : {"inDegrees = yes", "inDegrees=Y", "inDegrees\tYES", "indegrees = y"}) {
    const StorageTable s = parse_storage(
        std::string("x\nversion=1\n") + line + "\nendheader\n" + storage_body(), "a.sto");
    EXPECT_TRUE(s.in_degrees) << line;
    EXPECT_EQ(registration_from_storage(s).flexion_deg.back(), 120.0) << line;
  }
  for (const char* line : {"inDegrees = no", "inDegrees=N", "inDegrees=n"})
    EXPECT_FALSE(
        parse_storage(std::string("x\nversion=1\n") + line + "\nendheader\nt a\n0 1\n", "a.sto")
            .in_degrees)
        << line;
  EXPECT_EQ(storage_error("x\ninDegrees = maybe\nendheader\nt\n0\n", "a.sto"),
            "a.sto:2: 'inDegrees': 'maybe' is not yes, y, no or n");
  EXPECT_TRUE(
      parse_storage("x\nAngles are in degrees.\nendheader\nt a\n0 1\n", "a.sto").in_degrees);
}

TEST(OpenSimRules, VersionZeroMotThatSaysRadiansIsRefused) {
  EXPECT_NE(storage_error("x\ninDegrees=no\nendheader\nt a\n0 1\n", "a.mot")
                .find("a.mot:2: 'inDegrees': a version-0 .mot file says radians"),
            std::string::npos);
  EXPECT_FALSE(
      parse_storage("x\nversion=1\ninDegrees=no\nendheader\nt a\n0 1\n", "a.mot").in_degrees);
}

TEST(OpenSimRules, RowAndColumnCountsAreWholeNumbersThatMatch) {
  EXPECT_EQ(storage_error("x\nnRows=1e308\nendheader\nt\n0\n", "a.sto"),
            "a.sto:2: 'nRows': '1e308' is not a whole number from 0 to 2147483647");
  EXPECT_EQ(storage_error("x\nnRows=-1\nendheader\nt\n0\n", "a.sto"),
            "a.sto:2: 'nRows': '-1' is not a whole number from 0 to 2147483647");
  EXPECT_EQ(storage_error("x\nnr 99999999999\nendheader\nt\n0\n", "a.sto"),
            "a.sto:2: 'nRows': '99999999999' is not a whole number from 0 to 2147483647");
  EXPECT_EQ(storage_error("x\nnRows=2\nendheader\nt\n0\n", "a.sto"),
            "a.sto: 'nRows': header says 2 rows, the file has 1");
  EXPECT_EQ(storage_error("x\nnColumns=3\nendheader\n\ntime a\n0 1\n", "a.sto"),
            "a.sto:5: 'nColumns': header says 3 columns, the label line has 2");
  EXPECT_EQ(storage_error("x\nversion=one\nendheader\nt\n0\n", "a.sto"),
            "a.sto:2: 'version': 'one' is not a whole number from 0 to 2147483647");
  EXPECT_EQ(
      parse_storage("x\nnRows = 1\nnColumns 2\nendheader\ntime a\n0 1\n", "a.sto").rows.size(), 1u);
}

TEST(OpenSimRules, SpacesTabsAndLineEnds) {
  // Labels and numbers at runs of spaces or tabs, CR-only line ends, a blank line after endheader.
  const StorageTable s = parse_storage(
      "walk\r version=1 \rinDegrees=yes\rendheader\r\r time \t knee_angle_r  hip\r0 "
      "10\t1\r0.5  20 2\r",
      "walk.mot");
  ASSERT_EQ(s.columns.size(), 3u);
  EXPECT_EQ(s.columns[1], "knee_angle_r");
  EXPECT_EQ(s.rows[1][1], 20.0);
  EXPECT_EQ(s.line_numbers[1], 8);
  EXPECT_EQ(s.name, "walk");
  EXPECT_EQ(storage_error("x\nendheader\nt a a\n0 1 2\n", "d.sto"),
            "d.sto:3: 'a': column label appears twice (columns 2 and 3)");
  EXPECT_EQ(storage_error(std::string("x\nendheader\nt\n\0\n", 17), "z.sto"),
            "z.sto: not a text file (NUL byte at offset 14)");
}

TEST(CoordinateMap, IkMotThroughAMapFileMatchesTheRegistrationTable) {
  const CoordinateMap map = read_coordinate_map(kData + "ik_coordinate_map.yaml");
  const RegistrationTable ik = read_kinematics_table(kData + "ik_knee_bend.mot", 3, &map);
  const RegistrationTable csv = read_registration(kData + "registration_9.csv");
  ASSERT_EQ(ik.frames(), 9u);
  for (std::size_t r = 0; r < 9; ++r) {
    EXPECT_NEAR(ik.flexion_deg[r], csv.flexion_deg[r], 1e-12);  // knee_angle_r, sign flipped
    for (const Channel c : {Channel::FemurRot2, Channel::FemurRot1, Channel::PatellaTilt})
      EXPECT_NEAR(ik.values(c)[r], csv.values(c)[r], 1e-12) << column_name(c);
    for (const Channel c : {Channel::FemurPosX, Channel::FemurPosY, Channel::FemurPosZ})
      EXPECT_NEAR(ik.values(c)[r], csv.values(c)[r], 1e-9) << column_name(c);  // m -> mm
    EXPECT_EQ(ik.values(Channel::TibiaRotN3)[r], 1.0);                         // a constant
    EXPECT_EQ(ik.values(Channel::ContactLateralAp)[r], 3.5);
    EXPECT_EQ((*ik.time_s)[r], (*csv.time_s)[r]);
  }
}

TEST(CoordinateMap, RadiansAndExplicitUnits) {
  const CoordinateMap map = parse_coordinate_map(
      "flexion_deg: {coordinate: knee_angle_r}\n"
      "femur_pos_x_mm: {coordinate: tx, unit: mm, scale: 2, offset: 1}\n",
      "m.yaml");
  const StorageTable s = parse_storage(
      "x\nversion=1\ninDegrees=no\nendheader\ntime knee_angle_r tx\n"
      "0 0 1\n1 0.5 2\n2 1 3\n",
      "r.sto");
  std::string constants;
  for (const char* name : required_registration_columns())
    if (std::string(name) != "flexion_deg" && std::string(name) != "femur_pos_x_mm")
      constants += std::string(name) + ": {value: 0.25}\n";
  const CoordinateMap full =
      parse_coordinate_map(constants +
                               "flexion_deg: {coordinate: knee_angle_r}\n"
                               "femur_pos_x_mm: {coordinate: tx, unit: mm, scale: 2, offset: 1}\n",
                           "full.yaml");
  const RegistrationTable t = registration_from_storage(s, 3, &full);
  EXPECT_NEAR(t.flexion_deg[1], 0.5 * 180.0 / M_PI, 1e-12);  // the file is in radians
  EXPECT_EQ(t.values(Channel::FemurPosX)[2], 7.0);           // 2 * 3 mm + 1
  EXPECT_EQ(t.values(Channel::PatellaTilt)[0], 0.25);
  EXPECT_EQ((*t.time_s)[2], 2.0);
  const CoordinateMap degrees =
      parse_coordinate_map(constants +
                               "flexion_deg: {coordinate: knee_angle_r, unit: deg}\n"
                               "femur_pos_x_mm: {value: 0}\n",
                           "deg.yaml");
  EXPECT_EQ(registration_from_storage(s, 3, &degrees).flexion_deg[2], 1.0);  // unit overrides
  // Only two registration columns come from the map: the rest are missing, named in the error.
  try {
    registration_from_storage(s, 3, &map);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.sto: missing column 'tibia_rot_n1_deg'"),
              std::string::npos)
        << e.what();
  }
}

TEST(CoordinateMap, BuiltInDefaultTakesKneeAngleAndHintsAtTheSign) {
  // knee_angle_r with flexion positive (Rajagopal) and the other columns under their own names.
  const Table csv = read_csv(kData + "registration_9.csv");
  std::string body = "time\tknee_angle_r";
  for (std::size_t c = 1; c < required_registration_columns().size(); ++c)
    body += std::string("\t") + required_registration_columns()[c];
  body += "\n";
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    body += csv.text(r, csv.require_column("time_s"));
    for (const char* name : required_registration_columns())
      body += "\t" + csv.text(r, csv.require_column(name));
    body += "\n";
  }
  const std::string header = "Coordinates\nversion=1\ninDegrees=yes\nendheader\n";
  const RegistrationTable t = registration_from_storage(parse_storage(header + body, "ik.mot"));
  EXPECT_EQ(t.flexion_deg.back(), 120.0);
  // The left knee's default reads knee_angle_l, which this file lacks.
  EXPECT_THROW(
      registration_from_storage(parse_storage(header + body, "ik.mot"), 3, nullptr, Side::Left),
      InputError);
  // gait2392 counts flexion negative: the default map's error says what to do.
  StorageTable s = parse_storage(header + body, "ik.mot");
  const int knee = s.column_index("knee_angle_r");
  for (auto& row : s.rows) row[knee] = -row[knee];
  try {
    registration_from_storage(s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("knee flexion negative: give a coordinate map with "
                                         "flexion_deg: {coordinate: knee_angle_r, scale: -1}"),
              std::string::npos)
        << e.what();
  }
}

std::string map_error(const std::string& yaml) {
  try {
    parse_coordinate_map(yaml, "map.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CoordinateMap, MapFileErrorsNameTheKeyAndTheClosestValidOne) {
  EXPECT_EQ(map_error("flexon_deg: {coordinate: knee_angle_r}\n"),
            "map.yaml:1: unknown registration column 'flexon_deg' (did you mean 'flexion_deg'?)");
  EXPECT_EQ(map_error("flexion_deg: {coordinat: knee_angle_r}\n"),
            "map.yaml:1: 'flexion_deg': unknown key 'coordinat' (did you mean 'coordinate'?)");
  EXPECT_EQ(
      map_error("flexion_deg: {coordinate: k, unit: m}\n"),
      "map.yaml:1: 'flexion_deg.unit': unit 'm' for column 'flexion_deg': expected deg or rad");
  EXPECT_EQ(map_error("flexion_deg: {coordinate: k, value: 1}\n"),
            "map.yaml:1: 'flexion_deg': give exactly one of 'coordinate' and 'value'");
  EXPECT_EQ(map_error("flexion_deg: {coordinate: k, scale: 0}\n"),
            "map.yaml:1: 'flexion_deg.scale': scale 0 loses the data");
  EXPECT_EQ(map_error("flexion_deg: {coordinate: k}\nflexion_deg: {value: 1}\n"),
            "map.yaml:2: 'flexion_deg': duplicate key (first given on line 1)");
  EXPECT_EQ(map_error("- a\n"),
            "map.yaml: expected a map of registration columns, e.g. flexion_deg: {coordinate: "
            "knee_angle_r}");
  // A map names a coordinate the file lacks.
  const CoordinateMap map =
      parse_coordinate_map("flexion_deg: {coordinate: knee_flex}\n", "m.yaml");
  try {
    read_kinematics_table(kData + "ik_knee_bend.mot", 3, &map);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ik_knee_bend.mot: no column 'knee_flex' (m.yaml:1: "
                                         "'flexion_deg': maps it to 'flexion_deg')"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_kinematics_table(kData + "registration_9.csv", 3, &map), InputError);
}

}  // namespace
}  // namespace jointload::kin
