# Run-time plugins (reports/matrix/include/quadfault/matrix/plugin.hpp). Included by the build and by
# the installed quadfaultConfig.cmake.
#
# quadfault::plugin: what a plugin links. Headers only (quadfault::core's and the plugin entry point's)
# and hidden visibility: a plugin holds no copy of quadfault's code or state; its calls into
# quadfault::core (register_controller, the mixer, ...) resolve against the executable that loads it,
# so there is one registry in the process. Linking quadfault::core into a plugin instead would give
# it a registry of its own.
#
# quadfault_enable_plugins(TARGET): an executable that loads plugins exports its symbols and links
# quadfault::core's library whole, so every core symbol a plugin may call is there to resolve.
function(quadfault_enable_plugins target)
  set_property(TARGET ${target} PROPERTY ENABLE_EXPORTS ON)
  foreach(item quadfault_core quadfault::core_library)
    set_property(TARGET ${target} PROPERTY LINK_LIBRARY_OVERRIDE_${item} WHOLE_ARCHIVE)
  endforeach()
endfunction()
