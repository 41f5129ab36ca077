#pragma once
// What a run leaves behind when it is interrupted (SIGINT, SIGTERM, SIGHUP): the previous complete
// result set, or nothing new. Staging folders (common/output_folder.hpp) and temporary files
// (common/output.hpp, AtomicFile) register their paths here while they exist; on a signal a
// dedicated thread removes every registered path, then lets the signal end the process as it
// would have (exit by signal, so a shell or test sees "killed by SIGTERM").
//
// Why a thread and not a signal handler: removing a folder tree is not async-signal-safe. The
// signals are blocked in every thread (the mask is set in main before any other thread starts and
// is inherited), and the cleanup thread takes them with sigwait() and runs ordinary code.
// SIGKILL cannot be caught: the next run into the same destination removes what a killed process
// left (stale names carry the dead process's id).
#include <filesystem>
#include <mutex>
#include <string>

namespace jointload {

// Call once at the start of main, before any other thread exists. Without it (library use, unit
// tests) signals keep their default action and registered paths are only removed by their owners.
void install_interrupt_cleanup();

// Registers / unregisters a path (file or folder) that an interrupt removes.
void remove_on_interrupt(const std::filesystem::path& path);
void keep_on_interrupt(const std::filesystem::path& path);

// Held across a commit (renames that put a result set in place): the cleanup thread waits for it,
// so an interrupt never removes half of a set that is being moved into place.
std::unique_lock<std::recursive_mutex> defer_interrupts();

// Temporary names beside `destination`: ".NAME.jointload-PID-XXXXXX" (PID: the writing process).
std::string temporary_prefix(const std::filesystem::path& destination);
// Removes the entries of `parent` named `prefix`PID-... whose process no longer exists (a run
// killed by SIGKILL or a crash).
void remove_left_by_dead_processes(const std::filesystem::path& parent, const std::string& prefix);

}  // namespace jointload
