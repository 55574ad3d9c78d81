# A consumer of the installed package (tests/install/CMakeLists.txt builds it from a moved prefix):
# it links quadfault::matrix (which brings ::reports, ::faults, ::plant, ::core) and flies a cell of
# the installed paper matrix.
cmake_minimum_required(VERSION 3.25)
project(quadfault_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(quadfault 0.1 REQUIRED)
foreach(t core plant faults reports matrix)
  if(NOT TARGET quadfault::${t})
    message(FATAL_ERROR "the package does not define quadfault::${t}")
  endif()
endforeach()
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE quadfault::matrix)
target_compile_definitions(consumer PRIVATE QUADFAULT_DATA_DIR="${quadfault_DATA_DIR}")
