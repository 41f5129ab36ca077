cmake_minimum_required(VERSION 3.18)
project(jointload VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Knee kinematics to joint loads: Kane's-method inverse model and forward knee model")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JOINTLOAD_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(JOINTLOAD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(JOINTLOAD_BUILD_TESTS "Build the GoogleTest suite" ON)
option(JOINTLOAD_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(JOINTLOAD_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang; scripts/fuzz.sh)" OFF)

# All dependencies come from Debian packages (scripts/install-deps.sh); nothing is downloaded here.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.71 REQUIRED)  # header-only Boost.Math distributions
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot-c++)
find_package(Threads REQUIRED)

# Warnings and sanitizers for the project's own targets only.
add_library(jointload_warnings INTERFACE)
target_compile_options(jointload_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${JOINTLOAD_WERROR}>:-Werror>)
if(JOINTLOAD_SANITIZE)
  target_compile_options(jointload_warnings INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(jointload_warnings INTERFACE -fsanitize=address,undefined)
  # GCC's manual: sanitizers raise the rate of false -Wmaybe-uninitialized (seen in std::regex's
  # std::function at -O1, tests/lowerlimb/knee_description_test.cpp); the normal build keeps it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(jointload_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
if(JOINTLOAD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "JOINTLOAD_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(jointload_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(jointload_warnings INTERFACE -fsanitize=address,undefined)
endif()

include(GNUInstallDirs)

# Where the bundled inputs live in the source tree; an installed tree finds its own copy
# (common/data_folder.hpp), and the JOINTLOAD_DATA environment variable overrides both.
set(JOINTLOAD_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

# Version string: CMake project version plus the git commit when built from a checkout.
find_package(Git QUIET)
set(JOINTLOAD_GIT_COMMIT "")
if(GIT_FOUND AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE JOINTLOAD_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET)
endif()
configure_file(common/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.hpp @ONLY)

pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)  # SHA-256 of report inputs
find_package(fcl 0.7 REQUIRED)  # collision queries on triangle meshes (forces/mesh_contact)

# One library per source folder; every .cpp in the folder belongs to it. A library links only the
# libraries it uses, and its folder may include only the headers of the folders it links (checked
# by the `layering` test, tests/layering.cmake), so the dependency direction is enforced:
#   app -> studies -> report -> {plot, stats, lowerlimb} ; lowerlimb -> {model, kinematics_input,
#   numerics} ; model -> kane -> common ; kinematics_input -> numerics (filters) -> common.
set(JOINTLOAD_LAYERS "")
function(jointload_library folder)
  cmake_parse_arguments(ARG "" "" "USES;EXTERNAL" ${ARGN})
  set(name jointload_${folder})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(NOT sources)  # a folder still header-only gets an empty translation unit
    set(sources ${CMAKE_CURRENT_BINARY_DIR}/generated/empty_${name}.cpp)
    file(WRITE ${sources} "")
  endif()
  add_library(${name} STATIC ${sources})
  # Installed, the headers lie under include/jointload/<folder>/: include/jointload makes the
  # project's own "kane/model.hpp" includes resolve, include/ the <jointload/kane/model.hpp> form.
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                             $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/jointload>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${name} PRIVATE jointload_warnings)
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${folder})  # jointload::<folder>
  set_property(GLOBAL APPEND PROPERTY JOINTLOAD_LIBRARIES ${name})
  set(uses_targets "")
  foreach(used ${ARG_USES})
    list(APPEND uses_targets jointload_${used})
  endforeach()
  target_link_libraries(${name} PUBLIC ${uses_targets} ${ARG_EXTERNAL})
  string(JOIN " " uses_text ${ARG_USES})
  set(JOINTLOAD_LAYERS "${JOINTLOAD_LAYERS};${folder}=${uses_text}" PARENT_SCOPE)
endfunction()

jointload_library(common EXTERNAL Eigen3::Eigen yaml-cpp Threads::Threads)
target_compile_definitions(jointload_common PRIVATE JOINTLOAD_DATA_DIR="${JOINTLOAD_DATA_DIR}")
jointload_library(numerics USES common EXTERNAL Eigen3::Eigen Ceres::ceres)
jointload_library(stats USES common EXTERNAL Boost::boost)
jointload_library(plot USES common stats EXTERNAL PkgConfig::PLPLOT)
jointload_library(kane USES common EXTERNAL Eigen3::Eigen)
jointload_library(forces USES common numerics EXTERNAL Eigen3::Eigen Ceres::ceres fcl)
jointload_library(kinematics_input USES common numerics EXTERNAL Ceres::ceres yaml-cpp)
jointload_library(model USES common kane forces numerics dynamics)
jointload_library(dynamics USES common kane forces numerics EXTERNAL Eigen3::Eigen Ceres::ceres)
jointload_library(lowerlimb USES common kane forces dynamics model kinematics_input numerics EXTERNAL Boost::boost)
jointload_library(upperlimb USES common kane forces dynamics numerics)
jointload_library(report USES common plot stats model kinematics_input lowerlimb
                  EXTERNAL PkgConfig::NETTLE)
jointload_library(studies USES common stats plot report model kinematics_input lowerlimb)
set(JOINTLOAD_LAYERS "${JOINTLOAD_LAYERS};app=common numerics stats plot report kane forces dynamics model kinematics_input lowerlimb upperlimb studies")

file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(jointload ${app_sources})
target_link_libraries(jointload PRIVATE jointload_studies jointload_upperlimb CLI11::CLI11 jointload_warnings)
set_target_properties(jointload PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

include(cmake/install.cmake)  # cmake --install: the libraries, headers, data and the command

if(JOINTLOAD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # tests/<folder>/*.cpp -> test_<folder>, linked with jointload_<folder> only (and, through it,
  # what that library uses); tests/app drives the jointload binary and may read its outputs with
  # any library.
  # The libraries that read what users give and what they call (CSV, YAML, .sto/.mot, C3D, TRC,
  # model descriptions, parameter checks, meshes): scripts/sanitize.sh builds and runs their tests
  # under ASan + UBSan in CI: target input_boundary_tests, and their ctest labels as one regex in
  # input_boundary_labels.txt for `ctest -L`.
  set(JOINTLOAD_INPUT_BOUNDARY common numerics kane forces kinematics_input model)
  add_custom_target(input_boundary_tests)
  string(JOIN "|" boundary_labels ${JOINTLOAD_INPUT_BOUNDARY})
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/input_boundary_labels.txt "^(${boundary_labels})$\n")
  foreach(folder common numerics stats plot kane forces dynamics model kinematics_input lowerlimb
                 upperlimb report studies app)
    file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${folder}/*.cpp)
    if(test_sources)
      add_executable(test_${folder} ${test_sources})
      if(folder STREQUAL "app")
        target_link_libraries(test_${folder} PRIVATE jointload_studies)
        add_dependencies(test_${folder} jointload)
      else()
        target_link_libraries(test_${folder} PRIVATE jointload_${folder})
      endif()
      target_link_libraries(test_${folder} PRIVATE GTest::gtest_main jointload_warnings)
      target_compile_definitions(test_${folder} PRIVATE
        JOINTLOAD_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
        JOINTLOAD_BINARY="$<TARGET_FILE:jointload>")
      if(folder IN_LIST JOINTLOAD_INPUT_BOUNDARY)
        add_dependencies(input_boundary_tests test_${folder})
      endif()
      # Labelled by folder: `ctest -L '^(common|model)$'`.
      gtest_discover_tests(test_${folder} DISCOVERY_TIMEOUT 60
                           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                           PROPERTIES LABELS ${folder})
    endif()
  endforeach()
  # Figure tests read the PNGs they render (tests/image_checks.hpp) with libpng (Debian libpng-dev).
  find_package(PNG REQUIRED)
  foreach(test_with_images test_plot test_report test_studies test_app)
    if(TARGET ${test_with_images})
      target_link_libraries(${test_with_images} PRIVATE PNG::PNG)
    endif()
  endforeach()
  # Simbody (Debian libsimbody-dev) is an independent engine for the forward-dynamics checks only;
  # without it those tests are skipped (GTEST_SKIP), never weakened.
  find_package(Simbody QUIET)
  if(Simbody_FOUND AND TARGET test_dynamics)
    target_link_libraries(test_dynamics PRIVATE ${Simbody_LIBRARIES})
    target_compile_definitions(test_dynamics PRIVATE JOINTLOAD_HAVE_SIMBODY=1)
  endif()
  # Each folder's (and its tests') includes against the USES lists above.
  string(REPLACE ";" "\n" layer_lines "${JOINTLOAD_LAYERS}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/layers.txt "${layer_lines}\n")
  add_test(NAME layering
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -DLAYERS_FILE=${CMAKE_CURRENT_BINARY_DIR}/layers.txt
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/layering.cmake)
  # An outside project built with find_package(jointload) against the installed tree (needs the
  # whole project built, as `cmake --install` does).
  add_test(NAME install_consumer
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                   -DBUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_consumer
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_consumer.cmake)
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 900)
endif()

if(JOINTLOAD_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  # bench/<name>.cpp -> bench_<name>
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(source ${bench_sources})
    get_filename_component(stem ${source} NAME_WE)
    add_executable(bench_${stem} ${source})
    target_link_libraries(bench_${stem} PRIVATE jointload_lowerlimb jointload_forces
                          benchmark::benchmark jointload_warnings)
    target_compile_definitions(bench_${stem} PRIVATE JOINTLOAD_DATA_DIR="${JOINTLOAD_DATA_DIR}")
    if(stem MATCHES "^elbow_")  # Rahman's elbow (upperlimb)
      target_link_libraries(bench_${stem} PRIVATE jointload_upperlimb)
    endif()
    if(stem MATCHES "^study_")  # benchmarks of whole studies
      target_link_libraries(bench_${stem} PRIVATE jointload_studies)
    endif()
    set_target_properties(bench_${stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
  endforeach()
endif()

if(JOINTLOAD_FUZZ)
  add_subdirectory(fuzz)
endif()
