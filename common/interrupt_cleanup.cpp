#include "common/interrupt_cleanup.hpp"

#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <thread>
#include <vector>

namespace jointload {
namespace {

std::recursive_mutex& registry_mutex() {
  static std::recursive_mutex mutex;
  return mutex;
}

std::vector<std::filesystem::path>& registry() {
  static std::vector<std::filesystem::path> paths;
  return paths;
}

sigset_t cleanup_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

[[noreturn]] void cleanup_thread() {
  const sigset_t set = cleanup_signals();
  int signal_number = 0;
  while (sigwait(&set, &signal_number) != 0) {
  }
  {
    const std::lock_guard<std::recursive_mutex> lock(registry_mutex());
    for (const std::filesystem::path& path : registry()) {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
    registry().clear();
    // End the process the way the signal would have, still holding the lock so no other thread
    // starts a commit in between.
    ::signal(signal_number, SIG_DFL);
    sigset_t one;
    sigemptyset(&one);
    sigaddset(&one, signal_number);
    ::pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
    ::raise(signal_number);
  }
  ::_exit(128 + signal_number);  // not reached: the default action ends the process
}

}  // namespace

void install_interrupt_cleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    const sigset_t set = cleanup_signals();
    ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread(cleanup_thread).detach();
  });
}

void remove_on_interrupt(const std::filesystem::path& path) {
  const std::lock_guard<std::recursive_mutex> lock(registry_mutex());
  registry().push_back(path);
}

void keep_on_interrupt(const std::filesystem::path& path) {
  const std::lock_guard<std::recursive_mutex> lock(registry_mutex());
  auto& paths = registry();
  const auto it = std::find(paths.begin(), paths.end(), path);
  if (it != paths.end()) paths.erase(it);
}

std::unique_lock<std::recursive_mutex> defer_interrupts() {
  return std::unique_lock<std::recursive_mutex>(registry_mutex());
}

std::string temporary_prefix(const std::filesystem::path& destination) {
  return "." + destination.filename().string() + ".jointload-";
}

void remove_left_by_dead_processes(const std::filesystem::path& parent, const std::string& prefix) {
  std::error_code ec;
  for (const std::filesystem::directory_entry& entry :
       std::filesystem::directory_iterator(parent.empty() ? "." : parent, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == std::string::npos) continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) {
      std::error_code ignored;
      std::filesystem::remove_all(entry.path(), ignored);
    }
  }
}

}  // namespace jointload
