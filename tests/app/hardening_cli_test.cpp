// Issue 16 end to end on the built binary: inputs read by their real-world rules, non-finite
// results refused, every failure one line, one spelling per option.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/output.hpp"
#include "common/table.hpp"
#include "kinematics_input/opensim_storage.hpp"
#include "stats/group_comparison.hpp"
#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(JOINTLOAD_SOURCE_DIR) + "/tests/kinematics_input/data/";

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// registration_9.csv re-expressed as an OpenSim version-0 .mot (no version or inDegrees line: SIMM
// motion files are in degrees).
std::string version_zero_mot() {
  const Table csv = read_csv(kData + "registration_9.csv");
  std::string out = "deep knee bend\nnRows=9\nnColumns=14\nendheader\ntime";
  for (const char* name : kin::required_registration_columns()) out += std::string("\t") + name;
  out += "\n";
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    out += csv.text(r, csv.require_column("time_s"));
    for (const char* name : kin::required_registration_columns())
      out += "\t" + csv.text(r, csv.require_column(name));
    out += "\n";
  }
  return out;
}

class HardeningCli : public CliTest {};

TEST_F(HardeningCli, VersionZeroMotIsReadInDegrees) {
  // Before: read as radians, flexion to 6875 deg (120 rad), exit 0.
  const fs::path mot = write("bend.mot", version_zero_mot());
  const fs::path out = dir_ / "fitted.yaml";
  const CommandResult r = run("fit " + quoted(mot) + " -o " + quoted(out) + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // --quiet
  const YAML::Node y = YAML::LoadFile(out.string());
  EXPECT_EQ(y["flexion_range_deg"][1].as<double>(), 120.0);
}

TEST_F(HardeningCli, IkMotThroughACoordinateMap) {
  const fs::path out = dir_ / "fitted.yaml";
  const CommandResult r = run("fit " + kData + "ik_knee_bend.mot --coordinate-map " + kData +
                              "ik_coordinate_map.yaml -o " + quoted(out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(YAML::LoadFile(out.string())["flexion_range_deg"][1].as<double>(), 120.0);
  // Without the map the built-in one takes knee_angle_r as flexion and explains the sign.
  expect_one_line_error("fit " + kData + "ik_knee_bend.mot -o " + quoted(out),
                        "knee flexion negative: give a coordinate map");
}

TEST_F(HardeningCli, StorageHeaderCountsAreChecked) {
  std::string text = version_zero_mot();
  text.replace(text.find("nRows=9"), 7, "nRows=1e308");
  expect_one_line_error("fit " + quoted(write("huge.mot", text)) + " -o " + quoted(dir_ / "x.yaml"),
                        "huge.mot:2: 'nRows': '1e308' is not a whole number");
  text = version_zero_mot();
  text.replace(text.find("nColumns=14"), 11, "nColumns=13");
  expect_one_line_error("fit " + quoted(write("cols.mot", text)) + " -o " + quoted(dir_ / "x.yaml"),
                        "'nColumns': header says 13 columns, the label line has 14");
  EXPECT_FALSE(fs::exists(dir_ / "x.yaml"));
}

TEST_F(HardeningCli, CsvDialectsOfOneTableFitAlike) {
  // CR-only line ends (as the Grand Challenge files), a byte-order mark, semicolons, quotes.
  std::string csv = read_text_file(kData + "registration_9.csv");
  std::string cr = csv, semicolon = csv;
  for (char& c : cr)
    if (c == '\n') c = '\r';
  for (char& c : semicolon)
    if (c == ',') c = ';';
  const std::string bom = "\xEF\xBB\xBF" + csv;
  std::string quoted_header = csv;
  quoted_header.replace(quoted_header.find("flexion_deg,"), 12, "\"flexion_deg\",");
  std::string reference;
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"plain.csv", csv},
                                   {"cr.csv", cr},
                                   {"semicolon.csv", semicolon},
                                   {"bom.csv", bom},
                                   {"quoted.csv", quoted_header}}) {
    const fs::path out = dir_ / (name + ".yaml");
    const CommandResult r = run("fit " + quoted(write(name, text)) + " -o " + quoted(out) + " -q");
    ASSERT_EQ(r.status, 0) << name << ": " << r.err;
    std::string fitted = read_text_file(out.string());
    fitted.erase(0, fitted.find("options:"));  // the source line names the file
    if (reference.empty()) reference = fitted;
    EXPECT_EQ(fitted, reference) << name;
  }
}

