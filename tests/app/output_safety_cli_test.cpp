// Issue 16, end to end: every command that writes stages its output and puts it in place whole,
// refuses an output that is one of its inputs, and a run interrupted by SIGINT or SIGTERM leaves
// the previous complete set or nothing new (SIGKILL: the next run removes what was left).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include "tests/app/cli_test_fixture.hpp"

extern char** environ;

namespace jointload {
namespace {

namespace fs = std::filesystem;

class OutputSafetyCli : public CliTest {
 protected:
  fs::path data(const std::string& relative) const {
    return fs::path(JOINTLOAD_SOURCE_DIR) / "data" / relative;
  }
  // An earlier jointload results folder (it carries the run marker) holding `files`.
  fs::path earlier_run(const std::string& name) const {
    const fs::path folder = dir_ / name;
    fs::create_directories(folder);
    std::ofstream(folder / ".jointload-run") << "earlier run\n";
    std::ofstream(folder / "stale_figure.png") << "from an earlier run\n";
    return folder;
  }
  // Names in `folder` that are staging folders or temporaries of any run.
  static std::vector<std::string> temporaries(const fs::path& folder) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      if (name.find(".jointload-") != std::string::npos && name != ".jointload-run")
        names.push_back(name);
    }
    return names;
  }
  // Refused with one line naming `fragment`, and `input` still holds `text`.
  void expect_input_kept(const std::string& arguments, const fs::path& input,
                         const std::string& text, const std::string& fragment) const {
    expect_one_line_error(arguments, fragment);
    EXPECT_EQ(read_text_file(input.string()), text) << arguments;
  }
};

TEST_F(OutputSafetyCli, FitRefusesToWriteOverItsRegistrationTable) {
  const fs::path table = dir_ / "X.csv";
  fs::copy_file(data("subjects/sample_normal_registration.csv"), table);
  const std::string text = read_text_file(table.string());
  expect_input_kept("fit " + table.string() + " -o " + table.string(), table, text,
                    "is an input of this run");
  fs::create_symlink(table, dir_ / "link.csv");
  expect_input_kept("fit " + table.string() + " -o " + (dir_ / "link.csv").string(), table, text,
                    "is an input of this run");
}

TEST_F(OutputSafetyCli, SingleFileOutputsRefuseTheirInput) {
  const fs::path points = write("points.csv", "x,y,z\n0,0,0\n1,1,0\n0,2,1\n1,3,1\n2,1,2\n2,4,0\n");
  const std::string points_text = read_text_file(points.string());
  expect_input_kept("fit-surface " + points.string() + " --degree 1 -o " + points.string(), points,
                    points_text, "is an input of this run");
  const fs::path groups = write("groups.csv", "group,value\na,1\na,2\na,3\nb,4\nb,6\nb,5\n");
  const std::string groups_text = read_text_file(groups.string());
  expect_input_kept("stats " + groups.string() + " -o " + groups.string(), groups, groups_text,
                    "is an input of this run");
  const fs::path cells = write("forces.csv", "Time(sec),PM,AM,AL,PL\n0,1,1,1,1\n0.01,2,2,2,2\n");
  const std::string cells_text = read_text_file(cells.string());
  expect_input_kept("etibia " + cells.string() + " -o " + cells.string(), cells, cells_text,
                    "is an input of this run");
}

TEST_F(OutputSafetyCli, InverseRefusesAFolderHoldingItsRegistrationTable) {
  const fs::path folder = earlier_run("results");
  fs::copy_file(data("subjects/sample_normal_registration.csv"), folder / "loads.csv");
  const std::string text = read_text_file((folder / "loads.csv").string());
  const fs::path subject = write("subject.yaml",
                                 "name: s\ngroup: normal\nside: right\nfacing: left\n"
                                 "fluoroscope_rotation_deg: 0\nbody_weight_N: 757\n"
                                 "max_flexion_deg: 120\ncruciates: {acl: true, pcl: true}\n"
                                 "registration: results/loads.csv\n");
  expect_input_kept("inverse " + subject.string() + " -o " + folder.string(), folder / "loads.csv",
                    text, "is an input of this run");
  EXPECT_TRUE(fs::exists(folder / "stale_figure.png"));
}

TEST_F(OutputSafetyCli, ForwardStagesItsSetAndReplacesAnEarlierRunWhole) {
  const fs::path folder = earlier_run("forward");
  const CommandResult r = run("forward -q -o " + folder.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(folder / "forward.csv"));
  EXPECT_TRUE(fs::exists(folder / "report.md"));
  EXPECT_FALSE(fs::exists(folder / "stale_figure.png")) << "stale file of the earlier run kept";
  EXPECT_TRUE(temporaries(dir_).empty());
  // A folder that is not a jointload run is refused before anything runs.
  const fs::path foreign = dir_ / "thesis";
  fs::create_directories(foreign);
  std::ofstream(foreign / "chapter1.tex") << "precious";
  expect_one_line_error("forward --sweep -q -o " + foreign.string(),
                        "is not a jointload results folder");
  EXPECT_EQ(read_text_file((foreign / "chapter1.tex").string()), "precious");
  // The case file inside the destination would be deleted by the commit.
  fs::copy_file(data("forward/default_case.yaml"), folder / "case.yaml");
  const std::string text = read_text_file((folder / "case.yaml").string());
  expect_input_kept("forward " + (folder / "case.yaml").string() + " -o " + folder.string(),
                    folder / "case.yaml", text, "is an input of this run");
}

