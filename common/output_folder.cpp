#include "common/output_folder.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "common/error.hpp"
#include "common/interrupt_cleanup.hpp"

namespace jointload {
namespace fs = std::filesystem;
namespace {

// Read once before main: umask() also sets it, which is not safe once threads run.
const mode_t kUmask = [] {
  const mode_t mask = ::umask(077);
  ::umask(mask);
  return mask;
}();

bool is_replaceable(const fs::path& destination) {
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(destination, ec))) return false;
  if (fs::exists(destination / kRunMarkerFile, ec)) return true;
  return fs::is_empty(destination, ec) && !ec;
}

fs::path normal_destination(const fs::path& destination) {
  if (destination.empty()) throw InputError("-o: the output folder is empty");
  fs::path out = fs::absolute(destination).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();
  return out;
}

void check_replaceable(const fs::path& destination) {
  std::error_code ec;
  const fs::file_status status = fs::symlink_status(destination, ec);
  if (fs::exists(status) && !is_replaceable(destination))
    throw InputError(location(destination.string()) +
                     "exists and is not a jointload results folder (no " + kRunMarkerFile +
                     "); choose a new or empty folder");
}

}  // namespace

void OutputFolder::require_usable(const fs::path& destination) {
  check_replaceable(normal_destination(destination));
}

OutputFolder::OutputFolder(fs::path destination) : destination_(normal_destination(destination)) {
  const fs::path parent = destination_.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw InputError(location(parent.string()) + "cannot create folder: " + ec.message());
  check_replaceable(destination_);
  const std::string prefix = temporary_prefix(destination_);
  remove_left_by_dead_processes(parent, prefix);
  std::string pattern =
      (parent / (prefix + std::to_string(static_cast<long>(::getpid())) + "-XXXXXX")).string();
  const std::unique_lock<std::recursive_mutex> hold = defer_interrupts();  // created = registered
  if (::mkdtemp(pattern.data()) == nullptr)
    throw InputError(location(parent.string()) +
                     "cannot create a staging folder: " + std::strerror(errno));
  staging_ = pattern;
  remove_on_interrupt(staging_);
}

OutputFolder::~OutputFolder() {
  if (committed_ || staging_.empty()) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
  keep_on_interrupt(staging_);
}

void OutputFolder::protect_input(const fs::path& input) const {
  std::error_code ec;
  const fs::path in = fs::weakly_canonical(fs::absolute(input), ec);
  const fs::path out = fs::weakly_canonical(destination_, ec);
  const std::string in_text = in.string(), out_text = out.string();
  if (in_text == out_text ||
      (in_text.size() > out_text.size() && in_text.compare(0, out_text.size(), out_text) == 0 &&
       in_text[out_text.size()] == '/'))
    throw InputError(location(input.string()) + "is an input of this run and lies in the output " +
                     "folder " + destination_.string() + ", which the run replaces; choose " +
                     "another -o");
}

fs::path OutputFolder::path(const std::string& relative) const {
  const fs::path p = staging_ / relative;
  if (p.has_parent_path() && p.parent_path() != staging_) fs::create_directories(p.parent_path());
  return p;
}

void OutputFolder::commit() {
  // An interrupt waits until the set is in place (or this throws), then removes what is left at
  // the staging path: nothing, or the earlier set after an exchange.
  const std::unique_lock<std::recursive_mutex> hold = defer_interrupts();
  {
    std::ofstream marker(staging_ / kRunMarkerFile);
    marker << "This folder holds the complete output set of one jointload run.\n";
    if (!marker) throw InputError(location(staging_.string()) + "cannot write the run marker");
  }
  // mkdtemp made the staging folder private (0700); the results get an ordinary folder's mode.
  ::chmod(staging_.c_str(), 0777 & ~kUmask);
  if (::rename(staging_.c_str(), destination_.c_str()) == 0) {
    committed_ = true;
    keep_on_interrupt(staging_);
    return;
  }
  if (errno != EEXIST && errno != ENOTEMPTY && errno != EISDIR)
    throw InputError(location(destination_.string()) +
                     "cannot move the results into place: " + std::strerror(errno));
  if (!is_replaceable(destination_))
    throw InputError(location(destination_.string()) +
                     "exists and is not a jointload results folder (no " + kRunMarkerFile + ")");
  if (::syscall(SYS_renameat2, AT_FDCWD, staging_.c_str(), AT_FDCWD, destination_.c_str(),
                2 /* RENAME_EXCHANGE */) != 0)
    throw InputError(location(destination_.string()) +
                     "cannot replace the earlier results: " + std::strerror(errno));
  committed_ = true;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);  // now the earlier set
  keep_on_interrupt(staging_);
}

}  // namespace jointload
