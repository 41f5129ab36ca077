// `jointload elbow` end to end: bad input gives one line naming the problem and no output folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "tests/app/cli_test_fixture.hpp"

namespace jointload {
namespace {

class ElbowCli : public CliTest {
 protected:
  ElbowCli() : CliTest("elbow ") {}
};

TEST_F(ElbowCli, BadInputIsOneLineAndWritesNothing) {
  const std::string out = (dir_ / "out").string();
  expect_one_line_error("--specimen 4 -o '" + out + "'", "specimen");
  std::ifstream in(std::string(JOINTLOAD_SOURCE_DIR) + "/data/models/elbow_rahman2013.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "clearance_mm: 0.1}", to = "clearance_mm: -0.1}";
  text.replace(text.find(from), from.size(), to);
  const auto model = write("elbow.yaml", text);
  expect_one_line_error("'" + model.string() + "' -o '" + out + "'", "clearance_mm");
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace jointload
