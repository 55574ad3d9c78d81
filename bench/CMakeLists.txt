# Google Benchmark suites (issue 7). bench/run.sh runs them with repetitions and writes Google
# Benchmark's JSON plus a Markdown table (bench_table, targets from targets.json). The benchmarks
# link the libraries exactly as users get them: nothing here changes how a library is compiled (a
# native build of everything is the top-level option QUADFAULT_NATIVE).

# quadfault_add_bench(NAME SOURCES ... LIBS ...): one Google Benchmark executable.
function(quadfault_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} benchmark::benchmark Threads::Threads quadfault::warnings)
  set_property(GLOBAL APPEND PROPERTY QUADFAULT_BENCHES ${name})
endfunction()

if(TARGET quadfault::matrix)
  # The registry-wide benchmarks take --plugin PATH.so (plugin_args.hpp): they load plugins as the
  # CLI does, so they link the loader and export core's symbols to the plugin.
  add_library(quadfault_bench_plugins STATIC plugin_args.cpp)
  target_link_libraries(quadfault_bench_plugins PUBLIC quadfault::matrix PRIVATE quadfault::warnings)
  quadfault_add_bench(controller_bench SOURCES controller_bench.cpp bench_inputs.cpp
                      LIBS quadfault::core quadfault_bench_plugins)
  quadfault_enable_plugins(controller_bench)
  target_compile_definitions(controller_bench PRIVATE QUADFAULT_BENCH_PLUGINS=1)
else()
  quadfault_add_bench(controller_bench SOURCES controller_bench.cpp bench_inputs.cpp LIBS quadfault::core)
endif()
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

# The U-test statistics of bench_compare, in a library of their own for tests/bench.
add_library(quadfault_bench_stats STATIC mann_whitney.cpp)
target_include_directories(quadfault_bench_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quadfault_bench_stats PRIVATE quadfault::warnings)

if(TARGET quadfault::matrix)
  # What the three tools share (tool_io.hpp): exit codes, checked JSON fields, and output files
  # checked and written as the quadfault CLI's (reports/cli/output_paths.cpp, compiled in here).
  add_library(quadfault_bench_tool_io STATIC tool_io.cpp ${PROJECT_SOURCE_DIR}/reports/cli/output_paths.cpp)
  target_include_directories(quadfault_bench_tool_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                             PRIVATE ${PROJECT_SOURCE_DIR}/reports/cli)
  target_link_libraries(quadfault_bench_tool_io PUBLIC nlohmann_json::nlohmann_json CLI11::CLI11
                        PRIVATE quadfault::matrix quadfault::reports fmt::fmt quadfault::warnings)
  # Single-step latency distributions of every registered controller (run.sh runs it after the suites).
  add_executable(controller_latency latency/controller_latency.cpp latency/recorded_inputs.cpp)
  target_link_libraries(controller_latency PRIVATE quadfault_bench_plugins quadfault_bench_tool_io quadfault::matrix
                        quadfault::reports quadfault::faults quadfault::core nlohmann_json::nlohmann_json CLI11::CLI11
                        fmt::fmt Threads::Threads quadfault::warnings)
  quadfault_enable_plugins(controller_latency)
  target_compile_definitions(controller_latency PRIVATE QUADFAULT_BENCH_PLUGINS=1)
  # The Markdown table of medians against the targets (run.sh calls it).
  add_executable(bench_table bench_table.cpp)
  target_link_libraries(bench_table PRIVATE quadfault_bench_tool_io quadfault::warnings)
  # The U-test comparison of two runs (run.sh --compare BASELINE_DIR).
  add_executable(bench_compare bench_compare.cpp)
  target_link_libraries(bench_compare PRIVATE quadfault_bench_stats quadfault_bench_tool_io fmt::fmt quadfault::warnings)
endif()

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
  # Under the sanitizers (ASan and UBSan keep Eigen from inlining: flights run 30-40x slower)
  # the matrix benchmark's smoke run flies the two-cell test matrix, not the paper matrix four
  # times (which the golden and CLI tests fly under the sanitizers anyway).
  if(QUADFAULT_SANITIZE AND TARGET matrix_bench)
    set_tests_properties(bench_smoke_matrix_bench PROPERTIES ENVIRONMENT
      "QUADFAULT_BENCH_MATRIX=${PROJECT_SOURCE_DIR}/tests/data/matrix/holds.yaml;QUADFAULT_BENCH_CATALOG=${PROJECT_SOURCE_DIR}/tests/data/matrix")
  endif()
  add_test(NAME bench_smoke_table
           COMMAND bench_table --targets ${CMAKE_CURRENT_SOURCE_DIR}/targets.json
                   --out ${CMAKE_CURRENT_BINARY_DIR}/smoke_table.md
                   ${smoke_json})
  set_tests_properties(bench_smoke_table PROPERTIES DEPENDS "${smoke_tests}" LABELS bench)
  if(TARGET controller_latency)
    add_test(NAME bench_smoke_latency
             COMMAND controller_latency --catalog ${PROJECT_SOURCE_DIR}/faults/catalog --steps 2000
                     --json ${CMAKE_CURRENT_BINARY_DIR}/latency_smoke.json --md ${CMAKE_CURRENT_BINARY_DIR}/latency_smoke.md)
    # COST (seconds under the sanitizers, tests/CMakeLists.txt): ctest starts it early.
    set_tests_properties(bench_smoke_latency PROPERTIES TIMEOUT 120 LABELS bench COST 45)
  endif()
endif()
