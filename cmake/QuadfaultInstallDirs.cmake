# Install folders (GNUInstallDirs). The data folders keep the source tree's relative layout, so
# paper.yaml's `catalog: ../../faults/catalog` holds in P/share/quadfault too; the CLI finds them from
# its own location through QUADFAULT_DATA_DIR_FROM_BIN (reports/cli/data_dirs.cpp).
include(GNUInstallDirs)
set(QUADFAULT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/quadfault)
set(QUADFAULT_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/quadfault)
file(RELATIVE_PATH QUADFAULT_DATA_DIR_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${QUADFAULT_INSTALL_DATADIR})
