quadfault_add_test(plant_physics_test SOURCES bullet_plant_test.cpp reference_plant_test.cpp imu_test.cpp
                   plant_agreement_test.cpp rigid_body_rk4_test.cpp floor_contact_test.cpp LIBS quadfault::plant quadfault::bullet)
# rigid_body_rk4_test.cpp tests the reference plant's internal RK4 kernel (plant/src/rigid_body_rk4.hpp).
target_include_directories(plant_physics_test PRIVATE ${PROJECT_SOURCE_DIR}/plant/src)
quadfault_add_test(plant_loop_test SOURCES command_link_test.cpp motion_capture_test.cpp
                   kinematics_test.cpp trace_csv_test.cpp LIBS quadfault::plant)
quadfault_add_test(plant_flight_test SOURCES flight_test.cpp flight_loop_test.cpp onboard_measurement_test.cpp LIBS quadfault::plant Threads::Threads)
# Its own executable: it replaces the global operator new to count allocations.
quadfault_add_test(plant_alloc_test SOURCES allocation_test.cpp LIBS quadfault::plant quadfault::bullet)
