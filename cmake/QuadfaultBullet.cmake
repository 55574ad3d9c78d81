# quadfault::bullet: Bullet in double precision, after find_package(Bullet CONFIGS
# BulletConfig-float64.cmake) (Debian ships it beside the float build). An IMPORTED target, so the
# exported quadfault targets name it and the installed quadfaultConfig.cmake defines it again on the
# consumer's machine (this file is installed beside it).
if(NOT TARGET quadfault::bullet)
  add_library(quadfault::bullet INTERFACE IMPORTED)
  target_include_directories(quadfault::bullet SYSTEM INTERFACE "${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR}")
  target_compile_definitions(quadfault::bullet INTERFACE BT_USE_DOUBLE_PRECISION)
  foreach(lib BulletDynamics-float64 BulletCollision-float64 LinearMath-float64)
    find_library(QUADFAULT_${lib}_PATH NAMES ${lib} PATHS "${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS}" REQUIRED)
    target_link_libraries(quadfault::bullet INTERFACE "${QUADFAULT_${lib}_PATH}")
  endforeach()
endif()
