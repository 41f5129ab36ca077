// `jointload etibia` and `jointload trial` end to end on the bundled Grand Challenge files; bad
// input gives one line naming the file, status 1 and no output file.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

const std::string kTrials = std::string(JOINTLOAD_SOURCE_DIR) + "/data/trials/grand_challenge_jw/";

class EtibiaCli : public CliTest {
 protected:
  EtibiaCli() : CliTest("etibia ") {}
};

class TrialCli : public CliTest {
 protected:
  TrialCli() : CliTest("trial ") {}
};

TEST_F(EtibiaCli, ConvertsTheBundledGaitForcesAsBundled) {
  const auto out = dir_ / "gait_N.csv";
  const CommandResult r = run(kTrials + "original/jw_ngait_og3_knee_forces.csv -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text_file(out.string()),
            read_text_file(kTrials + "jw_ngait_og3_knee_forces_N.csv"));
  const Table t = read_csv(out.string());
  EXPECT_EQ(t.columns, (std::vector<std::string>{"time_s", "total_N", "medial_N", "lateral_N"}));
  EXPECT_EQ(t.rows(), 291u);
  // Peak total near 2.45 body weights (66.7 kg).
  double peak = 0.0;
  for (double v : t.numbers("total_N")) peak = std::max(peak, v);
  EXPECT_NEAR(peak / (66.7 * 9.80665), 2.45, 0.01);
}

TEST_F(EtibiaCli, BadFileIsOneLineAndWritesNothing) {
  const auto in = write("bad.csv", "Time(sec),PM,AM,AL,PL\r1,2,x,4,5\r");
  const auto out = dir_ / "out.csv";
  expect_one_line_error(in.string() + " -o " + out.string(), "bad.csv:2: 'AM'");
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST_F(TrialCli, DescribesTheGaitTrial) {
  const CommandResult r = run(kTrials + "jw_ngait_og3.c3d");
  ASSERT_EQ(r.status, 0) << r.err;
  const YAML::Node y = YAML::Load(r.out);
  EXPECT_EQ(y["markers"]["count"].as<int>(), 56);
  EXPECT_EQ(y["markers"]["rate_hz"].as<double>(), 120.0);
  EXPECT_EQ(y["markers"]["list"][0]["name"].as<std::string>(), "Sternum");
  EXPECT_EQ(y["force_plates"].size(), 3u);
  EXPECT_EQ(y["force_plates"][0]["type"].as<int>(), 2);
  EXPECT_EQ(y["force_plates"][0]["corners_m"].size(), 4u);
  EXPECT_EQ(y["vertical_axis"].as<std::string>(), "z");
  EXPECT_NEAR(y["time"]["start_s"].as<double>(), 217.0 / 120.0, 1e-6);
}

TEST_F(TrialCli, TruncatedC3dIsOneLine) {
  const std::string bytes = read_binary_file(kTrials + "jw_ngait_og3.c3d");
  const auto cut = write("cut.c3d", bytes.substr(0, 20000));
  expect_one_line_error(cut.string(), "cut.c3d: 'data section': file truncated");
  expect_one_line_error((dir_ / "none.xyz").string(), "none.xyz");
}

}  // namespace
}  // namespace jointload
