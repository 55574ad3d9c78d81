# Runs COMMAND (a ;-list) and fails unless it exits with EXPECTED and, when given, its combined
# output contains EXPECT_TEXT. Used by the CLI tests: ctest cannot check an exact exit code itself.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL EXPECTED)
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECTED}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_TEXT AND NOT "${out}${err}" MATCHES "${EXPECT_TEXT}")
  message(FATAL_ERROR "output does not match '${EXPECT_TEXT}'\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_NO_PATH AND EXISTS "${EXPECT_NO_PATH}")
  message(FATAL_ERROR "${EXPECT_NO_PATH} was written")
endif()
