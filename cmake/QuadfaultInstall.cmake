# `cmake --install build [--prefix P]`: headers, static libraries, the quadfault CLI with the scenario
# catalog and the matrices, and a relocatable CMake package (P/lib/cmake/quadfault) exporting
# quadfault::core, ::plant, ::faults, ::reports, ::matrix. Consumers: find_package(quadfault REQUIRED).
# The folders: cmake/QuadfaultInstallDirs.cmake.
include(CMakePackageConfigHelpers)

# quadfault::core is quadfault_core_api (core/CMakeLists.txt: the library plus the registrations,
# linked whole), over quadfault::core_library and quadfault::controllers.
set(exported quadfault_warnings quadfault_core_api quadfault_core)
set_target_properties(quadfault_core PROPERTIES EXPORT_NAME core_library)
foreach(module controllers plant faults reports matrix plugin)
  if(TARGET quadfault_${module})
    set_target_properties(quadfault_${module} PROPERTIES EXPORT_NAME ${module})
    list(APPEND exported quadfault_${module})
  endif()
endforeach()
set_target_properties(quadfault_warnings PROPERTIES EXPORT_NAME warnings)
install(TARGETS ${exported} EXPORT quadfaultTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(target IN LISTS exported)
  get_target_property(dir ${target} SOURCE_DIR)
  if(target MATCHES "^quadfault_(warnings|core|plugin)$")
    continue()
  endif()
  if(EXISTS ${dir}/include)
    install(DIRECTORY ${dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endforeach()
if(TARGET quadfault)
  install(TARGETS quadfault RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/faults/catalog ${PROJECT_SOURCE_DIR}/faults/tracking ${PROJECT_SOURCE_DIR}/faults/failures
          DESTINATION ${QUADFAULT_INSTALL_DATADIR}/faults)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/reports/matrices DESTINATION ${QUADFAULT_INSTALL_DATADIR}/reports)
endif()

install(DIRECTORY ${QUADFAULT_GENERATED_INCLUDE_DIR}/ ${QUADFAULT_FAULTS_GENERATED_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT quadfaultTargets NAMESPACE quadfault:: DESTINATION ${QUADFAULT_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/quadfaultConfig.cmake.in
  ${PROJECT_BINARY_DIR}/quadfaultConfig.cmake
  INSTALL_DESTINATION ${QUADFAULT_INSTALL_CMAKEDIR}
  PATH_VARS QUADFAULT_INSTALL_DATADIR CMAKE_INSTALL_BINDIR)
# 0.x: a minor version may change the interfaces, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/quadfaultConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/quadfaultConfig.cmake ${PROJECT_BINARY_DIR}/quadfaultConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/QuadfaultBullet.cmake ${PROJECT_SOURCE_DIR}/cmake/QuadfaultPlugins.cmake
        DESTINATION ${QUADFAULT_INSTALL_CMAKEDIR})
