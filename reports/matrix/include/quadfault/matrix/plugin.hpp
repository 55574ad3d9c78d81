#pragma once
// Writing a run-time plugin (`quadfault --plugin PATH.so`, or `plugins:` in a matrix file): a
// shared library that registers controllers through one versioned C entry point,
// quadfault_plugin_entry_v1, which this macro defines:
//
//   #include "quadfault/matrix/plugin.hpp"
//   QUADFAULT_PLUGIN() {
//     quadfault::core::register_controller({"mine", "one-line summary", "citation"}, MyGains{}, factory);
//   }
//
// Build it as a MODULE library linked to quadfault::plugin (headers only, hidden visibility): its
// calls into quadfault::core resolve against the executable that loads it (linked with
// quadfault_enable_plugins()), so it registers into that executable's one registry and never into a
// copy of its own. Register inside the body, not with a static ControllerRegistration: a static
// registration runs inside dlopen, before the stamp is checked (its error is reported). The loader
// (quadfault/matrix/plugin_loader.hpp) checks the stamp below before it calls the registration
// body, so a plugin built against other quadfault sources is refused rather than run against a
// different ABI; the plugin's own static initialisers (and constructors) run earlier, inside dlopen.
#include <exception>
#include <string>

#include "quadfault/matrix/source_digest.hpp"  // QUADFAULT_VERSION, QUADFAULT_SOURCE_DIGEST (generated)
#include "quadfault/core/controller_registry.hpp"  // register_controller, for the body

/// The layout of quadfault_plugin_v1 and the meaning of its members; a change of either is a new
/// entry point (quadfault_plugin_entry_v2).
#define QUADFAULT_PLUGIN_INTERFACE 1
#define QUADFAULT_PLUGIN_ENTRY_NAME "quadfault_plugin_entry_v1"

extern "C" {
/// What the entry point returns: the build stamp of the quadfault the plugin was compiled against,
/// and its registration function.
struct quadfault_plugin_v1 {
  unsigned interface_version;  ///< QUADFAULT_PLUGIN_INTERFACE
  const char* version;         ///< QUADFAULT_VERSION
  const char* source_digest;   ///< QUADFAULT_SOURCE_DIGEST
  /// Registers the plugin's controllers; nullptr on success, else the error (valid until the next call).
  const char* (*register_controllers)();
};
}

/// The entry point; the body after the macro registers the plugin's controllers. An exception from the
/// body becomes the returned message: nothing throws across the C boundary.
#define QUADFAULT_PLUGIN()                                                                                 \
  static void quadfault_plugin_body();                                                                     \
  static const char* quadfault_plugin_register() noexcept {                                                \
    static std::string error;                                                                              \
    try {                                                                                                  \
      quadfault_plugin_body();                                                                             \
      return nullptr;                                                                                      \
    } catch (const std::exception& e) {                                                                    \
      error = e.what();                                                                                    \
    } catch (...) {                                                                                        \
      error = "unknown exception";                                                                         \
    }                                                                                                      \
    return error.c_str();                                                                                  \
  }                                                                                                        \
  extern "C" __attribute__((visibility("default"))) const quadfault_plugin_v1* quadfault_plugin_entry_v1() { \
    static const quadfault_plugin_v1 info{QUADFAULT_PLUGIN_INTERFACE, QUADFAULT_VERSION, QUADFAULT_SOURCE_DIGEST, \
                                          &quadfault_plugin_register};                                    \
    return &info;                                                                                          \
  }                                                                                                        \
  static void quadfault_plugin_body()
