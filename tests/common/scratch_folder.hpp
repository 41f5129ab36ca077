#pragma once
// Small file helpers of the common/ output tests: a fresh folder per test under the system's
// temporary folder (named for the suite, the test and the process), whole-file read and write,
// and the number of entries of a folder.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace jointload::testing {

namespace fs = std::filesystem;

inline fs::path scratch_folder(const std::string& suite, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() /
                       ("jointload_" + suite + "_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

inline void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

inline std::string read(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace jointload::testing
