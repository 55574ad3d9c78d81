# One INTERFACE target carries the project's warning flags; every quadfault target links it.
add_library(quadfault_warnings INTERFACE)
add_library(quadfault::warnings ALIAS quadfault_warnings)
target_compile_options(quadfault_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(QUADFAULT_WERROR)
  target_compile_options(quadfault_warnings INTERFACE -Werror)
endif()
