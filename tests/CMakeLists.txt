include(GoogleTest)

# quadfault_add_test(NAME SOURCES ... LIBS ...): one GoogleTest executable registered with ctest.
function(quadfault_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main quadfault::warnings)
  target_compile_definitions(${name} PRIVATE QUADFAULT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                              QUADFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(module IN LISTS QUADFAULT_MODULES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
if("reports" IN_LIST QUADFAULT_MODULES)
  add_subdirectory(matrix)
  add_subdirectory(cli)
  add_subdirectory(golden)
  add_subdirectory(install)
  add_subdirectory(plugins)
endif()
