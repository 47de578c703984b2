# libFuzzer targets for every parser that reads outside data (docs/hardening.md).
# Inert unless the compiler is Clang and SLAMR_FUZZ=ON; the `fuzz` preset (CMakePresets.json) sets both and
# instruments the libraries with -fsanitize=fuzzer-no-link,address,undefined so coverage reaches the parsers.
option(SLAMR_FUZZ "Build the libFuzzer targets and their bounded ctest runs (Clang only)" OFF)
if(NOT SLAMR_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(WARNING "SLAMR_FUZZ=ON needs Clang (libFuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}: no fuzz targets")
  return()
endif()
# Clang before 19 reports __cpp_concepts 201907, so libstdc++ 12 hides std::expected (core/common/result.h).
if(CMAKE_CXX_COMPILER_VERSION VERSION_LESS 19)
  message(WARNING "SLAMR_FUZZ=ON needs Clang 19 or newer with libstdc++ (std::expected); found "
                  "${CMAKE_CXX_COMPILER_VERSION}: no fuzz targets")
  return()
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
  message(WARNING "SLAMR_FUZZ: CMAKE_CXX_FLAGS lacks -fsanitize=fuzzer-no-link, so the parser libraries carry no "
                  "coverage and the fuzzers search blind. Configure with `cmake --preset fuzz`.")
endif()

set(SLAMR_FUZZ_SANITIZERS "-fsanitize=fuzzer,address,undefined")
# Seconds each ctest run fuzzes; 0 only replays the committed corpus (regression inputs included).
set(SLAMR_FUZZ_TEST_SECONDS 10 CACHE STRING "Seconds of fuzzing per target in ctest")

# slamr_add_fuzzer(NAME SOURCES ... LIBS ...): a fuzz target plus the ctest `fuzz.NAME` that runs it on a
# scratch copy of fuzz/corpus/NAME (new inputs go to the build tree, never into the source tree).
function(slamr_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(target fuzz_${name})
  add_executable(${target} ${ARG_SOURCES})
  target_compile_options(${target} PRIVATE ${SLAMR_FUZZ_SANITIZERS} -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE ${SLAMR_FUZZ_SANITIZERS})
  target_link_libraries(${target} PRIVATE ${ARG_LIBS} slamr_warnings)

  set(seeds "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
  set(work "${CMAKE_CURRENT_BINARY_DIR}/work/${name}")
  set(artifacts "${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}/")
  file(MAKE_DIRECTORY "${work}" "${artifacts}")
  if(SLAMR_FUZZ_TEST_SECONDS EQUAL 0)
    set(limits -runs=0)  # replay the corpus only
  else()
    set(limits -max_total_time=${SLAMR_FUZZ_TEST_SECONDS} -runs=2000000)
  endif()
  add_test(NAME fuzz.${name}
           COMMAND ${target} ${limits} -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
                   -artifact_prefix=${artifacts} "${work}" "${seeds}")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 120
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endfunction()

slamr_add_fuzzer(scip2_host SOURCES scip2_host_fuzz.cpp LIBS slamr_protocol)
slamr_add_fuzzer(scip2_device SOURCES scip2_device_fuzz.cpp LIBS slamr_protocol)
slamr_add_fuzzer(id12 SOURCES id12_fuzz.cpp LIBS slamr_protocol)
slamr_add_fuzzer(p2os SOURCES p2os_fuzz.cpp LIBS slamr_protocol)
slamr_add_fuzzer(carmen_lines SOURCES carmen_lines_fuzz.cpp LIBS slamr_io)
slamr_add_fuzzer(carmen_reader SOURCES carmen_reader_fuzz.cpp LIBS slamr_io)
slamr_add_fuzzer(tag_csv SOURCES tag_csv_fuzz.cpp LIBS slamr_io)
slamr_add_fuzzer(trajectory SOURCES trajectory_fuzz.cpp LIBS slamr_io)
slamr_add_fuzzer(map_yaml SOURCES map_yaml_fuzz.cpp LIBS slamr_io)
slamr_add_fuzzer(pgm SOURCES pgm_fuzz.cpp LIBS slamr_io)
slamr_add_fuzzer(relations SOURCES relations_fuzz.cpp LIBS slamr_eval)
slamr_add_fuzzer(world SOURCES world_fuzz.cpp LIBS slamr_sim_world)
slamr_add_fuzzer(drive_script SOURCES drive_script_fuzz.cpp LIBS slamr_sim_world)
slamr_add_fuzzer(measurement_blob SOURCES measurement_blob_fuzz.cpp LIBS slamr_session)
slamr_add_fuzzer(session_file SOURCES session_file_fuzz.cpp LIBS slamr_session)

# Writes the protocol fuzzers' binary seeds from the encoders (run by hand; not a test).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE slamr_protocol slamr_session slamr_warnings)
