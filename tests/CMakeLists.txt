include(GoogleTest)

# quadfault_add_test(NAME SOURCES ... LIBS ... [COST SECONDS]): one GoogleTest executable registered
# with ctest. ctest -j starts the tests of highest COST first; a fresh build tree (CI) has no timing
# history, so a test that runs for minutes under the sanitizers says so (otherwise it may start last
# and run alone at the end). COST is about its seconds in the sanitizer build.
function(quadfault_add_test name)
  cmake_parse_arguments(ARG "" "COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  list(LENGTH ARG_SOURCES source_count)
  if(source_count EQUAL 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)  # nothing to batch
  endif()
  # In a unity batch each test file is an #include, and GCC warns about it as about a header: a
  # TEST_F whose fixture is in the file's anonymous namespace (matrix_test.cpp) "has a base whose
  # type uses the anonymous namespace" (-Wsubobject-linkage). A test file is never a header.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-subobject-linkage>)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main quadfault::warnings)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/common)  # thrown.hpp
  target_compile_definitions(${name} PRIVATE QUADFAULT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                              QUADFAULT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set(cost "")
  if(ARG_COST)
    set(cost COST ${ARG_COST})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ${cost})
endfunction()

foreach(module IN LISTS QUADFAULT_MODULES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
  endif()
endforeach()
if(TARGET bench_compare)
  add_subdirectory(bench)
endif()
if("reports" IN_LIST QUADFAULT_MODULES)
  add_subdirectory(matrix)
  add_subdirectory(cli)
  add_subdirectory(golden)
  add_subdirectory(install)
  add_subdirectory(plugins)
  add_subdirectory(fuzz)
endif()
