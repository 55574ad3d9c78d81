quadfault_add_test(faults_unit_test
  SOURCES schedule_test.cpp vehicle_faults_test.cpp wind_test.cpp link_sensor_test.cpp
  LIBS quadfault::faults)
quadfault_add_test(faults_scenario_test
  SOURCES scenario_parser_test.cpp malformed_corpus_test.cpp parameters_test.cpp catalog_test.cpp
          trajectory_scenario_test.cpp
  LIBS quadfault::faults)
target_compile_definitions(faults_scenario_test PRIVATE QUADFAULT_CATALOG_DIR="${QUADFAULT_CATALOG_DIR}")
# Flights of the catalog, the baselines and a controller registered by a test (CustomController
# registers "test-pd" inside its tests; ctest runs each test case in a process of its own).
quadfault_add_test(faults_flight_test
  SOURCES flight_test.cpp plant_agreement_test.cpp baselines_flight_test.cpp custom_controller_test.cpp
  LIBS quadfault::faults)
target_compile_definitions(faults_flight_test PRIVATE QUADFAULT_CATALOG_DIR="${QUADFAULT_CATALOG_DIR}")
# Issue 16: the failure library (actuators, sensors, link) and crash detection.
quadfault_add_test(faults_failures_test
  SOURCES rotor_failures_test.cpp crash_test.cpp sensor_failures_test.cpp link_failures_test.cpp
          onboard_failures_test.cpp
  LIBS quadfault::faults)
