#pragma once
// Shared by the libFuzzer harnesses (fuzz/README.md). A harness feeds the fuzzer's bytes to one
// parser; InputError and NumericalError are the promised answers to bad input and are swallowed.
// Anything else escaping (another exception type, a crash, a sanitizer report, a hang, a leak) is
// a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"

namespace jointload::fuzz {

// Runs parse(text) with the fuzzer's input as a string.
template <class Parse>
int run_parser(const std::uint8_t* data, std::size_t size, Parse&& parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse(text);
  } catch (const InputError&) {
  } catch (const NumericalError&) {
  }
  return 0;
}

// For readers that take a path: the input written to a file private to this process, with the
// given name (its extension may matter to the reader), written afresh on every call (removed first,
// so the file system never sees a truncate-and-rewrite). The folder is in /dev/shm (memory) when
// there is one.
inline std::string scratch_file(const std::string& text, const std::string& name) {
  // Removed again when the fuzzer exits normally (it stays after a crash, beside the finding).
  struct Folder {
    std::filesystem::path path;
    ~Folder() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Folder folder{[] {
    std::error_code error;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", error)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    const auto path = base / ("jointload_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    return path;
  }()};
  const std::filesystem::path path = folder.path / name;
  std::error_code ignored;
  std::filesystem::remove(path, ignored);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

}  // namespace jointload::fuzz
