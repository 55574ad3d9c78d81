# The installed package: `cmake --install` into a temporary prefix, move the prefix (the tree must be
# relocatable), then configure, build and run a consumer project against it.
set(work ${CMAKE_CURRENT_BINARY_DIR}/consumer-work)
# A sanitizer build installs instrumented libraries: the consumers build with the same flags.
list(JOIN QUADFAULT_SANITIZER_FLAGS " " consumer_flags)
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DPROJECT=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DWORK=${work} -DRUN=consumer
                 -DCXX=${CMAKE_CXX_COMPILER} "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" "-DCXX_FLAGS=${consumer_flags}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_against_install.cmake)
# COST (seconds under the sanitizers, tests/CMakeLists.txt): ctest starts these two early.
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600 RESOURCE_LOCK install_prefix COST 60)
# The example of README's "Bring your own controller": a controller of its own, registered in-process
# and flown through its matrix beside dob and bs (the gate dob-beats-pd-sse must hold), then loaded
# by the installed CLI as a plugin.
set(example_work ${CMAKE_CURRENT_BINARY_DIR}/example-work)
add_test(NAME install_example_custom_controller
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DPROJECT=${PROJECT_SOURCE_DIR}/examples/custom_controller -DWORK=${example_work} -DRUN=fly_matrix
                 "-DRUN_ARGS=${PROJECT_SOURCE_DIR}/examples/custom_controller/matrix.yaml;${example_work}/out;2"
                 -DPLUGIN=pd_plugin.so
                 -DCXX=${CMAKE_CXX_COMPILER} "-DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}" "-DCXX_FLAGS=${consumer_flags}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_against_install.cmake)
set_tests_properties(install_example_custom_controller PROPERTIES TIMEOUT 900 RESOURCE_LOCK install_prefix COST 90)
