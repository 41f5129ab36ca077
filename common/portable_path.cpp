#include "common/portable_path.hpp"

#include <system_error>

#include "common/output.hpp"

namespace jointload {
namespace {

// `file` relative to `folder` when it lies inside it, else empty.
std::filesystem::path inside(const std::filesystem::path& file,
                             const std::filesystem::path& folder) {
  std::error_code error;
  const std::filesystem::path a = std::filesystem::weakly_canonical(file, error);
  if (error) return {};
  const std::filesystem::path b = std::filesystem::weakly_canonical(folder, error);
  if (error) return {};
  const std::filesystem::path relative = a.lexically_relative(b);
  if (relative.empty() || *relative.begin() == "..") return {};
  return relative;
}

}  // namespace

std::string portable_path(const std::filesystem::path& file) {
  if (const auto bundled = inside(file, data_dir()); !bundled.empty())
    return (std::filesystem::path("data") / bundled).generic_string();
  std::error_code error;
  const std::filesystem::path cwd = std::filesystem::current_path(error);
  if (!error)
    if (const auto local = inside(file, cwd); !local.empty()) return local.generic_string();
  if (file.is_relative()) return file.generic_string();
  return file.filename().generic_string();
}

}  // namespace jointload
