# Google Benchmark suites (issue 7). bench/run.sh runs them with repetitions and writes Google
# Benchmark's JSON plus a Markdown table (bench_table, targets from targets.json).
option(QUADFAULT_NATIVE "Compile quadfault::core and the benchmarks with -march=native (opt-in: the binaries then need this CPU)" OFF)

# quadfault_add_bench(NAME SOURCES ... LIBS ...): one Google Benchmark executable.
function(quadfault_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark Threads::Threads quadfault::warnings)
  if(QUADFAULT_NATIVE)
    target_compile_options(${name} PRIVATE -march=native)
  endif()
  set_property(GLOBAL APPEND PROPERTY QUADFAULT_BENCHES ${name})
endfunction()

if(QUADFAULT_NATIVE)
  target_compile_options(quadfault_core PRIVATE -march=native)
endif()

quadfault_add_bench(controller_bench SOURCES controller_bench.cpp bench_inputs.cpp LIBS quadfault::core)
if(TARGET quadfault::plant)
  quadfault_add_bench(plant_bench SOURCES plant_bench.cpp bench_inputs.cpp heap_counter.cpp
                      LIBS quadfault::plant quadfault::core quadfault::bullet)
endif()
if(TARGET quadfault::matrix)
  quadfault_add_bench(matrix_bench SOURCES matrix_bench.cpp LIBS quadfault::matrix)
  target_compile_definitions(matrix_bench PRIVATE
    QUADFAULT_PAPER_MATRIX="${PROJECT_SOURCE_DIR}/reports/matrices/paper.yaml"
    QUADFAULT_CATALOG_DIR="${PROJECT_SOURCE_DIR}/faults/catalog")
endif()

# The Markdown table of medians against the targets (run.sh calls it).
add_executable(bench_table bench_table.cpp)
target_link_libraries(bench_table PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11 quadfault::warnings)

# CI smoke: each benchmark runs once, briefly (a check that it builds and runs, not a measurement).
if(QUADFAULT_BUILD_TESTS)
  enable_testing()
  get_property(benches GLOBAL PROPERTY QUADFAULT_BENCHES)
  set(smoke_json "")
  set(smoke_tests "")
  foreach(bench IN LISTS benches)
    list(APPEND smoke_json ${CMAKE_CURRENT_BINARY_DIR}/${bench}_smoke.json)
    list(APPEND smoke_tests bench_smoke_${bench})
    add_test(NAME bench_smoke_${bench}
             COMMAND ${bench} --benchmark_min_time=0.001 --benchmark_repetitions=1
                     --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/${bench}_smoke.json --benchmark_out_format=json)
    set_tests_properties(bench_smoke_${bench} PROPERTIES TIMEOUT 120 LABELS bench)
  endforeach()
  add_test(NAME bench_smoke_table
           COMMAND bench_table --targets ${CMAKE_CURRENT_SOURCE_DIR}/targets.json
                   --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_table.md
                   ${smoke_json})
  set_tests_properties(bench_smoke_table PROPERTIES DEPENDS "${smoke_tests}" LABELS bench)
endif()
