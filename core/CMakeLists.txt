add_library(quadfault_core
  src/validation.cpp
  src/shown_text.cpp
  src/fields.cpp
  src/gain_set.cpp
  src/vehicle_params.cpp
  src/nominal_model.cpp
  src/backstepping_position.cpp
  src/mixer.cpp
  src/attitude_backstepping.cpp
  src/controller_registry.cpp
  src/reference_trajectory.cpp
  src/baselines/px4_position_control.cpp
  src/baselines/px4_attitude_control.cpp
  src/baselines/se3_geometric.cpp
  src/baselines/indi_attitude.cpp
  src/attitude_kinematics.cpp
  src/attitude_command.cpp
  src/torque_allocation.cpp
  src/baselines/baseline_controllers.cpp
  src/phase_ramp.cpp
  src/hover_reference.cpp
  src/circle_reference.cpp
  src/lissajous_reference.cpp
  src/figure8_reference.cpp
  src/min_snap_reference.cpp
  src/reference_feasibility.cpp
)
target_include_directories(quadfault_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadfault_core PUBLIC Eigen3::Eigen PRIVATE quadfault::warnings)

# The registrations of the controllers in the tree: one file each (or a folder per law), under
# src/controllers/. Nothing references their objects (a registration is a static object), so a plain
# static library would let the linker drop them: quadfault::core links this one whole, ahead of
# quadfault_core (which resolves what the registrations call).
file(GLOB_RECURSE controller_registrations CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/controllers/*.cpp)
add_library(quadfault_controllers STATIC ${controller_registrations})
target_link_libraries(quadfault_controllers PUBLIC quadfault_core PRIVATE quadfault::warnings)

# quadfault::core, what every user links: the library plus every registration.
add_library(quadfault_core_api INTERFACE)
# (The installed package names the registrations by their exported name.)
target_link_libraries(quadfault_core_api INTERFACE "$<BUILD_INTERFACE:$<LINK_LIBRARY:WHOLE_ARCHIVE,quadfault_controllers>>"
                      "$<INSTALL_INTERFACE:$<LINK_LIBRARY:WHOLE_ARCHIVE,quadfault::controllers>>" quadfault_core)
set_target_properties(quadfault_core_api PROPERTIES EXPORT_NAME core)
add_library(quadfault::core ALIAS quadfault_core_api)
