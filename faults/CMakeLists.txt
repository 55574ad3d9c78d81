# quadfault::faults: fault types, schedules, scenario files and the catalog (faults/catalog/).
add_library(quadfault_faults
  src/invalid_field.cpp
  src/vector_checks.cpp
  src/schedule.cpp
  src/payload_step.cpp
  src/rotor_damage.cpp
  src/drag_board.cpp
  src/fan_wind.cpp
  src/turbulence.cpp
  src/uniform_wind.cpp
  src/delay_jitter.cpp
  src/sensor_noise.cpp
  src/fault_spec.cpp
  src/scenario.cpp
  src/scenario_error.cpp
  src/input_file.cpp
  src/yaml_reader.cpp
  src/scenario_parser.cpp
  src/scenario_parameters.cpp
  src/trajectory_specs.cpp
  src/scenario_flight.cpp
  src/catalog.cpp
)
add_library(quadfault::faults ALIAS quadfault_faults)
target_include_directories(quadfault_faults PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# yaml-cpp and fmt are PUBLIC: yaml_reader.hpp (shared with reports/matrix) exposes them.
target_link_libraries(quadfault_faults PUBLIC quadfault::plant yaml-cpp fmt::fmt PRIVATE quadfault::warnings)

# Where the catalog lives in the source tree (tests and the CLI's default).
set(QUADFAULT_CATALOG_DIR "${CMAKE_CURRENT_SOURCE_DIR}/catalog" CACHE INTERNAL "scenario catalog directory")
