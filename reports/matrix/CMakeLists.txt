# quadfault::matrix: the fault matrix runner (issue 6), part of reports/: expansion into cells,
# parallel deterministic runs, resume, shards and merge, gates, JUnit, robustness curves.
add_library(quadfault_matrix
  src/aggregate.cpp
  src/cell_result.cpp
  src/cell_runner.cpp
  src/cells.cpp
  src/gates.cpp
  src/junit.cpp
  src/matrix_parser.cpp
  src/merge.cpp
  src/progress.cpp
  src/robustness.cpp
  src/runner.cpp
)
add_library(quadfault::matrix ALIAS quadfault_matrix)
# The commit the binary is built from enters the matrix digest, so a resumed run never reuses cells
# flown by other code (configure-time value; a dirty tree keeps the commit's).
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE QUADFAULT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT QUADFAULT_GIT_COMMIT)
  set(QUADFAULT_GIT_COMMIT "unknown")
endif()
set_source_files_properties(src/matrix_parser.cpp PROPERTIES COMPILE_DEFINITIONS
                            "QUADFAULT_GIT_COMMIT=\"${QUADFAULT_GIT_COMMIT}\";QUADFAULT_VERSION=\"${PROJECT_VERSION}\"")
target_include_directories(quadfault_matrix PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(quadfault_matrix
  PUBLIC quadfault::reports quadfault::faults quadfault::plant nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp fmt::fmt Threads::Threads quadfault::warnings)
