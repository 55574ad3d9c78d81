quadfault_add_test(matrix_test SOURCES matrix_test.cpp LIBS quadfault::matrix)
