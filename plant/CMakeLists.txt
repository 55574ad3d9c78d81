add_library(quadfault_plant
  src/attitude_kinematics.cpp
  src/mass_properties.cpp
  src/rotor_model.cpp
  src/plant_config.cpp
  src/bullet_plant.cpp
  src/reference_plant.cpp
  src/command_link.cpp
  src/motion_capture.cpp
  src/flight_config.cpp
  src/flight.cpp
  src/trace.cpp
  src/trace_csv.cpp
)
add_library(quadfault::plant ALIAS quadfault_plant)
target_include_directories(quadfault_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Bullet is PUBLIC: bullet_plant.hpp exposes Bullet types (std::unique_ptr members) to bench/.
target_link_libraries(quadfault_plant PUBLIC quadfault::core quadfault::bullet PRIVATE fmt::fmt quadfault::warnings)
