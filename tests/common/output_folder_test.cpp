#include "common/output_folder.hpp"
#include "tests/common/scratch_folder.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "common/error.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return testing::scratch_folder("output_folder", name); }
using testing::entries;
using testing::read;
using testing::write;

TEST(OutputFolder, NewFolderAppearsOnlyOnCommit) {
  const fs::path root = scratch("new");
  const fs::path out = root / "results";
  {
    OutputFolder folder(out);
    write(folder.path("a.csv"), "1\n");
    EXPECT_FALSE(fs::exists(out));
    folder.commit();
  }
  EXPECT_EQ(read(out / "a.csv"), "1\n");
  EXPECT_TRUE(fs::exists(out / kRunMarkerFile));
  EXPECT_EQ(entries(root), 1);  // no staging folder left
}

TEST(OutputFolder, ReplacesAnEarlierRunWholeSoStaleFilesGo) {
  const fs::path root = scratch("replace");
  const fs::path out = root / "results";
  {
    OutputFolder first(out);
    write(first.path("a.csv"), "first\n");
    write(first.path("figure.png"), "old figure\n");
    first.commit();
  }
  {
    OutputFolder second(out);
    write(second.path("a.csv"), "second\n");
    second.commit();
  }
  EXPECT_EQ(read(out / "a.csv"), "second\n");
  EXPECT_FALSE(fs::exists(out / "figure.png"));
  EXPECT_EQ(entries(root), 1);
}

TEST(OutputFolder, AFailedRunLeavesThePreviousSetUntouched) {
  const fs::path root = scratch("failed");
  const fs::path out = root / "results";
  {
    OutputFolder first(out);
    write(first.path("a.csv"), "first\n");
    first.commit();
  }
  {
    OutputFolder second(out);
    write(second.path("a.csv"), "half");
  }  // no commit: an exception unwound the run
  EXPECT_EQ(read(out / "a.csv"), "first\n");
  EXPECT_EQ(entries(root), 1);
}

TEST(OutputFolder, RefusesAFolderThatIsNotAJointloadRun) {
  const fs::path root = scratch("foreign");
  write(root / "thesis.docx", "precious");
  EXPECT_THROW(OutputFolder folder(root), InputError);
  EXPECT_EQ(read(root / "thesis.docx"), "precious");
}

TEST(OutputFolder, RefusesAnInputInsideTheDestination) {
  const fs::path root = scratch("input");
  const fs::path out = root / "results";
  {
    OutputFolder first(out);
    write(first.path("loads.csv"), "x\n");
    first.commit();
  }
  OutputFolder second(out);
  EXPECT_THROW(second.protect_input(out / "loads.csv"), InputError);
  EXPECT_NO_THROW(second.protect_input(root / "elsewhere.csv"));
}

}  // namespace
}  // namespace jointload
