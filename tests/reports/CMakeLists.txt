quadfault_add_test(reports_metrics_test
  SOURCES metrics_test.cpp
  LIBS quadfault::reports)
quadfault_add_test(reports_report_test
  SOURCES report_test.cpp
  LIBS quadfault::reports nlohmann_json::nlohmann_json)
quadfault_add_test(reports_tables_test
  SOURCES tables_test.cpp
  LIBS quadfault::reports)
quadfault_add_test(reports_velocity_metrics_test
  SOURCES velocity_metrics_test.cpp
  LIBS quadfault::reports)
quadfault_add_test(reports_velocity_report_test
  SOURCES velocity_report_test.cpp
  LIBS quadfault::reports nlohmann_json::nlohmann_json)
quadfault_add_test(reports_tracking_metrics_test
  SOURCES tracking_metrics_test.cpp
  LIBS quadfault::reports)
quadfault_add_test(reports_schema_test
  SOURCES schema_test.cpp
  LIBS quadfault::reports)
quadfault_add_test(reports_parallel_for_test
  SOURCES parallel_for_test.cpp
  LIBS quadfault::reports)
