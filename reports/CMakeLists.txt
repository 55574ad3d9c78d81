# quadfault::reports: metrics, comparison tables (Markdown, CSV, JSON) and gnuplot plots.
# Every metric is one file of src/metrics/ (its definition and computation) plus one line in
# include/quadfault/reports/metric_list.hpp, every tracking metric one file of src/tracking/ plus one
# line in tracking_metric_list.hpp; the folders are globbed.
# It judges a trace (the plant's data contract, quadfault/plant/trace.hpp) with the scenario's own
# judging spec (quadfault/faults/metric_spec.hpp), so it links quadfault::faults, ::plant and ::core.
file(GLOB metric_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/metrics/*.cpp
                                           ${CMAKE_CURRENT_SOURCE_DIR}/src/tracking/*.cpp)
add_library(quadfault_reports
  ${metric_sources}
  src/atomic_file.cpp
  src/claims.cpp
  src/comparison.cpp
  src/gnuplot.cpp
  src/metric_columns.cpp
  src/metrics.cpp
  src/number_format.cpp
  src/parallel_for.cpp
  src/plots.cpp
  src/report.cpp
  src/report_input.cpp
  src/report_json.cpp
  src/report_pages.cpp
  src/report_tables.cpp
  src/series.cpp
  src/table.cpp
  src/tracking_metrics.cpp
)
add_library(quadfault::reports ALIAS quadfault_reports)
target_include_directories(quadfault_reports
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(quadfault_reports
  PUBLIC quadfault::faults quadfault::plant quadfault::core Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt Threads::Threads quadfault::warnings)

add_subdirectory(matrix)
add_subdirectory(cli)
