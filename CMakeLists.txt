cmake_minimum_required(VERSION 3.25)
project(quadfault VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUADFAULT_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(QUADFAULT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(QUADFAULT_BUILD_BENCH "Build the Google Benchmark suites" ON)
option(QUADFAULT_NATIVE "Compile everything with -march=native (explicit opt-in: the binaries then need this CPU)" OFF)
if(QUADFAULT_NATIVE)
  add_compile_options(-march=native)
endif()
option(QUADFAULT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer (CI's sanitizer stage)" OFF)
option(QUADFAULT_FUZZ "Also build the fuzz targets as libFuzzer executables (clang; implies QUADFAULT_SANITIZE)" OFF)
if(QUADFAULT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "QUADFAULT_FUZZ needs clang (libFuzzer), e.g. CXX=clang++-14; this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(QUADFAULT_SANITIZE ON)
endif()
if(QUADFAULT_SANITIZE)
  # ASan and UBSan with clang's float-cast-overflow (a double out of an integer's range is UB);
  # every report is fatal (no recovery), so a finding fails its test. The installed-package tests
  # build their consumers with the same flags (QUADFAULT_SANITIZER_FLAGS).
  set(QUADFAULT_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                                -fno-omit-frame-pointer)
  add_compile_options(${QUADFAULT_SANITIZER_FLAGS})
  add_link_options(${QUADFAULT_SANITIZER_FLAGS})
endif()
if(QUADFAULT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from every library
endif()

# Unity build by default: CMake compiles each target's sources in batches of 8 files per translation
# unit, so the heavy headers (Eigen, gtest, fmt, yaml-cpp, nlohmann-json, CLI11) are parsed and their
# templates compiled once per batch instead of once per file; most files here are short and mostly
# headers (README, Guarantees: what it saves). -DCMAKE_UNITY_BUILD=OFF compiles file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(QuadfaultWarnings)
include(QuadfaultDependencies)
include(QuadfaultInstallDirs)
include(QuadfaultPlugins)

# Which library folders to configure (a subset builds one layer alone, e.g. -DQUADFAULT_MODULES=core).
set(QUADFAULT_MODULES "core;plant;faults;reports" CACHE STRING "Library folders to build, in dependency order")
foreach(module IN LISTS QUADFAULT_MODULES)
  add_subdirectory(${module})
endforeach()
include(QuadfaultInstall)
if(QUADFAULT_BUILD_BENCH AND "plant" IN_LIST QUADFAULT_MODULES)
  add_subdirectory(bench)
endif()
if(QUADFAULT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
