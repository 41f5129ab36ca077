#include "common/data_folder.hpp"

#include <cstdlib>
#include <string>
#include <system_error>

namespace jointload {

namespace {

// Function-local: registrations run during static initialisation, in any order.
std::string& installed_data_dir() {
  static std::string folder;
  return folder;
}

// <folder of /proc/self/exe>/../share/jointload/data, or empty when that is not a folder.
std::filesystem::path beside_program() {
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path folder =
      program.parent_path().parent_path() / "share" / "jointload" / "data";
  if (!std::filesystem::is_directory(folder, error)) return {};
  return folder;
}

}  // namespace

bool register_installed_data_dir(const char* folder) {
  if (installed_data_dir().empty() && folder) installed_data_dir() = folder;
  return true;
}

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("JOINTLOAD_DATA"); env && *env) return env;
  if (!installed_data_dir().empty()) return installed_data_dir();
  if (std::filesystem::path installed = beside_program(); !installed.empty()) return installed;
  return JOINTLOAD_DATA_DIR;
}

}  // namespace jointload
