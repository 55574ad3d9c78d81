# quadfault::matrix: the fault matrix runner (issue 6), part of reports/: expansion into cells,
# parallel deterministic runs, resume, shards and merge, gates, JUnit, robustness curves.
add_library(quadfault_matrix
  src/aggregate.cpp
  src/build_info.cpp
  src/cell_result.cpp
  src/cell_runner.cpp
  src/cells.cpp
  src/elf_check.cpp
  src/gates.cpp
  src/junit.cpp
  src/matrix_parser.cpp
  src/merge.cpp
  src/output_lock.cpp
  src/progress.cpp
  src/ranking.cpp
  src/plugin_loader.cpp
  src/robustness.cpp
  src/sha256.cpp
  src/runner.cpp
  src/flight_judge.cpp
  src/tracking_outputs.cpp
)
add_library(quadfault::matrix ALIAS quadfault_matrix)
# A digest of the sources the binary is built from enters the matrix digest, so a resumed run never
# reuses cells flown by other code; recomputed at every build (hashing ~200 files takes milliseconds).
set(digest_header ${CMAKE_CURRENT_BINARY_DIR}/generated/quadfault/matrix/source_digest.hpp)
add_custom_target(quadfault_source_digest
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} -DOUT=${digest_header} -P ${PROJECT_SOURCE_DIR}/cmake/SourceDigest.cmake
  BYPRODUCTS ${digest_header}
  COMMENT "Hashing the library sources for the matrix digest")
add_dependencies(quadfault_matrix quadfault_source_digest)
# PUBLIC (and installed): quadfault/matrix/plugin.hpp stamps a plugin with the version and digest.
set(QUADFAULT_GENERATED_INCLUDE_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated CACHE INTERNAL "generated headers")
target_include_directories(quadfault_matrix PUBLIC $<BUILD_INTERFACE:${QUADFAULT_GENERATED_INCLUDE_DIR}>)
target_include_directories(quadfault_matrix PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# quadfault::plugin (cmake/QuadfaultPlugins.cmake): include paths only, never the libraries.
add_library(quadfault_plugin INTERFACE)
add_library(quadfault::plugin ALIAS quadfault_plugin)
target_include_directories(quadfault_plugin INTERFACE
  $<BUILD_INTERFACE:${QUADFAULT_GENERATED_INCLUDE_DIR}> $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/core/include>)
target_link_libraries(quadfault_plugin INTERFACE Eigen3::Eigen)
target_compile_options(quadfault_plugin INTERFACE -fvisibility=hidden -fvisibility-inlines-hidden)
target_link_libraries(quadfault_matrix
  PUBLIC quadfault::reports quadfault::faults quadfault::plant nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp fmt::fmt Threads::Threads ${CMAKE_DL_LIBS} quadfault::warnings)
