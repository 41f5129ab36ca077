# libFuzzer harnesses, built only with -DJOINTLOAD_FUZZ=ON and clang (scripts/fuzz.sh): every
# project target is then compiled with -fsanitize=fuzzer-no-link,address,undefined (top-level
# CMakeLists.txt) and each harness below linked with -fsanitize=fuzzer. Adding a parser's harness:
# fuzz/<name>.cpp, seeds in fuzz/corpus/<name>/, and one jointload_fuzzer line (fuzz/README.md).
add_custom_target(fuzz_all)
function(jointload_fuzzer name library)
  add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${library} jointload_warnings)
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(fuzz_all fuzz_${name})
endfunction()

jointload_fuzzer(csv jointload_common)
jointload_fuzzer(registration jointload_kinematics_input)
jointload_fuzzer(storage jointload_kinematics_input)
jointload_fuzzer(coordinate_map jointload_kinematics_input)
jointload_fuzzer(subject jointload_kinematics_input)
jointload_fuzzer(fitted jointload_kinematics_input)
jointload_fuzzer(parameters jointload_lowerlimb)
jointload_fuzzer(forward_case jointload_lowerlimb)
jointload_fuzzer(cohort jointload_studies)
jointload_fuzzer(c3d jointload_kinematics_input)
jointload_fuzzer(model_description jointload_model)
jointload_fuzzer(forward_description jointload_model)
