# bench/'s own logic: the Mann-Whitney U test, bench_compare and bench_table end to end.
quadfault_add_test(mann_whitney_test SOURCES mann_whitney_test.cpp LIBS quadfault_bench_stats)
quadfault_add_test(bench_compare_test SOURCES bench_compare_test.cpp)
target_compile_definitions(bench_compare_test PRIVATE QUADFAULT_BENCH_COMPARE="$<TARGET_FILE:bench_compare>")
target_include_directories(bench_compare_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/reports)  # report_files.hpp
add_dependencies(bench_compare_test bench_compare)
quadfault_add_test(bench_table_test SOURCES bench_table_test.cpp)
target_compile_definitions(bench_table_test PRIVATE QUADFAULT_BENCH_TABLE="$<TARGET_FILE:bench_table>")
target_include_directories(bench_table_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/reports)  # report_files.hpp
add_dependencies(bench_table_test bench_table)
