// The same controller as a run-time plugin:  quadfault --plugin build/pd_plugin.so matrix run ...
#include <quadfault/matrix/plugin.hpp>

#include "pd_controller.hpp"

QUADFAULT_PLUGIN() { pd_example::register_pd_controller(); }
