// data_dir()'s order (common/data_folder.hpp): $JOINTLOAD_DATA, then the installed folder a
// consumer of an installed tree registers, then (in a build tree) the source tree's data/. The
// installed layouts themselves are checked end to end by the install_consumer test.
#include "common/data_folder.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace jointload {
namespace {

namespace fs = std::filesystem;

// Sets or clears $JOINTLOAD_DATA for one test, restoring it afterwards.
class DataVariable {
 public:
  explicit DataVariable(const char* value) {
    if (const char* old = std::getenv("JOINTLOAD_DATA")) saved_ = old, had_ = true;
    if (value)
      ::setenv("JOINTLOAD_DATA", value, 1);
    else
      ::unsetenv("JOINTLOAD_DATA");
  }
  ~DataVariable() {
    if (had_)
      ::setenv("JOINTLOAD_DATA", saved_.c_str(), 1);
    else
      ::unsetenv("JOINTLOAD_DATA");
  }
  DataVariable(const DataVariable&) = delete;
  DataVariable& operator=(const DataVariable&) = delete;

 private:
  std::string saved_;
  bool had_ = false;
};

TEST(DataFolder, BuildTreeReadsTheSourceTreesData) {
  const DataVariable unset(nullptr);
  EXPECT_EQ(fs::weakly_canonical(data_dir()), fs::weakly_canonical(JOINTLOAD_SOURCE_DIR "/data"));
  EXPECT_TRUE(fs::is_regular_file(data_dir() / "models" / "outten2005_knee.yaml"));
}

TEST(DataFolder, EnvironmentVariableOverrides) {
  const DataVariable set("/elsewhere/data");
  EXPECT_EQ(data_dir(), fs::path("/elsewhere/data"));
}

TEST(DataFolder, EmptyEnvironmentVariableIsIgnored) {
  const DataVariable empty("");
  EXPECT_EQ(fs::weakly_canonical(data_dir()), fs::weakly_canonical(JOINTLOAD_SOURCE_DIR "/data"));
}

// In a child process: a registration lasts for the process.
TEST(DataFolder, RegisteredInstalledFolderComesAfterTheVariableBeforeTheSourceTree) {
  EXPECT_EXIT(
      {
        ::unsetenv("JOINTLOAD_DATA");
        register_installed_data_dir("/prefix/share/jointload/data");
        register_installed_data_dir("/second/ignored");  // the first registration wins
        const bool registered = data_dir() == fs::path("/prefix/share/jointload/data");
        ::setenv("JOINTLOAD_DATA", "/override", 1);
        const bool overridden = data_dir() == fs::path("/override");
        std::exit(registered && overridden ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace jointload
