add_executable(quadfault
  main.cpp
  data_dirs.cpp
  fly_command.cpp
  gain_overrides.cpp
  list_command.cpp
  matrix_command.cpp
  matrix_flow.cpp
  output_paths.cpp
  paper_command.cpp
  validators.cpp
)
target_compile_definitions(quadfault PRIVATE
  QUADFAULT_CATALOG_DIR="${PROJECT_SOURCE_DIR}/faults/catalog"
  QUADFAULT_PAPER_MATRIX="${PROJECT_SOURCE_DIR}/reports/matrices/paper.yaml"
  QUADFAULT_DATA_DIR_FROM_BIN="${QUADFAULT_DATA_DIR_FROM_BIN}")
quadfault_enable_plugins(quadfault)
target_link_libraries(quadfault PRIVATE quadfault::matrix CLI11::CLI11 fmt::fmt quadfault::warnings)