TEST_F(HardeningCli, DuplicateColumnsAreRefused) {
  std::string csv = read_text_file(kData + "registration_9.csv");
  csv.replace(csv.find("patella_tilt_deg"), 16, "femur_pos_x_mm");
  expect_one_line_error("fit " + quoted(write("dup.csv", csv)) + " -o " + quoted(dir_ / "x.yaml"),
                        "'femur_pos_x_mm': column name appears twice (columns 7 and 13)");
}

TEST_F(HardeningCli, BinaryAndEndlessInputsStopAtOnce) {
  // Before: /dev/zero grew to 2 GB before failing.
  expect_one_line_error("stats /dev/zero", "/dev/zero: not a text file (NUL byte at offset 0)");
  expect_one_line_error("fit /dev/zero -o " + quoted(dir_ / "x.yaml"),
                        "/dev/zero: not a text file");
}

TEST_F(HardeningCli, FitWithNonFiniteCoefficientsIsAnErrorNamingTheChannel) {
  // Flexion steps of 1e-300 deg: before, `fit` wrote inf/-nan into the YAML with exit 0.
  std::string csv = std::string(kin::required_registration_columns()[0]);
  for (std::size_t c = 1; c < kin::required_registration_columns().size(); ++c)
    csv += std::string(",") + kin::required_registration_columns()[c];
  csv += "\n";
  for (int i = 0; i < 9; ++i)
    csv += std::to_string(i) + "e-300,1,2,3,4,5,6,7,8,9,10,11,1" + std::to_string(i) + "\n";
  const fs::path out = dir_ / "never.yaml";
  expect_one_line_error("fit " + quoted(write("tiny.csv", csv)) + " -o " + quoted(out),
                        "fit of 'tibia_rot_n1_deg' (flexion_deg spans 8e-300 deg)");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(HardeningCli, CeresLogsNothingOfItsOwn) {
  // Before: glog printed "WARNING: Logging before InitGoogleLogging()" and a covariance line.
  expect_one_line_error("fit " + kData + "registration_9.csv -o " + quoted(dir_ / "x.yaml") +
                            " --robust huber:1e-300",
                        "fit failed");
}

TEST_F(HardeningCli, StatsRefusesUndefinedTestsAndKeepsFullPrecision) {
  const fs::path equal = write("equal.csv", "group,value\na,1\na,1\nb,1\nb,1\n");
  expect_one_line_error("stats " + quoted(equal), "equal.csv: undefined for these data");
  expect_one_line_error("stats --summary a:1,0,5 --summary b:2,0,5",
                        "Student t-test, Welch t-test: both groups have sd 0");
  const std::string text = "group,value\nn,1.0\nt,2.6\nn,1.3\nn,1.7\nt,4.5\nt,2.1\n";
  const CommandResult r = run("stats " + quoted(write("two.csv", text)));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find(".nan"), std::string::npos);
  const stats::GroupComparison expected = stats::compare_groups(
      stats::group_table_values(parse_csv(text, "two.csv"), "group", "value"));
  const YAML::Node y = YAML::Load(r.out);  // before: 4 significant digits by default
  EXPECT_EQ(y["welch_p"].as<double>(), expected.two_groups->welch.p);
  EXPECT_EQ(y["groups"]["t"]["sd"].as<double>(), expected.groups[1].sd);
  const CommandResult rounded = run("stats " + quoted(dir_ / "two.csv") + " --digits 3");
  EXPECT_NE(rounded.out.find("welch_t: -2.28\n"), std::string::npos) << rounded.out;
  // -o writes the same YAML to a file.
  const CommandResult to_file =
      run("stats " + quoted(dir_ / "two.csv") + " -o " + quoted(dir_ / "s.yaml") + " -q");
  ASSERT_EQ(to_file.status, 0) << to_file.err;
  EXPECT_TRUE(to_file.out.empty());
  EXPECT_EQ(read_text_file((dir_ / "s.yaml").string()), r.out);
}

