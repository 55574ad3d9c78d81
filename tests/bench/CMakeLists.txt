# bench/'s own logic: the Mann-Whitney U test, bench_compare, bench_table and controller_latency end to end.
quadfault_add_test(mann_whitney_test SOURCES mann_whitney_test.cpp LIBS quadfault_bench_stats)
quadfault_add_test(bench_compare_test SOURCES bench_compare_test.cpp)
target_compile_definitions(bench_compare_test PRIVATE QUADFAULT_BENCH_COMPARE="$<TARGET_FILE:bench_compare>")
target_include_directories(bench_compare_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/reports)  # report_files.hpp
add_dependencies(bench_compare_test bench_compare)
quadfault_add_test(bench_table_test SOURCES bench_table_test.cpp)
target_compile_definitions(bench_table_test PRIVATE QUADFAULT_BENCH_TABLE="$<TARGET_FILE:bench_table>")
target_include_directories(bench_table_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/reports)  # report_files.hpp
add_dependencies(bench_table_test bench_table)
if(TARGET controller_latency)
  quadfault_add_test(controller_latency_test SOURCES controller_latency_test.cpp)
  target_compile_definitions(controller_latency_test PRIVATE QUADFAULT_CONTROLLER_LATENCY="$<TARGET_FILE:controller_latency>")
  target_include_directories(controller_latency_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/reports)  # report_files.hpp
  add_dependencies(controller_latency_test controller_latency)
endif()
