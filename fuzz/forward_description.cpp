// The forward side of model descriptions (model/forward_compile.hpp). Seed:
// data/models/double_pendulum.yaml.
#include "fuzz/fuzz_input.hpp"
#include "model/forward_compile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    jointload::model::compile_forward_model(jointload::fuzz::scratch_file(text, "model.yaml"));
  });
}
