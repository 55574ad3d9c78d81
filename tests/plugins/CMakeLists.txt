# Run-time plugins end to end through the CLI: the example's pd controller as a plugin loads, is
# listed and flies (fly, and a matrix naming it in `plugins:`); each failure is its message and exit 2
# with nothing written; a rebuilt plugin invalidates the resumed cells; a plugin holds no core state.
set(plugins ${CMAKE_CURRENT_BINARY_DIR}/lib)
set(data ${PROJECT_SOURCE_DIR}/tests/data)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
set(example ${PROJECT_SOURCE_DIR}/examples/custom_controller)

function(quadfault_test_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE quadfault::plugin)
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${plugins})
  add_dependencies(${name} quadfault_source_digest)
endfunction()
quadfault_test_plugin(pd_plugin ${example}/plugin.cpp ${example}/pd_controller.cpp)
foreach(broken NO_ENTRY STAMP DUPLICATE FACTORY GAIN_RULE NAME GAIN_NAME STEP_THROWS STATIC_DUP TRUNCATES_ITSELF)
  string(TOLOWER ${broken} lower)
  quadfault_test_plugin(broken_${lower} broken_plugin.cpp)
  target_compile_definitions(broken_${lower} PRIVATE BROKEN_${broken})
endforeach()
# The plugin cut after its first 4096 bytes, inside a loadable segment (the first one, 4776 bytes
# at 0, with GCC 12 and GNU ld): mapped, it killed the process with SIGBUS before the loader
# checked the segments.
add_custom_command(OUTPUT ${plugins}/truncated_pd_plugin.so DEPENDS pd_plugin
                   COMMAND sh -c "head -c 4096 \"$1\" > \"$2\"" sh $<TARGET_FILE:pd_plugin> ${plugins}/truncated_pd_plugin.so
                   VERBATIM)
# A whole copy, loaded and then named as the output (it was overwritten by the trace).
add_custom_command(OUTPUT ${plugins}/victim_pd_plugin.so DEPENDS pd_plugin
                   COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:pd_plugin> ${plugins}/victim_pd_plugin.so VERBATIM)
add_custom_target(pd_plugin_copies ALL DEPENDS ${plugins}/truncated_pd_plugin.so ${plugins}/victim_pd_plugin.so)
# A matrix naming the plugin relative to itself (both in ${plugins}).
file(WRITE ${plugins}/pd-matrix.yaml "name: pd-plugin\nplugins: [pd_plugin.so]\nscenarios: [climb-payload]\ncontrollers: [pd, dob]\ngates:\n  - {name: no-divergence, kind: no_divergence}\n")
file(WRITE ${plugins}/missing-plugin.yaml "name: missing\nplugins: [nowhere.so]\nscenarios: [climb-payload]\ncontrollers: [dob]\n")

