# cmake -DBUILD_DIR=<quadfault build> -DSOURCE_DIR=<quadfault source> -DPROJECT=<consumer source>
#       -DWORK=<scratch dir> -DRUN=<executable> [-DRUN_ARGS=a;b] -DCXX=<compiler> [-DLAUNCHER=ccache]
#       [-DCXX_FLAGS=<flags the installed libraries need, e.g. the sanitizer build's>]
#       [-DPLUGIN=<module PROJECT builds>] -P build_against_install.cmake
# Installs BUILD_DIR into WORK/staged, moves it to WORK/moved (so nothing may point back at the
# staged prefix), checks that no installed CMake file or header names the build or source tree, then
# configures and builds PROJECT against WORK/moved and runs its RUN with RUN_ARGS. With PLUGIN, the
# installed CLI loads it: `list controllers` names pd and `fly -c pd` completes.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "`${ARGN}` exited ${code}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/staged)
file(RENAME ${WORK}/staged ${WORK}/moved)
set(prefix ${WORK}/moved)

file(GLOB_RECURSE texts ${prefix}/*.cmake ${prefix}/*.hpp)
foreach(f IN LISTS texts)
  file(READ ${f} text)
  foreach(tree ${BUILD_DIR} ${SOURCE_DIR} ${WORK}/staged)
    string(FIND "${text}" "${tree}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${f} names ${tree}: the installed tree is not relocatable")
    endif()
  endforeach()
endforeach()
foreach(f lib/cmake/quadfault/quadfaultConfig.cmake lib/cmake/quadfault/quadfaultConfigVersion.cmake
          include/quadfault/core/controller.hpp bin/quadfault share/quadfault/faults/catalog/fig7a.yaml)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()

set(config_args -S ${PROJECT} -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
                -DCMAKE_CXX_COMPILER=${CXX})
if(LAUNCHER)
  list(APPEND config_args -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
if(CXX_FLAGS)
  list(APPEND config_args "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
run(${CMAKE_COMMAND} ${config_args})
run(${CMAKE_COMMAND} --build ${WORK}/build -j2)
run(${WORK}/build/${RUN} ${RUN_ARGS})
message(STATUS "${last_output}")
# The example's own rule for bad input, exit 2 (it was 3): a THREADS that is not a number, an
# OUT_DIR that cannot be created.
if(RUN STREQUAL "fly_matrix")
  list(GET RUN_ARGS 0 matrix_file)
  foreach(bad_args "${matrix_file};${WORK}/out-never;abc" "${matrix_file};/dev/null/out;1")
    execute_process(COMMAND ${WORK}/build/fly_matrix ${bad_args} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT code EQUAL 2 OR err MATCHES "internal error")
      message(FATAL_ERROR "fly_matrix ${bad_args}: exit ${code}, expected 2 (bad input)\n${out}${err}")
    endif()
  endforeach()
endif()
if(PLUGIN)
  set(cli ${prefix}/bin/quadfault --plugin ${WORK}/build/${PLUGIN})
  run(${cli} list controllers)
  if(NOT last_output MATCHES "(^|\n)pd\t")
    message(FATAL_ERROR "the installed CLI with ${PLUGIN} does not list pd:\n${last_output}")
  endif()
  run(${cli} fly -c pd -o ${WORK}/pd-trace.csv)
  if(NOT last_output MATCHES "pd: completed")
    message(FATAL_ERROR "pd did not complete its flight:\n${last_output}")
  endif()
  message(STATUS "${last_output}")
endif()
