#include "kinematics_input/mocap_subject.hpp"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "common/error.hpp"
#include "tests/kinematics_input/synthetic_leg.hpp"

namespace jointload::kin {
namespace {

std::string bundled(const char* name) {
  return (std::filesystem::path(JOINTLOAD_SOURCE_DIR) / "data" / "subjects" / name).string();
}

TEST(MocapSubject, ReadsTheBundledGrandChallengeSubject) {
  const MocapSubject s = read_mocap_subject(bundled("grand_challenge_jw.yaml"));
  EXPECT_EQ(s.name, "JW");
  EXPECT_DOUBLE_EQ(s.mass_kg, 66.7);
  EXPECT_DOUBLE_EQ(s.height_m, 1.68);
  EXPECT_EQ(s.sex, Sex::Male);
  EXPECT_EQ(s.side, Side::Right);
  EXPECT_EQ(s.pelvis.cluster.size(), 4u);
  EXPECT_EQ(s.right.thigh,
            (std::vector<std::string>{"RThighSuperior", "RThighInferior", "RThighLateral"}));
  EXPECT_EQ(s.right.patella, "RPatella");
  EXPECT_TRUE(s.left.present);
  EXPECT_EQ(s.hip_method, HipMethod::Harrington);
  EXPECT_EQ(s.leg_length_m, 0.0);
  ASSERT_EQ(s.knee_placement.size(), 2u);
  EXPECT_EQ(s.knee_placement[0], KneePlacement::Patella);
  EXPECT_EQ(s.ankle_method, AnkleMethod::Sara);
  EXPECT_EQ(s.reference_frame, -1);
  EXPECT_TRUE(s.force_plates.empty());
  EXPECT_FALSE(s.vertical_axis.has_value());
  EXPECT_NE(s.provenance.find("Fregly"), std::string::npos);
}

std::string with(const std::string& from, const std::string& to) {
  std::string text = synthetic::subject_yaml();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& yaml) {
  try {
    parse_mocap_subject(yaml, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MocapSubject, OptionalKeysAreRead) {
  const MocapSubject s =
      parse_mocap_subject(std::string(synthetic::subject_yaml()) +
                              "force_plates: {FP1: left, FP2: right, FP3: none}\n"
                              "conditioning: {marker_cutoff_hz: 8, force_threshold_N: 25}\n"
                              "vertical_axis: y\nreference_shape: 12\n",
                          "s.yaml");
  ASSERT_EQ(s.force_plates.size(), 3u);
  EXPECT_EQ(s.force_plates[0].plate, "FP1");
  EXPECT_EQ(*s.force_plates[0].foot, Side::Left);
  EXPECT_FALSE(s.force_plates[2].foot.has_value());
  EXPECT_DOUBLE_EQ(*s.marker_cutoff_hz, 8.0);
  EXPECT_FALSE(s.force_cutoff_hz.has_value());
  EXPECT_DOUBLE_EQ(*s.force_threshold_N, 25.0);
  EXPECT_EQ(*s.vertical_axis, 1);
  EXPECT_EQ(s.reference_frame, 12);
}

TEST(MocapSubject, ErrorsNameFileLineAndKey) {
  std::string m = error_of(with("mass_kg: 70", "mass_kg: -70"));
  EXPECT_NE(m.find("s.yaml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("mass_kg"), std::string::npos) << m;

  m = error_of(with("height_m: 1.75\n", ""));
  EXPECT_NE(m.find("height_m"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;

  m = error_of(with("side: right", "side: both"));
  EXPECT_NE(m.find("s.yaml:5"), std::string::npos) << m;
  EXPECT_NE(m.find("'both' is not one of right | left"), std::string::npos) << m;

  m = error_of(with("mass_kg: 70", "mass_kg: 70\nmas_kg: 71"));  // misspelt key
  EXPECT_NE(m.find("s.yaml:3"), std::string::npos) << m;
  EXPECT_NE(m.find("mas_kg"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean 'mass_kg'?"), std::string::npos) << m;  // issue 16

  m = error_of(with("mass_kg: 70", "mass_kg: 70\nmass_kg: 71"));  // issue 16: a key twice
  EXPECT_NE(m.find("mass_kg"), std::string::npos) << m;
  EXPECT_NE(m.find("s.yaml:3"), std::string::npos) << m;

  m = error_of(with("  heel: RHeel", "  heel: RHeel\n  hell: RHeel"));  // nested unknown key
  EXPECT_NE(m.find("right.hell"), std::string::npos) << m;

  m = error_of(with("  toe: RToe", "  toe: RKnee"));
  EXPECT_NE(m.find("right.toe"), std::string::npos) << m;

  m = error_of(with("thigh: [RThighSuperior, RThighInferior, RThighLateral]",
                    "thigh: [RThighSuperior, RThighInferior]"));
  EXPECT_NE(m.find("right.thigh"), std::string::npos) << m;
  EXPECT_NE(m.find("at least 3"), std::string::npos) << m;

  m = error_of(with("[patella, hip_projection]", "[patela]"));
  EXPECT_NE(m.find("knee_centre.placement"), std::string::npos) << m;

  m = error_of(with("side: right", "side: left"));  // no left leg given
  EXPECT_NE(m.find("leg of interest"), std::string::npos) << m;

  m = error_of(with("{method: harrington}", "{method: harrington, leg_length_m: 0}"));
  EXPECT_NE(m.find("hip_centre.leg_length_m"), std::string::npos) << m;

  m = error_of("name: [unclosed");
  EXPECT_NE(m.find("s.yaml:"), std::string::npos) << m;
}

}  // namespace
}  // namespace jointload::kin