function(plugin_cli_test name expected text)
  add_test(NAME plugin_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:quadfault>;${ARGN}" -DEXPECTED=${expected}
                   "-DEXPECT_TEXT=${text}" -DEXPECT_NO_PATH=${out}/${name}-never
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.cmake)
endfunction()
set(holds matrix run ${data}/matrix/holds.yaml --catalog ${data}/matrix --no-resume)
# A test whose command is a shell `script` with the positional arguments ARGN ($1, $2, ...): it must
# exit 0 and print a text matching `text`. (No ';' in the script: it would cut the CMake list.)
function(plugin_sh_test name text script)
  list(JOIN ARGN ";" positional)
  add_test(NAME plugin_${name}
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=sh;-c;${script};sh;${positional}" -DEXPECTED=0 "-DEXPECT_TEXT=${text}"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.cmake)
endfunction()

plugin_cli_test(lists 0 "\ndob\t.*\npd\tPD position loop" --plugin ${plugins}/pd_plugin.so list controllers)
plugin_cli_test(flies 0 "pd: completed at t = 10.000 s" --plugin ${plugins}/pd_plugin.so fly -c pd -g kp_z_per_s2=5
                -o ${out}/pd-trace.csv)
plugin_cli_test(matrix_file 0 "gate no-divergence +holds" matrix run ${plugins}/pd-matrix.yaml
                --catalog ${data}/matrix --out ${out}/pd-matrix --no-resume)
plugin_cli_test(missing_file 2 "plugin .*/nowhere.so: no such file" --plugin ${plugins}/nowhere.so ${holds}
                --out ${out}/missing_file-never)
# A symlink loop is named as one (it was "no such file").
file(MAKE_DIRECTORY ${out}/plugin-loop)
file(CREATE_LINK loop.so ${out}/plugin-loop/loop.so SYMBOLIC)
plugin_cli_test(symlink_loop 2 "plugin .*/loop.so: Too many levels of symbolic links" --plugin ${out}/plugin-loop/loop.so
                ${holds} --out ${out}/symlink_loop-never)
plugin_cli_test(folder 2 "plugin .*/lib: not a regular file \\(a folder, device or FIFO\\)" --plugin ${plugins} ${holds}
                --out ${out}/folder-never)
plugin_cli_test(not_shared_object 2 "plugin .*holds.yaml: not a shared library" --plugin ${data}/matrix/holds.yaml
                ${holds} --out ${out}/not_shared_object-never)
plugin_cli_test(truncated 2 "truncated_pd_plugin.so: truncated or damaged: its loadable segment [0-9]+ \\([0-9]+ bytes at byte [0-9]+\\) ends past the end of the 4096-byte file"
                --plugin ${plugins}/truncated_pd_plugin.so ${holds} --out ${out}/truncated-never)
# A loaded plugin library is an input: -o on it is refused and the library unchanged.
add_test(NAME plugin_out_is_the_library
         COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:quadfault>;--plugin;${plugins}/victim_pd_plugin.so;fly;-c;pd;--plant;reference;-o;${plugins}/victim_pd_plugin.so"
                 -DEXPECTED=2 "-DEXPECT_TEXT=-o '.*victim_pd_plugin.so': is the input" -DEXPECT_UNCHANGED=${plugins}/victim_pd_plugin.so
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.cmake)
# One path per --plugin: a second word after it is refused, not dropped unread.
plugin_cli_test(two_words 2 "argument was not expected: .*nowhere.so" --plugin ${plugins}/pd_plugin.so ${plugins}/nowhere.so
                ${holds} --out ${out}/two_words-never)
# A plugin's gain rule that throws a plain std::invalid_argument (no field named) is bad input, on
# the command line and in a matrix: exit 2 with the rule, not an internal error.
plugin_cli_test(gain_rule_plain 2 "error: --gain k_per_s=3: k_per_s may be anything but 3"
                --plugin ${plugins}/broken_gain_rule.so fly -c plain-rule -g k_per_s=3 -o ${out}/gain_rule_plain-never)
file(WRITE ${plugins}/gain-rule.yaml "name: gain-rule\nplugins: [broken_gain_rule.so]\nscenarios: [climb-payload]\ncontrollers: [{name: r, base: plain-rule, gains: {k_per_s: 3}}]\n")
plugin_cli_test(gain_rule_plain_matrix 2 "gain-rule.yaml:4:[0-9]+: key 'controllers\\[0\\].gains': value '{k_per_s: 3}': k_per_s may be anything but 3"
                matrix cells ${plugins}/gain-rule.yaml --catalog ${data}/matrix)
# A factory that refuses gains its rule let through is bad input (exit 2) before anything flies:
# fly said "internal error" (exit 3), a matrix flew an error cell and exited 0.
plugin_cli_test(factory_refuses_gains 2 "error: controller 'picky-factory' refuses these gains: no law for k_per_s = 5"
                --plugin ${plugins}/broken_gain_rule.so fly -c picky-factory -g k_per_s=5 -o ${out}/factory_refuses_gains-never)
file(WRITE ${plugins}/picky.yaml "name: picky\nplugins: [broken_gain_rule.so]\nscenarios: [climb-payload]\ncontrollers: [{name: p, base: picky-factory, gains: {k_per_s: 5}}]\n")
plugin_cli_test(factory_refuses_gains_matrix 2 "picky.yaml:4:[0-9]+: key 'controllers\\[0\\].gains': value '{k_per_s: 5}': controller 'picky-factory' refuses these gains: no law for k_per_s = 5"
                matrix run ${plugins}/picky.yaml --catalog ${data}/matrix --out ${out}/factory_refuses_gains_matrix-never)
plugin_cli_test(list_faults_unknown_type 2 "unknown fault type 'xyz' \\(known: payload_step, " list faults xyz)
plugin_cli_test(no_entry_point 2 "broken_no_entry.so: no entry point quadfault_plugin_entry_v1"
                --plugin ${plugins}/broken_no_entry.so ${holds} --out ${out}/no_entry_point-never)
plugin_cli_test(other_build 2 "broken_stamp.so: built against quadfault [0-9.]+ \\(sources 0000000000000000"
                --plugin ${plugins}/broken_stamp.so ${holds} --out ${out}/other_build-never)
plugin_cli_test(duplicate_name 2 "broken_duplicate.so: register_controller: controller 'dob' is already registered"
                --plugin ${plugins}/broken_duplicate.so ${holds} --out ${out}/duplicate_name-never)
plugin_cli_test(static_duplicate 2 "broken_static_dup.so: register_controller: controller 'dob' is already registered.*\\(by a static ControllerRegistration: register in QUADFAULT_PLUGIN\\(\\)\\)"
                --plugin ${plugins}/broken_static_dup.so ${holds} --out ${out}/static_duplicate-never)
plugin_cli_test(factory_throws 2 "controller 'throws': its factory throws with the default gains: no vehicle suits"
                --plugin ${plugins}/broken_factory.so ${holds} --out ${out}/factory_throws-never)
# Names the rest of the tool cannot use or print are refused when the plugin loads (they loaded, and
# broke list's lines, -g and the matrix's names).
plugin_cli_test(bad_controller_name 2 "broken_name.so: register_controller: controller 'Bad Name': the name must be non-empty, of a-z, 0-9"
                --plugin ${plugins}/broken_name.so ${holds} --out ${out}/bad_controller_name-never)
plugin_cli_test(bad_gain_name 2 "broken_gain_name.so: register_controller: controller 'odd-gain': gain 'k=1': a gain's name is non-empty printable ASCII"
                --plugin ${plugins}/broken_gain_name.so ${holds} --out ${out}/bad_gain_name-never)
plugin_cli_test(matrix_missing 2 "missing-plugin.yaml:2:[0-9]+: key 'plugins\\[0\\]'.*no such file" matrix run
                ${plugins}/missing-plugin.yaml --catalog ${data}/matrix --out ${out}/matrix_missing-never)

# An exception through a plugin's noexcept step ends the run (std::terminate): stderr names the cell
# it was flying (it named none, and every resume died at the same cell). Through sh, which reports
# the abort as exit status 134.
file(WRITE ${plugins}/step-throws.yaml "name: step-throws\nplugins: [broken_step_throws.so]\nscenarios: [climb-payload]\ncontrollers: [step-throws]\n")
plugin_sh_test(step_throws_names_the_cell
               "quadfault: ended while flying cell climb-payload~step-throws .*the attitude step threw.*exit status 134"
               "\"$1\" matrix run \"$2\" --catalog \"$3\" --out \"$4\" -j1 --no-resume 2>&1 || echo \"exit status $?\""
               $<TARGET_FILE:quadfault> ${plugins}/step-throws.yaml ${data}/matrix ${out}/step-throws)
# The loaded library is a private copy of the file's bytes: a plugin file emptied after it loaded
# (as a rebuild in place does) killed the run with SIGBUS when the plugin's code next ran. The
# plugin empties a copy of itself in its factory, then flies.
plugin_sh_test(file_rewritten_after_loading "truncates-itself: completed at t = 10.000 s.*emptied"
               "cp \"$1\" \"$2\" && QUADFAULT_TEST_TRUNCATE=\"$2\" \"$3\" --plugin \"$2\" fly -c truncates-itself -o \"$4\" && test ! -s \"$2\" && echo emptied"
               ${plugins}/broken_truncates_itself.so ${out}/truncated-copy.so $<TARGET_FILE:quadfault> ${out}/truncates-itself.csv)
# The same bytes by another path are the same plugin, loaded once: a hard link and a copy of
# pd_plugin.so beside the file itself list pd once (they said "controller 'pd' is already registered").
plugin_sh_test(same_bytes_loaded_once "^1\n$"
               "rm -f \"$3\" \"$4\" && ln \"$2\" \"$3\" && cp \"$2\" \"$4\" && \"$1\" --plugin \"$2\" --plugin \"$3\" --plugin \"$4\" list controllers | grep -c '^pd[[:space:]]'"
               $<TARGET_FILE:quadfault> ${plugins}/pd_plugin.so ${out}/pd-hard-link.so ${out}/pd-copy.so)
# Resume: the same plugin reuses every cell, a changed plugin file flies them all again.
add_test(NAME plugin_resume_digest
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:quadfault> -DPLUGIN=$<TARGET_FILE:pd_plugin>
                 -DCATALOG=${data}/matrix -DWORK=${out}/resume -P ${CMAKE_CURRENT_SOURCE_DIR}/resume_digest.cmake)
# One registry: the plugin defines no data of quadfault::core (a copy of the registry, a static of
# core), only its own and the vtables/typeinfo of the templates it instantiates.
add_test(NAME plugin_holds_no_core_state
         COMMAND ${CMAKE_COMMAND} -DPLUGIN=$<TARGET_FILE:pd_plugin> -DEXE=$<TARGET_FILE:quadfault>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/no_core_state.cmake)

# The benchmarks time a plugin's controllers like the registered ones (controller_bench --plugin).
if(TARGET controller_bench)
  add_test(NAME plugin_bench_times_its_controllers
           COMMAND ${CMAKE_COMMAND}
                   "-DCOMMAND=$<TARGET_FILE:controller_bench>;--plugin;${plugins}/pd_plugin.so;--benchmark_filter=BM_Registered/pd/full;--benchmark_min_time=0.001;--benchmark_repetitions=1"
                   -DEXPECTED=0 "-DEXPECT_TEXT=BM_Registered/pd/full/threads:1.*BM_Registered/pd/full/threads:2"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.cmake)
  add_test(NAME plugin_bench_missing_file
           COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:controller_bench>;--plugin=${plugins}/nowhere.so"
                   -DEXPECTED=2 "-DEXPECT_TEXT=plugin .*/nowhere.so: no such file"
                   -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.cmake)
endif()