TEST_F(HardeningCli, UnknownCommandNamesTheClosestOne) {
  expect_one_line_error("invrse",
                        "unknown command 'invrse' (did you mean 'inverse'?); run "
                        "'jointload --help'");
  expect_one_line_error("frobnicate", "unknown command 'frobnicate'; run 'jointload --help'");
  expect_one_line_error("", "no command given; run 'jointload --help'");
  EXPECT_EQ(run("--help").status, 0);
}

TEST_F(HardeningCli, FilesystemErrorsAreOneLineNamingThePaths) {
  fs::create_directories(dir_ / "folder.yaml");
  expect_one_line_error("fit " + kData + "registration_9.csv -q -o " + quoted(dir_ / "folder.yaml"),
                        (dir_ / "folder.yaml").string() + ": cannot rename");
}

#if defined(__SANITIZE_ADDRESS__)
#define JOINTLOAD_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define JOINTLOAD_UNDER_ASAN 1
#endif
#endif

TEST_F(HardeningCli, OutOfMemoryIsOneLineNamingTheFile) {
#ifdef JOINTLOAD_UNDER_ASAN
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit allows";
#else
  {
    std::ofstream big(dir_ / "big.csv");
    big << "group,value\n";
    for (int i = 0; i < 1500000; ++i) big << "a,1.5\nb,2.5\n";
  }
  const std::string command = "ulimit -v 150000; '" + std::string(JOINTLOAD_BINARY) + "' stats " +
                              quoted(dir_ / "big.csv") + " > /dev/null 2> " +
                              quoted(dir_ / "err.txt");
  const int raw = std::system(command.c_str());
  EXPECT_EQ(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 1);
  const std::string err = read_text_file((dir_ / "err.txt").string());
  EXPECT_EQ(err.rfind("jointload: error: " + (dir_ / "big.csv").string() + ": out of memory", 0),
            0u)
      << err;  // before: "jointload: error: std::bad_alloc"
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
#endif
}

TEST_F(HardeningCli, EveryCommandSpellsOutputAndQuietAlikeAndNamesFormats) {
  for (const char* command : {"inverse", "fit", "fit-surface", "forward", "stats", "study compare",
                              "study rollback", "study sample", "study sensitivity"}) {
    const CommandResult r = run(std::string(command) + " --help");
    ASSERT_EQ(r.status, 0) << command;
    EXPECT_NE(r.out.find("-o,--output"), std::string::npos) << command << "\n" << r.out;
    EXPECT_NE(r.out.find("-q,--quiet"), std::string::npos) << command << "\n" << r.out;
    EXPECT_EQ(r.out.find(".hpp"), std::string::npos) << command << "\n" << r.out;
  }
  expect_one_line_error("forward --out " + quoted(dir_ / "f"), "--out");  // the old spelling
}

TEST_F(HardeningCli, ASubjectNameCannotSplitTheStorageHeader) {
  const fs::path subject =
      write("evil.yaml",
            "name: \"evil\\nendheader\\nx\"\ngroup: normal\nside: right\nfacing: left\n"
            "fluoroscope_rotation_deg: 0\nbody_weight_N: 757\nmax_flexion_deg: 120\n"
            "cruciates: {acl: true, pcl: true}\nregistration: " +
                (fs::path(JOINTLOAD_SOURCE_DIR) / "data/subjects/sample_normal_registration.csv")
                    .string() +
                "\n");
  const CommandResult r =
      run("inverse " + quoted(subject) + " -o " + quoted(dir_ / "run") + " --frames 5 -q");
  ASSERT_EQ(r.status, 0) << r.err;
  const kin::StorageTable sto = kin::read_storage((dir_ / "run" / "loads.sto").string());
  const Table csv = read_csv((dir_ / "run" / "loads.csv").string());
  EXPECT_EQ(sto.columns.size(), csv.columns.size());
  EXPECT_EQ(sto.rows.size(), 5u);
  EXPECT_EQ(sto.name, "jointload inverse evil endheader x");
}

}  // namespace
}  // namespace jointload
