# One executable for the reports' tests: the unity build compiles its files as one batch (gtest,
# Eigen and nlohmann-json parsed once, one link); ctest still runs every test case on its own.
quadfault_add_test(reports_test
  SOURCES metrics_test.cpp report_test.cpp tables_test.cpp velocity_metrics_test.cpp velocity_report_test.cpp
          tracking_metrics_test.cpp schema_test.cpp parallel_for_test.cpp output_check_test.cpp gnuplot_test.cpp
  LIBS quadfault::reports nlohmann_json::nlohmann_json)
