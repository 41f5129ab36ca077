// C3D reader: synthetic files from the test writer in every processor format and data type read
// back exactly; force plates of types 2, 3 and 4; the frame-count conventions; bad files give one
// line naming file and field; the two Grand Challenge trials read with their known contents.
#include "kinematics_input/c3d_file.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstring>
#include <random>

#include "c3d_writer.hpp"
#include "common/error.hpp"
#include "kinematics_input/force_plate.hpp"
#include "kinematics_input/trial_conditioning.hpp"

namespace jointload::kin {
namespace {

using testing::number_parameter;
using testing::Processor;
using testing::SyntheticC3d;
using testing::text_parameter;

const std::string kShared = std::string(JOINTLOAD_SOURCE_DIR) + "/data/trials/grand_challenge_jw/";

// Three markers on a known path, one invalid stretch, in mm; float-representable values.
SyntheticC3d markers_file(Processor p, bool float_data) {
  SyntheticC3d c;
  c.processor = p;
  c.float_data = float_data;
  c.point_scale = 0.1;
  c.first_frame = 31;
  c.frames = 40;
  c.markers = {"RHeel", "RToe", "LHeel"};
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1500.0, 1500.0);
  for (std::size_t m = 0; m < c.markers.size(); ++m) {
    c.points.emplace_back();
    c.residual.emplace_back();
    for (long f = 0; f < c.frames; ++f) {
      Eigen::Vector3d x(u(rng), u(rng), u(rng));
      // Multiples of the 0.1 mm scale: exact in integer files; float files store the float.
      for (int k = 0; k < 3; ++k) x[k] = std::round(x[k] * 10.0) / 10.0;
      c.points.back().push_back(x);
      c.residual.back().push_back(m == 1 && f >= 10 && f < 14 ? -1.0 : 0.1 * (f % 7));
    }
  }
  return c;
}

// The float a float file holds for `v`. Out of line: with GCC 12.2 -O3 the inlined
// double -> float -> double round trip in the comparison loop below was observed to be dropped for
// first two components (the test then compared against the unrounded value).
[[gnu::noinline]] double stored_as_float(double v) { return static_cast<float>(v); }

C3dContents parse(const SyntheticC3d& c, const std::string& name = "synthetic.c3d") {
  return parse_c3d(testing::write_c3d(c), name);
}

std::string error_of(const std::string& bytes, const std::string& name = "bad.c3d") {
  try {
    parse_c3d(bytes, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class C3dFormats : public ::testing::TestWithParam<std::tuple<Processor, bool>> {};

TEST_P(C3dFormats, MarkersReadBackExactly) {
  const auto [processor, float_data] = GetParam();
  const SyntheticC3d c = markers_file(processor, float_data);
  const C3dContents read = parse(c);
  EXPECT_EQ(static_cast<int>(read.format.processor), static_cast<int>(processor));
  EXPECT_EQ(read.format.float_data, float_data);
  const MarkerTrajectories& m = read.trial.markers;
  ASSERT_EQ(m.names, c.markers);
  ASSERT_EQ(m.frame_count(), 40);
  EXPECT_EQ(m.first_frame, 31);
  EXPECT_DOUBLE_EQ(m.rate_hz, 120.0);
  EXPECT_DOUBLE_EQ(m.time(0), 30.0 / 120.0);  // frame n at (n - 1) / rate
  // Float files hold the float of each value; integer files the value / scale exactly.
  const double tolerance = float_data ? 1e-9 : 1e-15;
  for (std::size_t i = 0; i < c.markers.size(); ++i)
    for (long f = 0; f < c.frames; ++f) {
      if (c.residual[i][f] < 0) {
        EXPECT_TRUE(m.positions[i][f].array().isNaN().all()) << i << " " << f;
        EXPECT_TRUE(std::isnan(m.residuals[i][f]));
        continue;
      }
      // The stored POINT:SCALE is the float nearest 0.1: integers and residual bytes scale by it.
      const double scale = static_cast<float>(c.point_scale);
      Eigen::Vector3d expected;
      for (int k = 0; k < 3; ++k) {
        const double written = c.points[i][f][k];
        if (float_data)
          expected[k] = stored_as_float(written);
        else
          expected[k] = static_cast<double>(std::lround(written / c.point_scale)) * scale;
      }
      EXPECT_LT((m.positions[i][f] - expected * 1e-3).cwiseAbs().maxCoeff(), tolerance)
          << i << " " << f;
      EXPECT_NEAR(m.residuals[i][f], std::lround(c.residual[i][f] / c.point_scale) * scale * 1e-3,
                  1e-15);
    }
}

INSTANTIATE_TEST_SUITE_P(AllProcessors, C3dFormats,
                         ::testing::Combine(::testing::Values(Processor::Intel, Processor::Dec,
                                                              Processor::Mips),
                                            ::testing::Bool()));

TEST(C3dFile, IntegerDataIsScaledByPointScale) {
  SyntheticC3d c = markers_file(Processor::Intel, false);
  c.point_scale = 0.25;
  c.points[0][0] = {100.25, -3.5, 7.0};  // exact multiples of 0.25
  c.points[0][1] = {100.30, 0.0, 0.0};   // 100.30 / 0.25 = 401.2 -> 401 -> 100.25
  const MarkerTrajectories m = parse(c).trial.markers;
  EXPECT_NEAR(m.positions[0][0].x(), 0.10025, 1e-15);
  EXPECT_NEAR(m.positions[0][0].y(), -0.0035, 1e-15);
  EXPECT_NEAR(m.positions[0][1].x(), 0.10025, 1e-15);
}

TEST(C3dFile, UnitsAreConvertedToMetres) {
  SyntheticC3d c = markers_file(Processor::Intel, true);
  c.units = "m";
  c.points[0][0] = {1.5, 2.0, -0.25};
  EXPECT_DOUBLE_EQ(parse(c).trial.markers.positions[0][0].x(), 1.5);
  c.units = "furlong";
  const std::string message = error_of(testing::write_c3d(c), "u.c3d");
  EXPECT_NE(message.find("u.c3d: 'POINT:UNITS'"), std::string::npos) << message;
}

TEST(C3dFile, ParametersOfAllTypesLockedAndMultiDimensional) {
  SyntheticC3d c = markers_file(Processor::Mips, true);
  auto grid = number_parameter("CUSTOM", "GRID", 2, {1, -2, 3, -4, 5, 32767}, {2, 3});
  grid.locked = true;
  c.extra.push_back(grid);
  c.extra.push_back(number_parameter("CUSTOM", "FLAGS", 1, {-3, 7}));
  c.extra.push_back(number_parameter("CUSTOM", "GAIN", 4, {0.5, -1e-3}));
  c.extra.push_back(text_parameter("CUSTOM", "NAMES", {"ab", "cde"}, 5));
  const C3dContents read = parse(c);
  const C3dParameter* g = read.parameters.find("custom", "grid");
  ASSERT_NE(g, nullptr);
  EXPECT_TRUE(g->locked);
  EXPECT_EQ(g->dimensions, (std::vector<int>{2, 3}));
  EXPECT_EQ(g->numbers, (std::vector<double>{1, -2, 3, -4, 5, 32767}));
  EXPECT_EQ(read.parameters.find("CUSTOM", "FLAGS")->numbers, (std::vector<double>{-3, 7}));
  EXPECT_FLOAT_EQ(read.parameters.find("CUSTOM", "GAIN")->numbers[1], -1e-3f);
  EXPECT_EQ(read.parameters.find("CUSTOM", "NAMES")->strings,
            (std::vector<std::string>{"ab", "cde"}));
  EXPECT_TRUE(read.parameters.has_group("custom"));
}

TEST(C3dFile, AnalogChannelsAreScaledAndOffset) {
  for (const bool unsigned_data : {false, true}) {
    SyntheticC3d c = markers_file(Processor::Dec, false);
    c.analog_per_frame = 4;
    c.analog_labels = {"EMG1", "Load"};
    c.analog_units = {"mV", "N"};
    c.analog_scale = {0.5, 2.0};
    c.analog_offset =
        unsigned_data ? std::vector<double>{32768, 40000} : std::vector<double>{10, -20};
    c.gen_scale = 0.25;
    c.analog_unsigned = unsigned_data;
    for (int ch = 0; ch < 2; ++ch) {
      c.analog_raw.emplace_back();
      for (long s = 0; s < c.frames * 4; ++s)
        c.analog_raw.back().push_back((unsigned_data ? 33000 : 0) + 37 * s - 900 * ch);
    }
    const AnalogChannels a = parse(c).trial.analog;
    ASSERT_EQ(a.names, c.analog_labels);
    EXPECT_DOUBLE_EQ(a.rate_hz, 480.0);
    EXPECT_EQ(a.units[0], "V");
    ASSERT_EQ(a.sample_count(), 160);
    for (int ch = 0; ch < 2; ++ch)
      for (int s : {0, 1, 77, 159}) {
        const double si = ch == 0 ? 1e-3 : 1.0;
        const double expected =
            (c.analog_raw[ch][s] - c.analog_offset[ch]) * c.analog_scale[ch] * 0.25 * si;
        EXPECT_NEAR(a.values[ch][s], expected, 1e-12) << unsigned_data << " " << ch << " " << s;
      }
  }
}

// Adds plates to `c` whose channels hold `raw[c][sample]`; corners of a 0.4 x 0.6 m plate whose
// axes are lab (-x, +y, -z) (plate z down), centre (200, 300, 0) mm.
void add_plates(SyntheticC3d& c, const std::vector<int>& types, int channels_per_plate,
                const std::vector<double>& origin, const std::vector<double>& cal = {}) {
  const int plates = static_cast<int>(types.size());
  std::vector<double> corners;
  for (int p = 0; p < plates; ++p)
    for (const auto& q : {std::array<double, 2>{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
      // Plate (qx, qy) -> lab (-qx * 200, qy * 300) + centre.
      corners.insert(corners.end(), {200.0 - q[0] * 200.0 + 1000.0 * p, 300.0 + q[1] * 300.0, 0.0});
    }
  std::vector<double> channel, type(types.begin(), types.end());
  for (int i = 0; i < plates * channels_per_plate; ++i) channel.push_back(i + 1);
  c.extra.push_back(number_parameter("FORCE_PLATFORM", "USED", 2, {double(plates)}));
  c.extra.push_back(number_parameter("FORCE_PLATFORM", "TYPE", 2, type, {plates}));
  c.extra.push_back(number_parameter("FORCE_PLATFORM", "CORNERS", 4, corners, {3, 4, plates}));
  c.extra.push_back(number_parameter("FORCE_PLATFORM", "ORIGIN", 4, origin, {3, plates}));
  c.extra.push_back(
      number_parameter("FORCE_PLATFORM", "CHANNEL", 2, channel, {channels_per_plate, plates}));
  if (!cal.empty())
    c.extra.push_back(number_parameter("FORCE_PLATFORM", "CAL_MATRIX", 4, cal, {6, 6, plates}));
}

SyntheticC3d plate_file(int channels, const std::vector<std::string>& units) {
  SyntheticC3d c = markers_file(Processor::Intel, true);
  c.frames = 5;
  for (auto& p : c.points) p.resize(5);
  for (auto& r : c.residual) r.resize(5);
  c.analog_per_frame = 2;
  for (int ch = 0; ch < channels; ++ch) {
    c.analog_labels.push_back("C" + std::to_string(ch + 1));
    c.analog_units.push_back(units[ch]);
    c.analog_scale.push_back(1.0);
    c.analog_offset.push_back(0.0);
    c.analog_raw.emplace_back(10);
  }
  return c;
}

TEST(C3dFile, Type2PlateReadsLoadCornersAxesAndOrigin) {
  SyntheticC3d c = plate_file(6, {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
  add_plates(c, {2}, 6, {1.0, -2.0, -40.0});
  const double load[6] = {10, -20, 700, 35000, -12000, 800};  // N, N mm: on the plate
  for (int ch = 0; ch < 6; ++ch) c.analog_raw[ch].assign(10, load[ch]);
  const MotionCaptureTrial t = parse(c).trial;
  ASSERT_EQ(t.plates.size(), 1u);
  const ForcePlateRecord& p = t.plates[0];
  EXPECT_EQ(p.name, "FP1");
  EXPECT_FALSE(p.file_holds_reaction);
  EXPECT_DOUBLE_EQ(p.rate_hz, 240.0);
  EXPECT_TRUE(p.corners_m[0].isApprox(Eigen::Vector3d(0.0, 0.6, 0.0)));
  EXPECT_TRUE(p.surface_centre_m().isApprox(Eigen::Vector3d(0.2, 0.3, 0.0)));
  Eigen::Matrix3d expected_axes;
  expected_axes << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  EXPECT_LT((p.plate_to_lab - expected_axes).norm(), 1e-12);
  EXPECT_TRUE(p.origin_m.isApprox(Eigen::Vector3d(1e-3, -2e-3, -0.04)));
  EXPECT_TRUE(p.force_N[3].isApprox(Eigen::Vector3d(10, -20, 700)));
  EXPECT_TRUE(p.moment_Nm[3].isApprox(Eigen::Vector3d(35, -12, 0.8)));
  EXPECT_EQ(t.vertical_axis, 2);
}

TEST(C3dFile, ReactionStoredPlatesAreDetectedAndNegated) {
  SyntheticC3d c = plate_file(6, {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
  add_plates(c, {2}, 6, {0, 0, 0});
  const double reaction[6] = {-10, 20, -700, -35000, 12000, -800};
  for (int ch = 0; ch < 6; ++ch) c.analog_raw[ch].assign(10, reaction[ch]);
  const ForcePlateRecord p = parse(c).trial.plates[0];
  EXPECT_TRUE(p.file_holds_reaction);
  EXPECT_TRUE(p.force_N[0].isApprox(Eigen::Vector3d(10, -20, 700)));
  EXPECT_TRUE(p.moment_Nm[0].isApprox(Eigen::Vector3d(35, -12, 0.8)));
  C3dReadOptions as_is;
  as_is.plate_sign = PlateLoadSign::OnPlate;
  EXPECT_DOUBLE_EQ(parse_c3d(testing::write_c3d(c), "x.c3d", as_is).trial.plates[0].force_N[0].z(),
                   -700.0);
}

TEST(C3dFile, Type3KistlerChannelsGiveTheLoadAboutTheSensorPlaneCentre) {
  SyntheticC3d c = plate_file(8, std::vector<std::string>(8, "N"));
  const double a = 0.12, b = 0.2, az0 = -0.045;
  add_plates(c, {3}, 8, {a * 1e3, b * 1e3, az0 * 1e3});
  const double v[8] = {12, -4, 7, 9, 150, 210, 180, 160};  // fx12 fx34 fy14 fy23 fz1..fz4
  for (int ch = 0; ch < 8; ++ch) c.analog_raw[ch].assign(10, v[ch]);
  const ForcePlateRecord p = parse(c).trial.plates[0];
  // Independent: sum r_i x f_i over the four sensors at (+-a, +-b, 0), the shear pairs shared.
  const Eigen::Vector3d r[4] = {{a, b, 0}, {-a, b, 0}, {-a, -b, 0}, {a, -b, 0}};
  const Eigen::Vector3d f[4] = {{v[0] / 2, v[2] / 2, v[4]},
                                {v[0] / 2, v[3] / 2, v[5]},
                                {v[1] / 2, v[3] / 2, v[6]},
                                {v[1] / 2, v[2] / 2, v[7]}};
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    force += f[i];
    moment += r[i].cross(f[i]);
  }
  EXPECT_LT((p.force_N[0] - force).norm(), 1e-9);
  EXPECT_LT((p.moment_Nm[0] - moment).norm(), 1e-9);
  EXPECT_TRUE(p.origin_m.isApprox(Eigen::Vector3d(0, 0, az0)));
}

TEST(C3dFile, Type4AppliesTheCalibrationMatrixByColumns) {
  SyntheticC3d c = plate_file(6, std::vector<std::string>(6, "V"));
  Eigen::Matrix<double, 6, 6> cal;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) cal(i, j) = (i == j ? 500.0 : 0.0) + 3.0 * i - 2.0 * j + 1.0;
  std::vector<double> stored(cal.data(), cal.data() + 36);  // column order
  add_plates(c, {4}, 6, {0, 0, -30});
  c.extra.push_back(number_parameter("FORCE_PLATFORM", "CAL_MATRIX", 4, stored, {6, 6, 1}));
  Eigen::Matrix<double, 6, 1> volts;
  volts << 0.1, -0.2, 1.5, 0.05, -0.07, 0.01;
  for (int ch = 0; ch < 6; ++ch) c.analog_raw[ch].assign(10, volts[ch]);
  const ForcePlateRecord p = parse(c).trial.plates[0];
  Eigen::Matrix<double, 6, 1> volts_read;  // as the float file stores them
  for (int ch = 0; ch < 6; ++ch) volts_read[ch] = static_cast<float>(volts[ch]);
  const Eigen::Matrix<double, 6, 1> load = cal * volts_read;
  EXPECT_LT((p.force_N[2] - load.head<3>()).norm(), 1e-9);
  EXPECT_LT((p.moment_Nm[2] - load.tail<3>() * 1e-3).norm(), 1e-12);  // N mm -> N m
}

TEST(C3dFile, PlateChannelOutsideAnalogUsedIsRefused) {
  SyntheticC3d c = plate_file(6, {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
  add_plates(c, {2}, 6, {0, 0, 0});
  c.extra.push_back(number_parameter("FORCE_PLATFORM", "CHANNEL", 2, {1, 2, 3, 4, 5, 9}, {6, 1}));
  const std::string message = error_of(testing::write_c3d(c), "fp.c3d");
  EXPECT_NE(message.find("fp.c3d: 'FORCE_PLATFORM:CHANNEL'"), std::string::npos) << message;
  EXPECT_NE(message.find("analog channel 9"), std::string::npos) << message;
}

TEST(C3dFile, FrameCountConventionsBeyond65535) {
  SyntheticC3d c;
  c.float_data = false;
  c.frames = 70000;
  c.markers = {"M"};
  c.points.assign(1, std::vector<Eigen::Vector3d>(c.frames, Eigen::Vector3d(1, 2, 3)));
  c.residual.assign(1, std::vector<double>(c.frames, 0.0));
  c.point_frames_value = 65535;
  // (1) Vicon's TRIAL fields: two int16 words, low first.
  c.extra = {number_parameter("TRIAL", "ACTUAL_START_FIELD", 2, {1, 0}),
             number_parameter("TRIAL", "ACTUAL_END_FIELD", 2, {70000 - 65536, 1})};
  EXPECT_EQ(parse(c).trial.markers.frame_count(), 70000);
  // (2) C-Motion's POINT:LONG_FRAMES.
  c.extra = {number_parameter("POINT", "LONG_FRAMES", 4, {70000})};
  EXPECT_EQ(parse(c).trial.markers.frame_count(), 70000);
  // (3) POINT:FRAMES itself as a float.
  c.extra.clear();
  c.point_frames_type = 4;
  c.point_frames_value = 70000;
  EXPECT_EQ(parse(c).trial.markers.frame_count(), 70000);
  // Without any of them, 65535 is the count.
  c.point_frames_type = 2;
  c.point_frames_value = 65535;
  EXPECT_EQ(parse(c).trial.markers.frame_count(), 65535);
}

// Issue 16, found by fuzz_c3d: a float count of 5.9e20 was converted to long (undefined
// behaviour); counts stop at C3D's unsigned 32-bit frame numbers.
TEST(C3dFile, FloatCountBeyondThirtyTwoBitsIsRefused) {
  SyntheticC3d c = markers_file(Processor::Intel, true);
  c.point_frames_type = 4;
  c.point_frames_value = 5.8799e20;
  const std::string message = error_of(testing::write_c3d(c), "n.c3d");
  EXPECT_NE(message.find("n.c3d: 'POINT:FRAMES': is not a count"), std::string::npos) << message;
}

TEST(C3dFile, TruncatedFileIsRefusedNamingTheDataSection) {
  const std::string bytes = testing::write_c3d(markers_file(Processor::Intel, true));
  const std::string message = error_of(bytes.substr(0, bytes.size() - 100), "short.c3d");
  EXPECT_NE(message.find("short.c3d: 'data section': file truncated"), std::string::npos)
      << message;
  const std::string header_only = error_of(bytes.substr(0, 300), "tiny.c3d");
  EXPECT_NE(header_only.find("tiny.c3d: 'header': file truncated"), std::string::npos)
      << header_only;
}

// Issue 16, found by fuzz_c3d: a float file's word 4 of -1.7e38 was converted to long
// (undefined behaviour). Beyond 65535 it is refused; 32768-65535 has the 16-bit word's sign bit
// set, which integer files read as negative: a gap.
TEST(C3dFile, FloatWordFourOutsideSixteenBitsIsAGapOrRefused) {
  SyntheticC3d c = markers_file(Processor::Intel, true);
  c.camera_mask = 0x90;  // word 4 = 0x90xx: sign bit set
  const C3dContents signed_bit = parse(c);
  EXPECT_TRUE(std::isnan(signed_bit.trial.markers.positions[0][0].x()));
  EXPECT_TRUE(std::isnan(signed_bit.trial.markers.residuals[2][39]));

  // The last 4 bytes are the last frame's last point's word 4 (no analog data).
  std::string bytes = testing::write_c3d(markers_file(Processor::Intel, true));
  for (const float word : {1e30f, -1.7e38f}) {
    std::memcpy(&bytes[bytes.size() - 4], &word, 4);
    if (word > 0) {
      const std::string message = error_of(bytes, "w.c3d");
      EXPECT_NE(message.find("w.c3d: 'POINT data': frame 70, point 'LHeel': word 4 (residual and "
                             "camera mask) is 1e+30, not a 16-bit value"),
                std::string::npos)
          << message;
    } else {
      const C3dContents gap = parse_c3d(bytes, "w.c3d");
      EXPECT_TRUE(std::isnan(gap.trial.markers.positions[2][39].x()));
      EXPECT_FALSE(std::isnan(gap.trial.markers.positions[2][38].x()));
    }
  }
}

TEST(C3dFile, WrongParameterBlockPointerIsRefused) {
  std::string bytes = testing::write_c3d(markers_file(Processor::Intel, true));
  bytes[0] = 4;  // points into the data section
  const std::string message = error_of(bytes, "ptr.c3d");
  EXPECT_NE(message.find("ptr.c3d:"), std::string::npos) << message;
  EXPECT_NE(message.find("header byte 1"), std::string::npos) << message;
  bytes[0] = 1;
  EXPECT_NE(error_of(bytes, "ptr.c3d").find("'parameter-block pointer (header byte 1)'"),
            std::string::npos);
  bytes[0] = 120;  // past the end
  EXPECT_NE(error_of(bytes, "ptr.c3d").find("past the end of the file"), std::string::npos);
}

TEST(C3dFile, BadProcessorByteIsRefused) {
  std::string bytes = testing::write_c3d(markers_file(Processor::Intel, true));
  bytes[512 + 3] = 83;
  const std::string message = error_of(bytes, "cpu.c3d");
  EXPECT_NE(message.find("cpu.c3d: 'processor type (parameter byte 4)': is 83"), std::string::npos)
      << message;
}

TEST(C3dFile, MissingPointGroupIsRefused) {
  SyntheticC3d c = markers_file(Processor::Intel, true);
  std::string bytes = testing::write_c3d(c);
  // Rename the group POINT (the first record after the 4-byte parameter header).
  ASSERT_EQ(bytes.substr(512 + 6, 5), "POINT");
  bytes.replace(512 + 6, 5, "PIONT");
  const std::string message = error_of(bytes, "nopoint.c3d");
  EXPECT_NE(message.find("nopoint.c3d: 'POINT': parameter group missing"), std::string::npos)
      << message;
}

TEST(C3dFile, NotAC3dFileIsRefused) {
  std::string bytes(2048, 'x');
  EXPECT_NE(error_of(bytes, "text.c3d").find("not a C3D file"), std::string::npos);
}

// The real Grand Challenge trials (bundled under data/trials/grand_challenge_jw).
TEST(C3dGrandChallenge, GaitTrialReads) {
  const C3dContents c = read_c3d_file(kShared + "jw_ngait_og3.c3d");
  const MotionCaptureTrial& t = c.trial;
  EXPECT_EQ(c.format.processor, C3dProcessor::Intel);
  EXPECT_TRUE(c.format.float_data);
  EXPECT_EQ(t.markers.names.size(), 56u);
  EXPECT_DOUBLE_EQ(t.markers.rate_hz, 120.0);
  EXPECT_EQ(t.markers.first_frame, 218);
  EXPECT_EQ(t.markers.frame_count(), 508 - 218 + 1);
  EXPECT_DOUBLE_EQ(t.markers.time(0), 217.0 / 120.0);
  EXPECT_GE(t.markers.index("RThighSuperior"), 0);
  EXPECT_GE(t.markers.index("RShankLateral"), 0);
  ASSERT_EQ(t.plates.size(), 3u);
  for (const ForcePlateRecord& p : t.plates) {
    EXPECT_EQ(p.type, 2);
    EXPECT_DOUBLE_EQ(p.rate_hz, 1200.0);
    EXPECT_EQ(p.sample_count(), t.markers.frame_count() * 10);
    EXPECT_TRUE(p.file_holds_reaction);  // Vicon Nexus stores the reaction
  }
  EXPECT_EQ(t.vertical_axis, 2);
  EXPECT_EQ(t.analog.names.size(), 36u);
}

TEST(C3dGrandChallenge, StairTrialReads) {
  const MotionCaptureTrial t = read_c3d(kShared + "jw_stairupf1.c3d");
  EXPECT_EQ(t.markers.names.size(), 55u);
  EXPECT_GE(t.markers.index("RShankLateral"), 0);  // Vicon's "JW:" prefix removed
  C3dReadOptions keep;
  keep.strip_subject_prefixes = false;
  EXPECT_GE(read_c3d(kShared + "jw_stairupf1.c3d", keep).markers.index("JW:RShankLateral"), 0);
  EXPECT_DOUBLE_EQ(t.markers.rate_hz, 120.0);
  ASSERT_EQ(t.plates.size(), 3u);
  for (const ForcePlateRecord& p : t.plates) EXPECT_DOUBLE_EQ(p.rate_hz, 1200.0);
}

// Mid-stance of gait: the vertical reaction is near body weight (66.7 kg), the COP under the foot.
TEST(C3dGrandChallenge, GaitGroundReactionIsNearBodyWeightInSingleStance) {
  MotionCaptureTrial t = read_c3d(kShared + "jw_ngait_og3.c3d");
  condition_trial(t, ConditioningOptions{});
  const double body_weight = 66.7 * 9.80665;
  int stances = 0;
  for (const GroundReactionSeries& s : t.ground_reactions)
    for (const Stance& stance : find_stances(s, 0.3)) {
      // Mean vertical force over the middle fifth of the stance: between the two peaks.
      const int n = stance.last_sample - stance.first_sample + 1;
      double sum = 0.0, peak = 0.0;
      int count = 0;
      for (int k = stance.first_sample; k <= stance.last_sample; ++k) {
        peak = std::max(peak, s.force_N[k].z());
        if (k >= stance.first_sample + 2 * n / 5 && k < stance.first_sample + 3 * n / 5) {
          sum += s.force_N[k].z();
          ++count;
        }
      }
      ++stances;
      EXPECT_GT(sum / count, 0.6 * body_weight) << s.name;
      EXPECT_LT(sum / count, 1.0 * body_weight) << s.name;
      EXPECT_GT(peak, 1.0 * body_weight) << s.name;
      EXPECT_LT(peak, 1.4 * body_weight) << s.name;
    }
  EXPECT_GE(stances, 2);
}

}  // namespace
}  // namespace jointload::kin
