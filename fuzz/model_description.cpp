// Model descriptions (model/description.hpp), compiled with the built-in element types
// (model/compile.hpp). Seed: data/models/two_link_arm.yaml.
#include "fuzz/fuzz_input.hpp"
#include "model/compile.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const jointload::model::ElementRegistry registry;
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    jointload::model::compile_model(jointload::fuzz::scratch_file(text, "model.yaml"), registry);
  });
}
