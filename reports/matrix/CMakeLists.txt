# quadfault::matrix: the fault matrix runner (issue 6), part of reports/: expansion into cells,
# parallel deterministic runs, resume, shards and merge, gates, JUnit, robustness curves.
add_library(quadfault_matrix
  src/aggregate.cpp
  src/build_info.cpp
  src/cell_result.cpp
  src/cell_runner.cpp
  src/cells.cpp
  src/gates.cpp
  src/junit.cpp
  src/matrix_parser.cpp
  src/merge.cpp
  src/progress.cpp
  src/ranking.cpp
  src/robustness.cpp
  src/runner.cpp
)
add_library(quadfault::matrix ALIAS quadfault_matrix)
# A digest of the sources the binary is built from enters the matrix digest, so a resumed run never
# reuses cells flown by other code; recomputed at every build (hashing ~200 files takes milliseconds).
set(digest_header ${CMAKE_CURRENT_BINARY_DIR}/generated/quadfault/matrix/source_digest.hpp)
add_custom_target(quadfault_source_digest
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DOUT=${digest_header} -P ${PROJECT_SOURCE_DIR}/cmake/SourceDigest.cmake
  BYPRODUCTS ${digest_header}
  COMMENT "Hashing the library sources for the matrix digest")
add_dependencies(quadfault_matrix quadfault_source_digest)
target_include_directories(quadfault_matrix PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(src/build_info.cpp PROPERTIES COMPILE_DEFINITIONS "QUADFAULT_VERSION=\"${PROJECT_VERSION}\"")
target_include_directories(quadfault_matrix PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadfault_matrix
  PUBLIC quadfault::reports quadfault::faults quadfault::plant nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp fmt::fmt Threads::Threads quadfault::warnings)
