quadfault_add_test(matrix_test SOURCES matrix_test.cpp LIBS quadfault::matrix)
quadfault_add_test(matrix_sha256_test SOURCES sha256_test.cpp LIBS quadfault::matrix)
quadfault_add_test(matrix_ranking_test SOURCES ranking_test.cpp LIBS quadfault::matrix)
quadfault_add_test(tracking_matrix_test SOURCES tracking_matrix_test.cpp LIBS quadfault::matrix)
