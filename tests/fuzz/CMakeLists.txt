# Fuzz targets (issue 11): the scenario reader in strict mode, the matrix reader and the trace CSV
# reader. Every build links each target with replay_main.cpp and ctest replays its seed corpus and
# its regression inputs (regressions/<target>/: crashes the fuzzer found, fixed) once, so the
# regular `scripts/setup.sh test` keeps them fixed. With -DQUADFAULT_FUZZ=ON (clang 14) each target
# is also a libFuzzer executable, <target>_fuzz, which .ci/run fuzzes for a bounded time.
set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set(seeds_scenario ${regressions}/scenario ${PROJECT_SOURCE_DIR}/faults/catalog ${PROJECT_SOURCE_DIR}/faults/tracking
                   ${PROJECT_SOURCE_DIR}/faults/failures
                   ${PROJECT_SOURCE_DIR}/tests/data/scenarios)
set(seeds_matrix ${regressions}/matrix ${PROJECT_SOURCE_DIR}/reports/matrices ${PROJECT_SOURCE_DIR}/tests/data/matrix)
set(seeds_trace_csv ${regressions}/trace_csv ${CMAKE_CURRENT_SOURCE_DIR}/seeds/trace_csv)
foreach(target scenario matrix trace_csv)
  add_library(${target}_fuzz_target OBJECT ${target}_fuzz.cpp)
  target_link_libraries(${target}_fuzz_target PUBLIC quadfault::matrix PRIVATE quadfault::warnings)
  target_compile_definitions(${target}_fuzz_target PRIVATE QUADFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_executable(${target}_replay replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE ${target}_fuzz_target quadfault::warnings)
  add_test(NAME fuzz_replay_${target} COMMAND ${target}_replay ${seeds_${target}})
  set_tests_properties(fuzz_replay_${target} PROPERTIES TIMEOUT 600)
  if(QUADFAULT_FUZZ)
    add_executable(${target}_fuzz $<TARGET_OBJECTS:${target}_fuzz_target>)
    target_link_libraries(${target}_fuzz PRIVATE quadfault::matrix)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
    # .ci/run's seed folders for this target, one per line (the corpus it starts from).
    string(REPLACE ";" "\n" seed_lines "${seeds_${target}}")
    file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${target}_seeds.txt "${seed_lines}\n")
  endif()
endforeach()
