# The paper matrix and the robustness sweeps stay byte-identical to outputs recorded from fb696d5.
quadfault_add_test(golden_matrix_test SOURCES golden_matrix_test.cpp LIBS nlohmann_json::nlohmann_json COST 160)
target_compile_definitions(golden_matrix_test PRIVATE QUADFAULT_CLI="$<TARGET_FILE:quadfault>")
add_dependencies(golden_matrix_test quadfault)
