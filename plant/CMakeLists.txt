add_library(quadfault_plant
  src/mass_properties.cpp
  src/rotor_telemetry.cpp
  src/plant_config.cpp
  src/bullet_plant.cpp
  src/reference_plant.cpp
  src/floor_contact.cpp
  src/command_link.cpp
  src/motion_capture.cpp
  src/flight_model.cpp
  src/flight_data.cpp
  src/flight.cpp
  src/trace.cpp
  src/trace_csv.cpp
)
add_library(quadfault::plant ALIAS quadfault_plant)
# The reference plant is an independent model: it keeps its own constants and helpers (kRpmToRadps,
# point_inertia), which a unity batch with rotor_model.hpp and mass_properties.cpp would clash with;
# so does its floor (floor_contact.cpp: its own Row, Twist and rotation helpers).
set_source_files_properties(src/reference_plant.cpp src/floor_contact.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(quadfault_plant PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# Bullet is PRIVATE: BulletPlant keeps its world behind a pointer to an incomplete type (pimpl), so
# no public header includes Bullet; code that uses Bullet itself (bench/, a plant test) links it.
target_link_libraries(quadfault_plant PUBLIC quadfault::core PRIVATE quadfault::bullet fmt::fmt quadfault::warnings)
