// Issue 16: result files and result folders are private until committed, never follow a symlink,
// never overwrite an input, and an interrupted run (SIGINT, SIGTERM) leaves nothing new behind.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "common/error.hpp"
#include "common/interrupt_cleanup.hpp"
#include "common/output.hpp"
#include "common/output_folder.hpp"
#include "tests/common/scratch_folder.hpp"

namespace jointload {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return testing::scratch_folder("atomic_output", name); }
using testing::entries;
using testing::read;
using testing::write;

NumericTable small_table() {
  NumericTable t{{"t_s", "x_m"}, {}};
  t.add_row({0.0, 1.5});
  return t;
}

TEST(AtomicFile, ASymlinkAtTheOldFixedTemporaryNameIsNotFollowed) {
  const fs::path root = scratch("symlink_partial");
  write(root / "victim.txt", "precious");
  fs::create_symlink(root / "victim.txt", root / "loads.csv.partial");
  write_csv(root / "loads.csv", small_table());
  EXPECT_EQ(read(root / "victim.txt"), "precious");
  EXPECT_EQ(read(root / "loads.csv"), "t_s,x_m\n0,1.5\n");
  fs::remove_all(root);
}

TEST(AtomicFile, ASymlinkAtTheDestinationIsReplacedNotWrittenThrough) {
  const fs::path root = scratch("symlink_destination");
  write(root / "victim.txt", "precious");
  fs::create_symlink(root / "victim.txt", root / "loads.csv");
  write_csv(root / "loads.csv", small_table());
  EXPECT_EQ(read(root / "victim.txt"), "precious");
  EXPECT_FALSE(fs::is_symlink(fs::symlink_status(root / "loads.csv")));
  fs::remove_all(root);
}

TEST(AtomicFile, NothingIsLeftWhenNotCommittedAndTheModeIsAnOrdinaryFiles) {
  const fs::path root = scratch("uncommitted");
  {
    AtomicFile f(root / "never.csv");
    f.stream() << "half";
  }
  EXPECT_EQ(entries(root), 0);
  write_csv(root / "a.csv", small_table());
  const fs::perms p = fs::status(root / "a.csv").permissions();
  EXPECT_NE(p & fs::perms::owner_read, fs::perms::none);
  EXPECT_NE(p & fs::perms::owner_write, fs::perms::none);
  fs::remove_all(root);
}

TEST(AtomicFile, ATemporaryOfADeadProcessIsRemovedByTheNextWrite) {
  const fs::path root = scratch("stale");
  // pid 2^22 + 1 is above Linux's pid_max limit, so no such process exists.
  write(root / ".a.csv.jointload-4194305-abcdef", "left by a killed run");
  write(root / ".a.csv.jointload-1-abcdef", "pid 1 is alive: kept");
  write_csv(root / "a.csv", small_table());
  EXPECT_FALSE(fs::exists(root / ".a.csv.jointload-4194305-abcdef"));
  EXPECT_TRUE(fs::exists(root / ".a.csv.jointload-1-abcdef"));
  fs::remove_all(root);
}

TEST(OutputFolder, ACommittedFolderHasAnOrdinaryFoldersMode) {
  const fs::path root = scratch("folder_mode");
  {
    OutputFolder out(root / "results");
    write(out.path("a.csv"), "1\n");
    out.commit();
  }
  const fs::perms p = fs::status(root / "results").permissions();
  EXPECT_NE(p & fs::perms::owner_all, fs::perms::none);
  // The staging folder is 0700 (mkdtemp); a committed set must be readable as any folder the
  // user creates (umask 022 here: group and others may read and enter it).
  const mode_t mask = ::umask(022);
  ::umask(mask);
  if ((mask & 055) == 0) {
    EXPECT_NE(p & fs::perms::others_read, fs::perms::none);
  }
  fs::remove_all(root);
}

TEST(RefuseOutputOverInput, SamePathHardLinkAndSymlinkAreRefused) {
  const fs::path root = scratch("over_input");
  write(root / "X.csv", "flexion_deg\n1\n");
  fs::create_hard_link(root / "X.csv", root / "hard.csv");
  fs::create_symlink(root / "X.csv", root / "soft.csv");
  EXPECT_THROW(refuse_output_over_input(root / "X.csv", root / "X.csv"), InputError);
  EXPECT_THROW(refuse_output_over_input(root / "sub/../X.csv", root / "X.csv"), InputError);
  EXPECT_THROW(refuse_output_over_input(root / "hard.csv", root / "X.csv"), InputError);
  EXPECT_THROW(refuse_output_over_input(root / "soft.csv", root / "X.csv"), InputError);
  EXPECT_NO_THROW(refuse_output_over_input(root / "Y.yaml", root / "X.csv"));
  try {
    refuse_output_over_input(root / "X.csv", root / "X.csv");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'-o'"), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

// A child process stages a result set (a folder and a single file), then receives `signal_number`
// while the set is incomplete. Returns the child's wait status.
int interrupted_child(const fs::path& root, int signal_number) {
  const pid_t child = ::fork();
  if (child == 0) {
    install_interrupt_cleanup();
    try {
      OutputFolder out(root / "results");
      write(out.path("loads.csv"), "new, incomplete\n");
      AtomicFile single(root / "fitted.yaml");
      single.stream() << "half" << std::flush;
      ::kill(::getpid(), signal_number);
      std::this_thread::sleep_for(std::chrono::seconds(10));
    } catch (...) {
    }
    ::_exit(3);  // the signal did not end the process
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return status;
}

TEST(InterruptCleanup, AnInterruptedRunLeavesThePreviousSetAndNothingNew) {
  for (const int signal_number : {SIGTERM, SIGINT}) {
    const fs::path root = scratch("interrupt_" + std::to_string(signal_number));
    {
      OutputFolder first(root / "results");
      write(first.path("loads.csv"), "previous complete set\n");
      first.commit();
    }
    write(root / "fitted.yaml", "previous fit\n");
    const int status = interrupted_child(root, signal_number);
    ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << status;
    EXPECT_EQ(WTERMSIG(status), signal_number);
    EXPECT_EQ(read(root / "results" / "loads.csv"), "previous complete set\n");
    EXPECT_EQ(read(root / "fitted.yaml"), "previous fit\n");
    EXPECT_EQ(entries(root), 2) << "a staging folder or temporary file was left";
    fs::remove_all(root);
  }
}

TEST(InterruptCleanup, AnInterruptedFirstRunLeavesNothing) {
  const fs::path root = scratch("interrupt_first");
  const int status = interrupted_child(root, SIGTERM);
  ASSERT_TRUE(WIFSIGNALED(status)) << "exit status " << status;
  EXPECT_EQ(entries(root), 0);
  fs::remove_all(root);
}

}  // namespace
}  // namespace jointload
