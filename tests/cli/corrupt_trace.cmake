# cmake -DCLI=<quadfault> -DMATRIX=<matrix.yaml> -DCATALOG=<dir> -DWORK=<scratch dir> -P corrupt_trace.cmake
# A cell trace under OUT/cells that is garbled or truncated (issue 11, item 9): `matrix run` (resume)
# and `matrix merge` exit 2 naming the file, the line, the field and the value, and write nothing:
# no output table of the run, no merged folder. The cells come from a one-shard run (cells and
# manifest only), so any output file that appears was written by the failing command.
function(quadfault run_code)  # quadfault(EXPECTED_CODE ARGS...): runs the CLI, sets `output`
  execute_process(COMMAND ${CLI} ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL run_code)
    message(FATAL_ERROR "`quadfault ${ARGN}` exited ${code}, expected ${run_code}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(shard ${WORK}/shard)
quadfault(0 matrix run ${MATRIX} --catalog ${CATALOG} --out ${shard} --shard 1/1)
file(GLOB traces ${shard}/cells/*.trace.csv)
list(GET traces 0 trace)
file(READ ${trace} pristine)
string(REGEX MATCHALL "[^\n]*\n" rows "${pristine}")
list(LENGTH rows row_count)
if(row_count LESS 4)
  message(FATAL_ERROR "${trace}: ${row_count} rows, the test needs a trace of at least 3 samples")
endif()
list(SUBLIST rows 0 3 head)
list(JOIN head "" head)
list(GET rows 3 row4)
math(EXPR samples "${row_count} - 1")  # the header is a row

# Every corruption: the text that replaces the trace, then what the message must say.
set(cases
    "cut inside a row|${head}0.25,0,0|trace.csv:4: value '0.25,0,0': the row has no line end"
    "garbled number|${head}0.25,0,0,0,1.5e,${row4}|trace.csv:4: field 'x_m' \\(column 5\\): value '1.5e': not a number"
    "cut after a whole row|${head}|trace.csv:4: value '2 samples, the last at t_s = [0-9.e-]+': the cell file .* records ${samples} samples")
foreach(case IN LISTS cases)
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 what)
  list(GET parts 1 text)
  list(GET parts 2 expected)
  file(WRITE ${trace} "${text}")
  quadfault(2 matrix run ${MATRIX} --catalog ${CATALOG} --out ${shard})
  if(NOT output MATCHES "error: [^\n]*${expected}")
    message(FATAL_ERROR "${what}: `matrix run` says\n${output}\nexpected '${expected}'")
  endif()
  foreach(written results.md results.csv gates.md index.md)
    if(EXISTS ${shard}/${written})
      message(FATAL_ERROR "${what}: `matrix run` wrote ${shard}/${written} before it failed")
    endif()
  endforeach()
  quadfault(2 matrix merge ${MATRIX} --catalog ${CATALOG} --out ${WORK}/merged ${shard})
  if(NOT output MATCHES "error: [^\n]*${expected}")
    message(FATAL_ERROR "${what}: `matrix merge` says\n${output}\nexpected '${expected}'")
  endif()
  if(EXISTS ${WORK}/merged)
    message(FATAL_ERROR "${what}: `matrix merge` created ${WORK}/merged before it failed")
  endif()
  message(STATUS "${what}: exit 2, ${output}")
endforeach()
# The pristine trace again.
file(WRITE ${trace} "${pristine}")
# A cell file copied under another cell's name (a file the runner cannot have written): exit 2 at
# its id, nothing written; it was once read as the other cell's result, a duplicate row.
file(GLOB cell_files ${shard}/cells/*.json)
list(GET cell_files 0 first_cell)
list(GET cell_files 1 second_cell)
file(READ ${second_cell} second_text)
file(COPY_FILE ${first_cell} ${second_cell})
get_filename_component(second_id ${second_cell} NAME_WLE)
set(expected "${second_id}.json: key 'id': value '[^']+': the file of cell ${second_id} records another cell")
quadfault(2 matrix run ${MATRIX} --catalog ${CATALOG} --out ${shard})
if(NOT output MATCHES "error: [^\n]*${expected}" OR EXISTS ${shard}/results.md)
  message(FATAL_ERROR "a cell file under another cell's name: `matrix run` says\n${output}\nexpected '${expected}', nothing written")
endif()
quadfault(2 matrix merge ${MATRIX} --catalog ${CATALOG} --out ${WORK}/merged ${shard})
if(NOT output MATCHES "error: [^\n]*${expected}" OR EXISTS ${WORK}/merged)
  message(FATAL_ERROR "a cell file under another cell's name: `matrix merge` says\n${output}\nexpected '${expected}', nothing written")
endif()
message(STATUS "a cell file under another cell's name: exit 2, ${output}")
file(WRITE ${second_cell} "${second_text}")
# Every file restored: the run resumes every cell and writes the outputs.
quadfault(0 matrix run ${MATRIX} --catalog ${CATALOG} --out ${shard})
if(NOT output MATCHES "0 flown, [0-9]+ already done")
  message(FATAL_ERROR "the restored trace did not resume:\n${output}")
endif()
