# A controller of your own, outside the quadfault tree, against the installed package:
#   cmake -S examples/custom_controller -B build-pd -DCMAKE_PREFIX_PATH=<quadfault prefix>
#   cmake --build build-pd
# builds fly_matrix (the pd controller registered in-process, flying a matrix) and pd_plugin.so
# (the same controller for `quadfault --plugin`).
cmake_minimum_required(VERSION 3.25)
project(custom_controller LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(quadfault 0.1 REQUIRED)

add_executable(fly_matrix fly_matrix.cpp pd_controller.cpp)
target_link_libraries(fly_matrix PRIVATE quadfault::matrix)
target_compile_definitions(fly_matrix PRIVATE QUADFAULT_CATALOG_DIR="${quadfault_DATA_DIR}/faults/catalog")

# A plugin links quadfault::plugin only: quadfault's symbols come from the executable that loads it.
add_library(pd_plugin MODULE plugin.cpp pd_controller.cpp)
target_link_libraries(pd_plugin PRIVATE quadfault::plugin)
set_target_properties(pd_plugin PROPERTIES PREFIX "")
