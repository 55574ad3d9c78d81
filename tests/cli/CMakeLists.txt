# The quadfault CLI's exit codes (0 gates hold, 1 a gate fails, 2 bad input, 3 internal error) and
# its clear errors, end to end.
set(data ${PROJECT_SOURCE_DIR}/tests/data)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)

# quadfault_cli_test(NAME EXPECTED TEXT_REGEX ARGS...)
function(quadfault_cli_test name expected text)
  add_test(NAME cli_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:quadfault>;${ARGN}" -DEXPECTED=${expected}
                   -DEXPECT_TEXT=${text} -DEXPECT_NO_PATH=${out}/${name}-never -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()

# The small matrix has a gate no controller can hold: exit 1, and the gate is named.
quadfault_cli_test(matrix_gate_fails 1 "gate impossible +FAILS" matrix run ${data}/matrix/small.yaml
                   --out ${out}/small --catalog ${data}/matrix --no-resume)
# A matrix without its impossible gate holds: exit 0.
quadfault_cli_test(matrix_gates_hold 0 "gate no-divergence +holds" matrix run ${data}/matrix/holds.yaml
                   --out ${out}/holds --catalog ${data}/matrix --no-resume)
# Bad input: exit 2 with file:line:column and key, nothing written.
quadfault_cli_test(matrix_bad_file 2 "bad_gate.yaml:4:[0-9]+: key 'gates\\[0\\].metric'" matrix run
                   ${data}/matrix/bad_gate.yaml --out ${out}/matrix_bad_file-never --catalog ${data}/matrix)
quadfault_cli_test(scenario_bad_file 2 "unknown_top_key.yaml:9:1: key 'colour'" fly
                   ${data}/scenarios/malformed/unknown_top_key.yaml -o ${out}/scenario_bad_file-never)
quadfault_cli_test(bad_shard 2 "--shard '3/2'" matrix run ${data}/matrix/small.yaml --out ${out}/bad_shard-never
                   --catalog ${data}/matrix --shard 3/2)
quadfault_cli_test(bad_gain 2 "unknown gain 'c9'" fly -g c9=1 -o ${out}/bad_gain-never)
# A merge of an incomplete set of shards: exit 2, the missing shard named.
add_test(NAME cli_merge_missing_shard_setup
         COMMAND $<TARGET_FILE:quadfault> matrix run ${data}/matrix/small.yaml --out ${out}/shard1 --catalog ${data}/matrix --shard 1/2)
quadfault_cli_test(merge_missing_shard 2 "shard 2/2 is missing" matrix merge ${data}/matrix/small.yaml
                   --out ${out}/merge_missing_shard-never --catalog ${data}/matrix ${out}/shard1)
set_tests_properties(cli_merge_missing_shard PROPERTIES DEPENDS cli_merge_missing_shard_setup)
# The fly command writes its trace.
quadfault_cli_test(fly_writes_trace 0 "dob: completed at t = 10.000 s" fly -o ${out}/trace.csv)
# An output folder that cannot be written is an internal error (exit 3) with the path named.
quadfault_cli_test(unwritable_output 3 "internal error: .*/proc/quadfault" matrix run ${data}/matrix/holds.yaml
                   --out /proc/quadfault --catalog ${data}/matrix)
# The registry as the CLI shows it: version and source digest, controllers with citations, gains
# with default, unit and meaning, an unknown controller named with the known ones (exit 2), and a
# gain error naming controller.gain = value and the rule (exit 2).
quadfault_cli_test(version 0 "quadfault [0-9]+\\.[0-9]+\\.[0-9]+ \\(source digest [0-9a-f]+\\)" --version)
quadfault_cli_test(list_controllers 0 "dob\tDOB-backstepping[^\n]*\tDong, Gu, Zhu, Ding \\(2014\\)" list controllers)
quadfault_cli_test(list_gains 0 "c1i_per_s2\t0\\.5\t1/s\\^2\tc1i of eq 15" list gains bs-hi)
quadfault_cli_test(list_gains_unknown 2 "unknown controller 'pd' \\(known: [^)]*dob" list gains pd)
quadfault_cli_test(gain_out_of_range 2 "dob\\.c1p_per_s = -1: must be > 0" fly -g c1p_per_s=-1 -o ${out}/gain_out_of_range-never)
