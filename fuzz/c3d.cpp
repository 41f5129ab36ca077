// C3D binary trials (kinematics_input/c3d_file.hpp): header, parameter section, point and analog
// data in the Intel, DEC and MIPS formats. Seeds: small files written by
// tests/kinematics_input/c3d_writer.hpp (two markers, six frames; float and integer data).
#include "fuzz/fuzz_input.hpp"
#include "kinematics_input/c3d_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return jointload::fuzz::run_parser(
      data, size, [](const std::string& bytes) { jointload::kin::parse_c3d(bytes, "fuzz.c3d"); });
}
