# cmake -DCLI=quadfault -DPLUGIN=pd_plugin.so -DCATALOG=dir -DWORK=dir -P resume_digest.cmake
# Runs a 2-cell matrix with plugins: [pd_plugin.so] three times: fresh (2 flown), again (0 flown,
# 2 already done), after one byte is appended to the plugin file (a loadable file with another
# SHA-256, as another build of the plugin would be: 2 flown again); then a matrix that does not fly
# the plugin, resumed with it loaded (nothing flown again).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${PLUGIN} DESTINATION ${WORK})
get_filename_component(name ${PLUGIN} NAME)
file(WRITE ${WORK}/m.yaml "name: resume\nplugins: [${name}]\nscenarios: [climb-payload]\ncontrollers: [pd, dob]\n")
function(run_expect flown done)
  execute_process(COMMAND ${CLI} matrix run ${WORK}/m.yaml --catalog ${CATALOG} --out ${WORK}/out
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0 OR NOT err MATCHES "2 cells, ${flown} flown, ${done} already done")
    message(FATAL_ERROR "expected ${flown} flown, ${done} already done; exit ${code}\n${out}\n${err}")
  endif()
endfunction()
run_expect(2 0)
run_expect(0 2)
file(APPEND ${WORK}/${name} "x")
run_expect(2 0)
# A plugin loaded but not flown is not in the digest: passing it did make every cell fly again (and
# kept shards run with other --plugin options from merging).
file(WRITE ${WORK}/unused.yaml "name: unused\nscenarios: [climb-payload]\ncontrollers: [dob]\n")
foreach(options "" "--plugin;${WORK}/${name}")
  execute_process(COMMAND ${CLI} ${options} matrix run ${WORK}/unused.yaml --catalog ${CATALOG} --out ${WORK}/unused
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(options STREQUAL "")
    set(expected "1 cells, 1 flown, 0 already done")
  else()
    set(expected "1 cells, 0 flown, 1 already done")
  endif()
  if(NOT code EQUAL 0 OR NOT err MATCHES "${expected}")
    message(FATAL_ERROR "with '${options}': expected '${expected}'; exit ${code}\n${out}\n${err}")
  endif()
endforeach()
