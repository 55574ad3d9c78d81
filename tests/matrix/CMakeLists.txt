# One executable for the matrix runner's tests (one unity batch, one link; ctest runs every test
# case on its own).
quadfault_add_test(matrix_test
  SOURCES matrix_test.cpp sha256_test.cpp elf_check_test.cpp ranking_test.cpp robustness_test.cpp tracking_matrix_test.cpp
          paper_claims_test.cpp
          readme_tables_test.cpp
  LIBS quadfault::matrix)
