// Cohort YAML (studies/cohort_study.hpp). The harness's folder holds empty subject files
// s1.yaml..s4.yaml so a cohort naming them gets past the existence check (subjects are read only
// when a study runs).
#include "fuzz/fuzz_input.hpp"
#include "studies/cohort_study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool subjects = [] {
    for (const char* name : {"s1.yaml", "s2.yaml", "s3.yaml", "s4.yaml"})
      jointload::fuzz::scratch_file("", name);
    return true;
  }();
  (void)subjects;
  return jointload::fuzz::run_parser(data, size, [](const std::string& text) {
    jointload::studies::read_cohort(jointload::fuzz::scratch_file(text, "cohort.yaml"));
  });
}
