# Every dependency through find_package; Debian 12 packages provide all of them (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
if(QUADFAULT_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(QUADFAULT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Bullet in double precision (quadfault::bullet; the installed quadfaultConfig.cmake does the same).
find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
include(QuadfaultBullet)
