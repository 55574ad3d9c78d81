# The quadfault CLI's exit codes (0 gates hold, 1 a gate fails, 2 bad input, 3 internal error) and
# its clear errors, end to end.
set(data ${PROJECT_SOURCE_DIR}/tests/data)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)

# quadfault_cli_test(NAME EXPECTED TEXT_REGEX [UNCHANGED PATH] [FILE PATH FILE_LINES N [FILE_TEXT REGEX]] ARGS...)
# UNCHANGED: a file or folder the run must leave as it was; FILE: a file the run must write, with
# N lines matching REGEX (expect_exit.cmake).
function(quadfault_cli_test name expected text)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "UNCHANGED;FILE;FILE_LINES;FILE_TEXT" "")
  set(checks -DEXPECT_NO_PATH=${out}/${name}-never)
  if(DEFINED arg_UNCHANGED)
    list(APPEND checks -DEXPECT_UNCHANGED=${arg_UNCHANGED})
  endif()
  if(DEFINED arg_FILE)
    list(APPEND checks -DEXPECT_FILE=${arg_FILE} -DEXPECT_FILE_LINES=${arg_FILE_LINES})
  endif()
  if(DEFINED arg_FILE_TEXT)
    list(APPEND checks -DEXPECT_FILE_TEXT=${arg_FILE_TEXT})
  endif()
  add_test(NAME cli_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:quadfault>;${arg_UNPARSED_ARGUMENTS}" -DEXPECTED=${expected}
                   "-DEXPECT_TEXT=${text}" ${checks} -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endfunction()

# The small matrix has a gate no controller can hold: exit 1, and the gate is named.
quadfault_cli_test(matrix_gate_fails 1 "gate impossible +FAILS" matrix run ${data}/matrix/small.yaml
                   --out ${out}/small --catalog ${data}/matrix --no-resume)
# A matrix without its impossible gate holds: exit 0.
# The gnuplot probe runs in the output folder: a TMPDIR that is no folder gave exit 3 after every
# cell had flown, with half the outputs written. Exit 1 (a gate fails) comes after every output.
add_test(NAME cli_matrix_bad_tmpdir
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${CMAKE_COMMAND};-E;env;TMPDIR=${out}/no-such-tmpdir;$<TARGET_FILE:quadfault>;matrix;run;${data}/matrix/small.yaml;--no-resume;--out;${out}/bad-tmpdir"
                 -DEXPECTED=1 "-DEXPECT_TEXT=gate impossible +FAILS" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# A folder holding another matrix's outputs is refused before anything flies, in run and in merge.
add_test(NAME cli_matrix_other_matrix_folder
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=sh;-c;rm -rf \"$4\" && \"$1\" matrix run \"$2\" --out \"$4\" >/dev/null 2>&1 && \"$1\" matrix run \"$3\" --out \"$4\";sh;$<TARGET_FILE:quadfault>;${data}/matrix/holds.yaml;${data}/matrix/small.yaml;${out}/other-matrix"
                 -DEXPECTED=2 "-DEXPECT_TEXT=error: the output folder '.*other-matrix' holds the outputs of another matrix, 'holds'"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
add_test(NAME cli_matrix_merge_into_other_matrix_folder
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=sh;-c;rm -rf \"$4\" \"$5\" && \"$1\" matrix run \"$2\" --out \"$4\" >/dev/null 2>&1 && \"$1\" matrix run \"$3\" --shard 1/1 --out \"$5\" >/dev/null 2>&1 && \"$1\" matrix merge \"$3\" --out \"$4\" \"$5\";sh;$<TARGET_FILE:quadfault>;${data}/matrix/holds.yaml;${data}/matrix/small.yaml;${out}/other-merge;${out}/other-merge-shard"
                 -DEXPECTED=2 "-DEXPECT_TEXT=error: the output folder '.*other-merge' holds the outputs of another matrix, 'holds'"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
# A matrix without a paper study prints no empty table against the paper: stdout starts with its gates.
file(WRITE ${out}/no-paper.yaml "name: no-paper\ncatalog: ${data}/matrix\nscenarios: [hover-jitter]\ncontrollers: [dob]\ngates:\n  - {name: no-divergence, kind: no_divergence}\n")
quadfault_cli_test(matrix_without_paper_study 0 "^gate no-divergence +holds" matrix run ${out}/no-paper.yaml --no-resume
                   --out ${out}/no-paper)
quadfault_cli_test(matrix_gates_hold 0 "gate no-divergence +holds" matrix run ${data}/matrix/holds.yaml
                   --out ${out}/holds --catalog ${data}/matrix --no-resume)
# Bad input: exit 2 with file:line:column and key, nothing written.
quadfault_cli_test(matrix_bad_file 2 "bad_gate.yaml:4:[0-9]+: key 'gates\\[0\\].metric'" matrix run
                   ${data}/matrix/bad_gate.yaml --out ${out}/matrix_bad_file-never --catalog ${data}/matrix)
# Gates that are clearly wrong are bad input (exit 2 at the key), not a gate that fails or proves nothing.
foreach(case IN ITEMS "unknown-scenario|7:76: key 'gates\\[0\\]\\.scenarios\\[0\\]': value 'climb-paylod': scenario 'climb-paylod' is not in the matrix"
                      "empty-interval|7:58: key 'gates\\[0\\]\\.min': value '5': is above max \\(1\\)"
                      "compare-itself|7:71: key 'gates\\[0\\]\\.worse': value 'dob': is also better"
                      "foreign-key|7:[0-9]+: key 'gates\\[0\\]\\.metric': value 'sse_abs_pct': does not apply to a no_divergence gate")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 gate)
  list(GET parts 1 expected)
  quadfault_cli_test(gate_${gate} 2 "gates/${gate}\\.yaml:${expected}" matrix run ${data}/matrix/gates/${gate}.yaml
                     --out ${out}/gate_${gate}-never)
endforeach()
# A name with a control character is refused at parse time, the value shown escaped.
quadfault_cli_test(matrix_name_control_character 2
                   "control-name\\.yaml:2:7: key 'name': value 'x\\\\x01': contains a control character" matrix run
                   ${data}/matrix/control-name.yaml --out ${out}/matrix_name_control_character-never)
# A matrix of more cells than matrix::kMaxCells is refused with its factors, before any cell is made.
quadfault_cli_test(matrix_too_many_cells 2
                   "too-many-cells\\.yaml: key 'cells': value '120000': 10000 scenario points \\(scenarios x their sweep values\\) x 6 seeds x 2 controllers = 120000 cells, more than the limit of 100000"
                   matrix cells ${data}/matrix/too-many-cells.yaml)
quadfault_cli_test(scenario_bad_file 2 "unknown_top_key.yaml:9:1: key 'colour'" fly
                   ${data}/scenarios/malformed/unknown_top_key.yaml -o ${out}/scenario_bad_file-never)
quadfault_cli_test(bad_shard 2 "--shard '3/2'" matrix run ${data}/matrix/small.yaml --out ${out}/bad_shard-never
                   --catalog ${data}/matrix --shard 3/2)
# A sign or a space is not part of K/N (std::stoi took both).
quadfault_cli_test(shard_with_a_sign 2 "--shard '\\+1/2': expected K/N" matrix run ${data}/matrix/small.yaml
                   --out ${out}/shard_with_a_sign-never --catalog ${data}/matrix --shard +1/2)
# `matrix cells` prints the ids and writes nothing, so it takes no output folder.
quadfault_cli_test(matrix_cells_takes_no_out 2 "not expected: ${out}/matrix_cells_takes_no_out-never -o" matrix cells
                   ${data}/matrix/small.yaml --catalog ${data}/matrix -o ${out}/matrix_cells_takes_no_out-never)
quadfault_cli_test(bad_gain 2 "unknown gain 'c9'" fly -g c9=1 -o ${out}/bad_gain-never)
# A merge of an incomplete set of shards: exit 2, the missing shard named.
# The setup is a fixture: `ctest -R cli_merge_missing_shard$` runs it first, afresh (--no-resume).
add_test(NAME cli_merge_missing_shard_setup
         COMMAND $<TARGET_FILE:quadfault> matrix run ${data}/matrix/small.yaml --out ${out}/shard1 --catalog ${data}/matrix
                 --shard 1/2 --no-resume)
quadfault_cli_test(merge_missing_shard 2 "shard 2/2 is missing" matrix merge ${data}/matrix/small.yaml
                   --out ${out}/merge_missing_shard-never --catalog ${data}/matrix ${out}/shard1)
set_tests_properties(cli_merge_missing_shard_setup PROPERTIES FIXTURES_SETUP cli_shard1)
set_tests_properties(cli_merge_missing_shard PROPERTIES FIXTURES_REQUIRED cli_shard1)
# The fly command writes its trace: the built-in climb from 1 m to 2 m is 10 s of 1 kHz physics
# sampled every 20 steps, so the header and 10 / 0.02 + 1 = 501 rows, the first at t = 0 on the
# start (z = 1), the last at t = 10 with the reference at 2 m and z within its 2 % band (measured
# 2.0145 m). expect_exit.cmake removes the file before the run, so an earlier run's cannot pass.
quadfault_cli_test(fly_writes_trace 0 "dob: completed at t = 10.000 s; .*501 samples" FILE ${out}/fly_writes_trace.csv
                   FILE_LINES 502
                   FILE_TEXT "^t_s,ref_x_m,ref_y_m,ref_z_m,x_m,y_m,z_m,[^\n]*,cmd_thrust_N,mocap_age_s\n0,0,0,1,0,0,1,.*\n10,0,0,2,0,0,(1\\.9[6-9]|2\\.0[0-3]|2\\.04,|2,)[^\n]*\n$"
                   fly -o ${out}/fly_writes_trace.csv)
# The registry as the CLI shows it: version and source digest, controllers with citations, gains
# with default, unit and meaning, an unknown controller named with the known ones (exit 2), and a
# gain error naming controller.gain = value and the rule (exit 2).
quadfault_cli_test(version 0 "quadfault [0-9]+\\.[0-9]+\\.[0-9]+ \\(source digest [0-9a-f]+\\)" --version)
quadfault_cli_test(list_controllers 0 "dob\tDOB-backstepping[^\n]*\tDong, Gu, Zhu, Ding \\(2014\\)" list controllers)
quadfault_cli_test(list_gains 0 "c1i_per_s2\t0\\.5\t1/s\\^2\tc1i of eq 15" list gains bs-hi)
# Fault types as registered (faults/CMakeLists.txt): type, summary and a one-line YAML example.
quadfault_cli_test(list_faults 0 "payload_step\ta point mass[^\n]*\t\\{type: payload_step, onset_s: 3" list faults)
quadfault_cli_test(list_controllers_extra_word 2 "list controllers takes no name" list controllers dob)
# One fault type's fields, from its visit() and FieldDocs: kind, default or required, unit, meaning, rule.
quadfault_cli_test(list_fault_fields 0
                   "# thrust_ceiling: [^\n]*\n# field[^\n]*\nonset_s\tnumber\trequired\ts\tflight time[^\n]*\nend_s\toptional number\t-\ts\t[^\n]*\nrotor_index\toptional index\t-\t-\trotor 0\\.\\.3[^\n]*\nmax_speed_rpm\tnumber\trequired\tRPM\tthe rotor's top speed at onset \\(must be in \\[1, 8000\\]\\)\ndecline_rpm_per_s\tnumber\t0\tRPM/s\t[^\n]*\n# example: \\{type: thrust_ceiling"
                   list faults thrust_ceiling)
# An optional section has its own row; its required fields are required in it.
quadfault_cli_test(list_fault_section 0
                   "\nturbulence\toptional section\t-\t-\tDryden turbulence[^\n]*\nturbulence\.intensity_mps\tnumber \\(required in turbulence\\)\t-\tm/s\t"
                   list faults uniform_wind)
quadfault_cli_test(list_gains_unknown 2 "unknown controller 'pd' \\(known: [^)]*dob" list gains pd)
# A gain given twice is refused (the last value silently won), as a duplicate key in a file is.
quadfault_cli_test(gain_given_twice 2 "--gain c2_per_s=6: c2_per_s is already given \\(--gain c2_per_s=4\\)"
                   fly -g c2_per_s=4 -g c2_per_s=6 -o ${out}/gain_given_twice-never)
quadfault_cli_test(gain_out_of_range 2 "dob\\.c1p_per_s = -1: must be > 0" fly -g c1p_per_s=-1 -o ${out}/gain_out_of_range-never)
# Gains are validated once all are set: a valid pair is accepted in either order (min first was once
# refused against max's default), and a broken rule across two gains names both values.
quadfault_cli_test(gain_pair_any_order 0 "dob: completed" fly --plant reference -g min_thrust_N=25 -g max_thrust_N=30
                   -o ${out}/gain_pair_any_order.csv)
quadfault_cli_test(gain_pair_broken 2 "--gain min_thrust_N=25: dob\\.max_thrust_N = 22: must be > min_thrust_N \\(25\\)"
                   fly --plant reference -g min_thrust_N=25 -o ${out}/gain_pair_broken-never)
# The summary line of a crashed, paired flight: the crash said once, and a metric without a value
# is its status word alone, with no unit after it (it was "crashed at t = 0.723 s (crashed at t =
# 0.723 s: ...)" and "RMSE 3D flight_aborted m", "n/a % in the 0.1 m tube").
quadfault_cli_test(fly_crash_summary 0
                   "dob: crashed at t = 0\\.723 s: hit the ground at [0-9.]+ m/s [^;]*; .*SSE flight_aborted of the step, RMSE on z flight_aborted; RMSE 3D flight_aborted \\(x flight_aborted, y flight_aborted, z flight_aborted\\), max path error flight_aborted, time in the 0\\.1 m tube flight_aborted, vibration flight_aborted, FAILED: crashed; fault-induced: RMSE 3D flight_aborted, SSE flight_aborted, peak deviation from the fault-free path flight_aborted\n"
                   fly ${PROJECT_SOURCE_DIR}/faults/catalog/fig7a.yaml --plant reference --paired -g max_thrust_N=3
                   -o ${out}/fly_crash_summary.csv)

# Issue 11: bad input and dangerous output paths are exit 2 with a located message, before anything
# is written; values are never reinterpreted.
set(scenario ${data}/matrix/hover-jitter.yaml)
file(MAKE_DIRECTORY ${out}/a-directory)
file(COPY ${scenario} DESTINATION ${out}/input-copy)
quadfault_cli_test(fly_out_is_input 2 "is the input" UNCHANGED ${out}/input-copy/hover-jitter.yaml
                   fly ${out}/input-copy/hover-jitter.yaml -o ${out}/input-copy/hover-jitter.yaml)
quadfault_cli_test(fly_out_not_regular 2 "is not a regular file" UNCHANGED ${out}/a-directory
                   fly ${scenario} -o ${out}/a-directory)
quadfault_cli_test(fly_out_directory_shaped 2 "names a directory" fly ${scenario} -o ${out}/fly_out_directory_shaped-never/)
quadfault_cli_test(fly_out_empty 2 "--out: 1 required" fly ${scenario} --out=)
# "-" is not standard output here: the outputs are written under a temporary name, then renamed.
quadfault_cli_test(fly_out_dash 2 "-o '-': standard output is not an output here" fly ${scenario} -o -)
quadfault_cli_test(matrix_out_dash 2 "--out '-': standard output is not an output here" matrix run
                   ${data}/matrix/holds.yaml --catalog ${data}/matrix --out -)
# An empty value is refused, not taken as "not given" (through sh: a CMake list drops empty words).
foreach(empty_case "seed;fly --seed ''" "catalog;matrix cells ${data}/matrix/holds.yaml --catalog ''")
  list(GET empty_case 0 option)
  list(GET empty_case 1 words)
  add_test(NAME cli_${option}_empty
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=sh;-c;\"$1\" ${words} -o ${out}/${option}_empty-never;sh;$<TARGET_FILE:quadfault>"
                   -DEXPECTED=2 "-DEXPECT_TEXT=--${option}: an empty value" -DEXPECT_NO_PATH=${out}/${option}_empty-never
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endforeach()
# list gains '' and list faults '' listed everything, as if no name were given.
foreach(what gains faults)
  add_test(NAME cli_list_${what}_empty_name
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=sh;-c;\"$1\" list ${what} '';sh;$<TARGET_FILE:quadfault>"
                   -DEXPECTED=2 "-DEXPECT_TEXT=list ${what} '': an empty name; leave it out to list every one"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake)
endforeach()
quadfault_cli_test(fly_seed_negative 2 "--seed '-1': expected an integer" fly ${scenario} --seed=-1
                   -o ${out}/fly_seed_negative-never)
quadfault_cli_test(fly_seed_too_large 2 "--seed '18446744073709551616'" fly ${scenario} --seed 18446744073709551616
                   -o ${out}/fly_seed_too_large-never)
quadfault_cli_test(fly_decimation_zero 2 "--decimation: Value 0 not in range 1 to 2147483647" fly ${scenario} --decimation 0
                   -o ${out}/fly_decimation_zero-never)
quadfault_cli_test(fly_endless_input 2 "larger than the limit of 1048576 bytes" fly /dev/zero -o ${out}/fly_endless_input-never)
quadfault_cli_test(matrix_threads_negative 2 "threads" matrix run ${data}/matrix/holds.yaml --catalog ${data}/matrix
                   -j -1 --out ${out}/matrix_threads_negative-never)
quadfault_cli_test(matrix_out_empty 2 "--out: 1 required" matrix run ${data}/matrix/holds.yaml --catalog ${data}/matrix --out=)
file(COPY ${data}/matrix/holds.yaml DESTINATION ${out}/out-is-a-file)
quadfault_cli_test(matrix_out_is_a_file 2 "exists and is not a directory" UNCHANGED ${out}/out-is-a-file/holds.yaml
                   matrix run ${data}/matrix/holds.yaml --catalog ${data}/matrix --out ${out}/out-is-a-file/holds.yaml)
# A file name that fits the file system (255 bytes) but not with the temporary suffix it is first
# written under: exit 2 before the flight (it flew, then failed as exit 3).
string(REPEAT "a" 250 long_name)
quadfault_cli_test(fly_out_name_too_long 2 "the file name is 250 bytes; .* it must be at most 219 bytes" fly ${scenario}
                   -o ${out}/${long_name})
# An --out that is a symlink to nothing: exit 2 naming its target (it was exit 3, "File exists").
file(CREATE_LINK nowhere ${out}/dangling-out SYMBOLIC)
quadfault_cli_test(matrix_out_dangling_symlink 2 "--out '.*dangling-out': is a symlink to 'nowhere', which does not exist"
                   UNCHANGED ${out}/dangling-out matrix run ${data}/matrix/holds.yaml --catalog ${data}/matrix
                   --out ${out}/dangling-out)
# --catalog wins over the file's `catalog:` (a folder that does not exist here): it was ignored.
file(WRITE ${out}/own-catalog/m.yaml "name: own-catalog\ncatalog: no-such-folder\nscenarios: [climb-payload]\ncontrollers: [dob]\n")
quadfault_cli_test(catalog_option_wins 0 "^climb-payload~dob\n$" matrix cells ${out}/own-catalog/m.yaml --catalog ${data}/matrix)
quadfault_cli_test(catalog_option_missing 2 "--catalog '.*no-such-catalog': does not exist" matrix cells
                   ${data}/matrix/holds.yaml --catalog ${out}/no-such-catalog)
quadfault_cli_test(catalog_option_not_a_folder 2 "--catalog '.*holds.yaml': is not a folder" matrix cells
                   ${data}/matrix/holds.yaml --catalog ${data}/matrix/holds.yaml)
# The catalog a file's `catalog:` names is an input: --out on it is refused, the folder unchanged.
file(COPY ${data}/matrix/climb-payload.yaml DESTINATION ${out}/files-catalog/cat)
file(WRITE ${out}/files-catalog/m.yaml "name: files-catalog\ncatalog: cat\nscenarios: [climb-payload]\ncontrollers: [dob]\n")
quadfault_cli_test(out_is_the_files_catalog 2 "--out '.*files-catalog/cat': is the input" UNCHANGED ${out}/files-catalog/cat
                   matrix run ${out}/files-catalog/m.yaml --out ${out}/files-catalog/cat)
# A catalog entry that is a symlink loop: exit 2 naming the entry (it once escaped as exit 3).
file(MAKE_DIRECTORY ${out}/loop-catalog)
file(CREATE_LINK loop.yaml ${out}/loop-catalog/loop.yaml SYMBOLIC)
quadfault_cli_test(catalog_symlink_loop 2 "all-of-catalog.yaml:3:.*loop.yaml: cannot read the catalog entry" matrix cells
                   ${data}/matrix/issue11/all-of-catalog.yaml --catalog ${out}/loop-catalog)
# A second run into a folder a run holds is refused, naming the holder; killed runs resume to the
# same bytes as an uninterrupted run (both with real processes and SIGKILL).
add_test(NAME cli_kill_resume_and_concurrent_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.sh $<TARGET_FILE:quadfault> ${data}/matrix/issue11/many.yaml
                 ${out}/kill)
# COST (seconds under the sanitizers, tests/CMakeLists.txt): ctest starts it first.
set_tests_properties(cli_kill_resume_and_concurrent_runs PROPERTIES TIMEOUT 600 COST 330)
# A garbled or truncated cell trace met by resume or merge: exit 2 naming file, line, field and
# value, nothing written (it once escaped as exit 3 after the tables were written).
add_test(NAME cli_corrupt_cell_trace
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:quadfault> -DMATRIX=${data}/matrix/holds.yaml
                 -DCATALOG=${data}/matrix -DWORK=${out}/corrupt-trace -P ${CMAKE_CURRENT_SOURCE_DIR}/corrupt_trace.cmake)
# A decimation past the flight's end records only t = 0: the line says which sample it shows (it
# called the t = 0 position "final").
quadfault_cli_test(fly_last_sample 0 "completed at t = 4.000 s; position at the last sample \\(t = 0.000 s\\)"
                   fly --plant reference ${data}/matrix/climb-payload.yaml --decimation 4001 -o ${out}/last-sample.csv)
# Outputs that cannot be created are bad input, found before anything is flown: exit 2 naming the
# folder (/proc takes no new file, even from root).
quadfault_cli_test(fly_out_unwritable 2 "-o '/proc/quadfault-never/x\\.csv': cannot create a file in '/proc'"
                   fly -o /proc/quadfault-never/x.csv)
quadfault_cli_test(matrix_out_unwritable 2 "cannot create the output folder '/proc/quadfault-never'" matrix run
                   ${data}/matrix/holds.yaml --catalog ${data}/matrix --out /proc/quadfault-never)
add_test(NAME cli_unusable_output_folder
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:quadfault> -DMATRIX=${data}/matrix/holds.yaml
                 -DCATALOG=${data}/matrix -DWORK=${out}/unusable-output -P ${CMAKE_CURRENT_SOURCE_DIR}/unusable_output.cmake)
# Issue 16: the failures matrix is deterministic across worker counts and resume.
add_test(NAME cli_failures_matrix_deterministic
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:quadfault> -DMATRIX=${PROJECT_SOURCE_DIR}/reports/matrices/failures.yaml
                 -DOUT=${out}/failures-determinism -P ${CMAKE_CURRENT_SOURCE_DIR}/failures_determinism.cmake)
set_tests_properties(cli_failures_matrix_deterministic PROPERTIES COST 310)