TEST_F(OutputSafetyCli, StudiesStageTheirSetAndRefuseAnInputInside) {
  const fs::path folder = earlier_run("compare");
  const CommandResult r = run("study compare -q --no-plots --frames 11 -o " + folder.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(folder / "subjects.csv"));
  EXPECT_FALSE(fs::exists(folder / "stale_figure.png"));
  EXPECT_TRUE(temporaries(dir_).empty());
  // A cohort whose file lies in the destination.
  fs::copy_file(data("cohorts/outten2005.yaml"), folder / "cohort.yaml");
  std::string cohort = read_text_file((folder / "cohort.yaml").string());
  // Subjects are named relative to the cohort file: point them back at the bundled folder.
  for (std::size_t at = cohort.find("../subjects/"); at != std::string::npos;
       at = cohort.find("../subjects/", at + 1))
    cohort.replace(at, 12, (data("subjects") / "").string());
  std::ofstream(folder / "cohort.yaml") << cohort;
  expect_input_kept("study compare " + (folder / "cohort.yaml").string() +
                        " -q --no-plots --frames 11 -o " + folder.string(),
                    folder / "cohort.yaml", cohort, "is an input of this run");
  const fs::path rollback = earlier_run("rollback");
  const CommandResult r2 = run("study rollback -q --no-plots --frames 11 -o " + rollback.string());
  ASSERT_EQ(r2.status, 0) << r2.err;
  EXPECT_TRUE(fs::exists(rollback / "rollback.csv"));
  EXPECT_FALSE(fs::exists(rollback / "stale_figure.png"));
}

// Starts `jointload ARGS` (stdout and stderr to files in the scratch folder) and returns its pid.
pid_t spawn(const fs::path& dir, const std::vector<std::string>& arguments) {
  std::vector<std::string> words = {JOINTLOAD_BINARY};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, (dir / "child_out.txt").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, (dir / "child_err.txt").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&files);
  return pid;
}

// Waits (up to 60 s) until the child has a staging folder beside `destination`; false when the
// child ended first.
bool wait_for_staging(pid_t child, const fs::path& destination) {
  const std::string prefix = "." + destination.filename().string() + ".jointload-" +
                             std::to_string(static_cast<long>(child)) + "-";
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(destination.parent_path(), ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0) return true;
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// A long inverse run (100,000 frames, seconds) into a folder holding an earlier complete set.
TEST_F(OutputSafetyCli, AnInterruptedRunLeavesThePreviousSetAndNothingNew) {
  for (const int signal_number : {SIGTERM, SIGINT}) {
    const fs::path folder = dir_ / ("results_" + std::to_string(signal_number));
    const CommandResult first = run("inverse -q --frames 11 -o " + folder.string());
    ASSERT_EQ(first.status, 0) << first.err;
    const std::string previous = read_text_file((folder / "loads.csv").string());
    const pid_t child = spawn(dir_, {"inverse", "-q", "--frames", "100000", "-o", folder.string()});
    ASSERT_TRUE(wait_for_staging(child, folder)) << "the run ended before it could be interrupted";
    ::kill(child, signal_number);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << status;
    EXPECT_EQ(read_text_file((folder / "loads.csv").string()), previous);
    EXPECT_TRUE(fs::exists(folder / "report.md"));
    EXPECT_TRUE(temporaries(dir_).empty()) << temporaries(dir_).front();
  }
  // The first run into a folder: nothing at all is left.
  const fs::path fresh = dir_ / "fresh";
  const pid_t child = spawn(dir_, {"inverse", "-q", "--frames", "100000", "-o", fresh.string()});
  ASSERT_TRUE(wait_for_staging(child, fresh));
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_TRUE(temporaries(dir_).empty());
}

TEST_F(OutputSafetyCli, WhatAKilledRunLeftIsRemovedByTheNextRun) {
  const fs::path folder = dir_ / "results";
  const pid_t child = spawn(dir_, {"inverse", "-q", "--frames", "100000", "-o", folder.string()});
  ASSERT_TRUE(wait_for_staging(child, folder));
  ::kill(child, SIGKILL);  // cannot be caught: the staging folder stays behind, hidden
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_FALSE(fs::exists(folder));
  EXPECT_FALSE(temporaries(dir_).empty());
  const CommandResult next = run("inverse -q --frames 11 -o " + folder.string());
  ASSERT_EQ(next.status, 0) << next.err;
  EXPECT_TRUE(temporaries(dir_).empty());
}

}  // namespace
}  // namespace jointload
