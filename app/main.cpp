// jointload — knee kinematics in, joint loads out. See README.md.
#include <glog/logging.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "app/command.hpp"
#include "common/error.hpp"
#include "common/interrupt_cleanup.hpp"
#include "common/spelling.hpp"
#include "common/version.hpp"

namespace jointload::app {
namespace {

struct Registered {
  const char* name;
  const char* description;
  int order;
  CommandSetup setup;
};

std::vector<Registered>& registry() {
  static std::vector<Registered> commands;
  return commands;
}

// Messages are one line: control characters (a newline from a quoted CSV cell, say) are escaped.
std::string one_line(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 && c != '\t') {
      const char* hex = "0123456789abcdef";
      out += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

// "PATH: cannot rename to PATH2: Is a directory" from libstdc++'s
// "filesystem error: cannot rename: Is a directory [PATH] [PATH2]".
std::string filesystem_message(const std::filesystem::filesystem_error& e) {
  std::string what = e.what();
  const std::string prefix = "filesystem error: ";
  if (what.rfind(prefix, 0) == 0) what.erase(0, prefix.size());
  for (const auto* path : {&e.path2(), &e.path1()}) {
    if (path->empty()) continue;
    const std::string tail = " [" + path->string() + "]";
    if (what.size() >= tail.size() &&
        what.compare(what.size() - tail.size(), tail.size(), tail) == 0)
      what.erase(what.size() - tail.size());
  }
  std::string where = e.path1().string();
  if (!e.path2().empty()) where += " -> " + e.path2().string();
  return where.empty() ? what : where + ": " + what;
}

// The first argument that is not an option, when it names no command: "unknown command ...".
// Returns "" when the command line looks fine to hand to CLI11.
std::string command_problem(int argc, char** argv, const std::vector<std::string>& names) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "-h" || arg == "--help" || arg == "--version") return "";
    if (!arg.empty() && arg[0] == '-') continue;  // CLI11 reports unknown options itself
    if (std::find(names.begin(), names.end(), arg) != names.end()) return "";
    const std::string near = closest_name(arg, names);
    return "unknown command '" + arg + "'" +
           (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; run 'jointload --help'";
  }
  return "no command given; run 'jointload --help' for the list";
}

std::string version_string() {
  std::string v = std::string("jointload ") + kVersion;
  if (*kGitCommit) v += std::string(" (git ") + kGitCommit + ")";
  return v;
}

}  // namespace

bool register_command(const char* name, const char* description, int order, CommandSetup setup) {
  registry().push_back({name, description, order, setup});
  return true;
}

}  // namespace jointload::app

int main(int argc, char** argv) {
  using namespace jointload::app;
  // First, before any thread starts: SIGINT/SIGTERM/SIGHUP remove this run's staging folders and
  // temporary files, so an interrupted run leaves the previous results or nothing new.
  jointload::install_interrupt_cleanup();
  // Ceres logs some failures through glog (e.g. a rank-deficient covariance) on top of the status
  // we turn into our own message: keep glog quiet so a failure is one line.
  FLAGS_minloglevel = google::GLOG_FATAL;
  FLAGS_stderrthreshold = google::GLOG_FATAL;
  CLI::App app{
      "jointload: knee kinematics from fluoroscopic registration in, joint loads out.\n"
      "Kane's-method 3-D inverse model of femur, tibia and patella (Outten 2005) and the 2-D\n"
      "forward dynamic knee model (Engin & Moeinzadeh 1982). SI units inside; every output\n"
      "column carries its unit. Run `jointload COMMAND --help` for each command.",
      "jointload"};
  app.set_version_flag("--version", version_string());
  app.require_subcommand(1);
  auto commands = registry();
  std::sort(commands.begin(), commands.end(),
            [](const Registered& a, const Registered& b) { return a.order < b.order; });
  std::vector<std::string> names;
  for (const auto& command : commands) {
    command.setup(*app.add_subcommand(command.name, command.description));
    names.emplace_back(command.name);
  }
  try {
    if (const std::string problem = command_problem(argc, argv, names); !problem.empty()) {
      std::cerr << "jointload: error: " << problem << '\n';
      return 1;
    }
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line and status 1 for every usage error, like every other error.
    std::cerr << "jointload: error: " << one_line(e.what()) << " (run with --help for usage)\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "jointload: error: out of memory (an input or a run too large for this machine; "
                 "JOINTLOAD_MAX_INPUT_BYTES bounds input files)\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "jointload: error: " << one_line(filesystem_message(e)) << '\n';
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "jointload: error: " << one_line(e.what()) << '\n';
    return 1;
  }
  return 0;
}
