add_library(quadfault_core
  src/validation.cpp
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
  src/baselines/vehicle_frames.cpp
  src/baselines/torque_allocation.cpp
  src/baselines/baseline_controllers.cpp
)
add_library(quadfault::core ALIAS quadfault_core)
target_include_directories(quadfault_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(quadfault_core PUBLIC Eigen3::Eigen PRIVATE quadfault::warnings)
