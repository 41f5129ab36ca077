// OpenSim .sto/.mot files (kinematics_input/opensim_storage.hpp), both kinds, and the registration
// table they give (by column names or the built-in coordinate map).
#include "fuzz/fuzz_input.hpp"
#include "kinematics_input/opensim_storage.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  for (const char* source : {"fuzz.sto", "fuzz.mot"})
    jointload::fuzz::run_parser(data, size, [source](const std::string& text) {
      const auto storage = jointload::kin::parse_storage(text, source);
      jointload::kin::registration_from_storage(storage);
    });
  return 0;
}
