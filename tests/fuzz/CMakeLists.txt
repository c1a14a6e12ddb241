# Fuzz targets of every parser of untrusted input. In every build, each target runs over its
# seed corpus and the inputs the fuzzers found (label unit). With RADREG_FUZZ (clang) the
# targets are also built against libFuzzer as fuzz_<name>, with a run of RADREG_FUZZ_SECONDS
# each (label fuzz), in the same build as the sanitized unit tests.
set(RADREG_FUZZ_SECONDS 30 CACHE STRING "How long each fuzz target runs (s)")
set(RADREG_FUZZ_TARGETS scenario reports state asterix runs capture udp columns)
set(fuzz_seeds_scenario ${RADREG_SCENARIO_DIR})
set(fuzz_seeds_reports ${CMAKE_CURRENT_SOURCE_DIR}/seeds/reports)
set(fuzz_seeds_state ${CMAKE_CURRENT_SOURCE_DIR}/seeds/state)
set(fuzz_seeds_asterix ${CMAKE_CURRENT_SOURCE_DIR}/seeds/asterix)
set(fuzz_seeds_runs ${CMAKE_CURRENT_SOURCE_DIR}/seeds/runs)
set(fuzz_seeds_capture ${CMAKE_CURRENT_SOURCE_DIR}/seeds/capture)
set(fuzz_seeds_udp ${CMAKE_CURRENT_SOURCE_DIR}/seeds/udp)
set(fuzz_seeds_columns ${CMAKE_CURRENT_SOURCE_DIR}/seeds/columns)

foreach(name ${RADREG_FUZZ_TARGETS})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name} ${fuzz_seeds_${name}})
  add_executable(fuzz_${name}_regressions fuzz_${name}.cpp regression_main.cpp)
  target_link_libraries(fuzz_${name}_regressions PRIVATE radreg::sim)
  radreg_warnings(fuzz_${name}_regressions)
  add_test(NAME fuzz_${name}_regressions COMMAND fuzz_${name}_regressions ${corpus})
  set_tests_properties(fuzz_${name}_regressions PROPERTIES LABELS unit TIMEOUT 120)
  if(RADREG_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE radreg::sim)
    target_compile_options(fuzz_${name} PRIVATE ${RADREG_FUZZ_COVERAGE})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    radreg_warnings(fuzz_${name})
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${name})
    add_test(NAME fuzz_${name}
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                     $<TARGET_FILE:fuzz_${name}> -max_total_time=${RADREG_FUZZ_SECONDS} -timeout=30
                     -rss_limit_mb=4096
                     -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${name}_ ${work} ${corpus})
    # A crash, a leak, a sanitizer report or an input that takes over 30 s fails (inputs take
    # under a second; a starved shared machine has taken 10 s over one); the input is
    # kept as crash_<name>_* (or timeout-*) to become a regression.
    math(EXPR fuzz_timeout "${RADREG_FUZZ_SECONDS} + 90")
    set_tests_properties(fuzz_${name} PROPERTIES LABELS fuzz TIMEOUT ${fuzz_timeout})
    file(MAKE_DIRECTORY ${work})
  endif()
endforeach()
