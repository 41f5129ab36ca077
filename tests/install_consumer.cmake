# The install_consumer test: jointload used as a library by an outside project, against an installed
# and then moved tree (so nothing in the package may name the prefix it was installed to).
#   1. cmake --install BUILD_DIR into WORK_DIR/staged, then move the tree to WORK_DIR/moved;
#   2. configure and build tests/consumer/ with find_package(jointload) from WORK_DIR/moved;
#   3. run it: it must find the data under WORK_DIR/moved/share/jointload/data, and its peaks must
#      equal, digit for digit, those the moved tree's `jointload inverse` writes into summary.yaml.
#   cmake -DSOURCE_DIR=... -DBUILD_DIR=... -DWORK_DIR=... [-DCXX_COMPILER=...]
#         [-DCOMPILER_LAUNCHER=ccache] -P tests/install_consumer.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    string(JOIN " " command ${ARGN})
    message(FATAL_ERROR "failed (${status}): ${command}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()

unset(ENV{JOINTLOAD_DATA})  # the installed tree must find its own data
file(REMOVE_RECURSE ${WORK_DIR})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/staged)
file(RENAME ${WORK_DIR}/staged ${WORK_DIR}/moved)
set(prefix ${WORK_DIR}/moved)
file(GLOB_RECURSE config_files ${prefix}/lib*/cmake/jointload/*.cmake)
foreach(file ${config_files})
  file(READ ${file} text)
  string(FIND "${text}" "${WORK_DIR}/staged" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${file} names the install prefix: the package is not relocatable")
  endif()
endforeach()

set(options -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
if(CXX_COMPILER)
  list(APPEND options -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
if(COMPILER_LAUNCHER)
  list(APPEND options -DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER})
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build ${options})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
run(${WORK_DIR}/build/consumer)
set(consumer "${output}")
message(STATUS "consumer:\n${consumer}")

if(NOT consumer MATCHES "data: ([^\n]*)\n")
  message(FATAL_ERROR "consumer printed no data folder")
endif()
file(REAL_PATH "${CMAKE_MATCH_1}" found)
file(REAL_PATH "${prefix}/share/jointload/data" expected)
if(NOT found STREQUAL expected)
  message(FATAL_ERROR "consumer read data from ${found}, not the installed ${expected}")
endif()

run(${prefix}/bin/jointload inverse -o ${WORK_DIR}/cli --quiet)
file(READ ${WORK_DIR}/cli/summary.yaml summary)
foreach(column tf_axial_bw quadriceps_bw)
  if(NOT consumer MATCHES "${column} peak: ([^\n]*)\n")
    message(FATAL_ERROR "consumer printed no ${column} peak")
  endif()
  set(library_peak "${CMAKE_MATCH_1}")
  if(NOT summary MATCHES "\n *${column}: {peak: ([^,}]*)")
    message(FATAL_ERROR "${WORK_DIR}/cli/summary.yaml has no ${column} peak")
  endif()
  if(NOT library_peak STREQUAL CMAKE_MATCH_1)
    message(FATAL_ERROR "${column}: the library gives ${library_peak}, the command ${CMAKE_MATCH_1}")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK_DIR})
message(STATUS "install_consumer: the installed library and command agree")
