// The plugins the failure tests load, one per BROKEN_* definition (tests/plugins/CMakeLists.txt):
//   BROKEN_NO_ENTRY    a shared library without quadfault's entry point
//   BROKEN_STAMP       the entry point with another build's source digest
//   BROKEN_DUPLICATE   registers a name the executable already has ("dob")
//   BROKEN_FACTORY     registers a controller whose factory throws
#include <stdexcept>

#include "quadfault/matrix/plugin.hpp"

#if defined(BROKEN_NO_ENTRY)
extern "C" __attribute__((visibility("default"))) int not_a_quadfault_plugin() { return 1; }
#elif defined(BROKEN_STAMP)
extern "C" __attribute__((visibility("default"))) const quadfault_plugin_v1* quadfault_plugin_entry_v1() {
  static const quadfault_plugin_v1 info{QUADFAULT_PLUGIN_INTERFACE, QUADFAULT_VERSION,
                                        "0000000000000000000000000000000000000000000000000000000000000000",
                                        [] { return static_cast<const char*>(nullptr); }};
  return &info;
}
#else
namespace {
struct NoGains {
  template <class V>
  void visit(V&) {}
};
}  // namespace
QUADFAULT_PLUGIN() {
#if defined(BROKEN_DUPLICATE)
  quadfault::core::register_controller({"dob", "a second dob", "none"}, NoGains{},
                                       [](const NoGains&, const quadfault::core::VehicleParams&) {
                                         return quadfault::core::ControllerPair{};
                                       });
#elif defined(BROKEN_FACTORY)
  quadfault::core::register_controller({"throws", "a factory that throws", "none"}, NoGains{},
                                       [](const NoGains&, const quadfault::core::VehicleParams&)
                                           -> quadfault::core::ControllerPair {
                                         throw std::runtime_error("no vehicle suits this controller");
                                       });
#endif
}
#endif
