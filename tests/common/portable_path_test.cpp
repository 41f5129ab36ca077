// Result files name their inputs without the machine's absolute paths (common/portable_path.hpp).
#include "common/portable_path.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/output.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

TEST(PortablePath, BundledDataIsNamedFromTheDataFolder) {
  EXPECT_EQ(portable_path(data_dir() / "forward" / "default_case.yaml"),
            "data/forward/default_case.yaml");
}

TEST(PortablePath, FileUnderTheWorkingFolderIsRelativeAndAnyOtherByItsName) {
  const fs::path saved = fs::current_path();
  const fs::path root =
      fs::temp_directory_path() / ("jointload_portable_" + std::to_string(::getpid()));
  fs::create_directories(root / "work" / "inputs");
  fs::create_directories(root / "elsewhere");
  std::ofstream(root / "work" / "inputs" / "subject.yaml") << "x";
  std::ofstream(root / "elsewhere" / "case.yaml") << "x";
  fs::current_path(root / "work");
  const std::string local = portable_path(root / "work" / "inputs" / "subject.yaml");
  const std::string other = portable_path(root / "elsewhere" / "case.yaml");
  const std::string relative = portable_path("inputs/subject.yaml");
  fs::current_path(saved);
  fs::remove_all(root);
  EXPECT_EQ(local, "inputs/subject.yaml");
  EXPECT_EQ(other, "case.yaml");
  EXPECT_EQ(relative, "inputs/subject.yaml");
}

}  // namespace
}  // namespace jointload
