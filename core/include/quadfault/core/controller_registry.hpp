#pragma once
// Where controllers are registered. A law in the tree is its own files plus one registration, at
// namespace scope in its own .cpp under core/src/controllers/ (linked whole into every user of
// quadfault::core, so the registration object is never dropped by the linker):
//
//   const ControllerRegistration kMine{{"mine", "one-line summary", "Author (year), title"},
//                                      MyGains{}, [](const MyGains& g, const VehicleParams& v) {
//                                        return ControllerPair{std::make_unique<MyPos>(g, v),
//                                                              std::make_unique<MyAtt>(g, v)};
//                                      }};
//
// MyGains is any copyable struct with visit() (fields.hpp) naming its numbers with unit, range and
// meaning; its optional validate() states rules across fields. Everything the suite shows of a
// controller (the CLI's list and -g, a matrix's gains:, validation messages) comes from here.
// Plugins register at run time with register_controller().
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "quadfault/core/controller.hpp"
#include "quadfault/core/gain_set.hpp"
#include "quadfault/core/vehicle_params.hpp"

namespace quadfault::core {

/// What a factory builds: the ground-station position loop and the on-board attitude loop.
struct ControllerPair {
  std::unique_ptr<PositionController> position;
  std::unique_ptr<AttitudeController> attitude;
};

struct ControllerInfo {
  std::string name;       ///< unique; what -c, a matrix and the reports call it
  std::string summary;    ///< one line: the law
  std::string citation;   ///< where the law is from
};

/// Builds a controller from validated gains (of this controller) for the nominal vehicle; may throw
/// (InvalidParameter or std::invalid_argument) for gains or a vehicle it cannot work with.
using ControllerFactory = std::function<ControllerPair(const GainSet& gains, const VehicleParams& nominal)>;

/// Thrown by register_controller for a name that breaks the name rule (names.hpp: it names cells and
/// files) or is already registered, a gain name -g cannot spell, a missing factory, or the gains of
/// another controller.
class RegistrationError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Registers a controller; defaults.controller() must be info.name. Throws RegistrationError, or
/// InvalidParameter for defaults that break their own rules.
void register_controller(ControllerInfo info, GainSet defaults, ControllerFactory factory);

/// The typed form: Factory is callable as (const Gains&, const VehicleParams&) -> ControllerPair.
template <class Gains, class Factory>
  requires(!std::is_same_v<Gains, GainSet> &&
           std::is_invocable_r_v<ControllerPair, const Factory&, const Gains&, const VehicleParams&>)
void register_controller(ControllerInfo info, Gains defaults, Factory factory) {
  GainSet set = GainSet::of(info.name, std::move(defaults));
  register_controller(std::move(info), std::move(set),
                      ControllerFactory([f = std::move(factory)](const GainSet& g, const VehicleParams& v) {
                        return f(g.as<Gains>(), v);
                      }));
}

/// Keeps a static registration's RegistrationError while a plugin library loads (the plugin loader
/// holds one around dlopen), where a throw would end the program inside dlopen; the loader reports
/// it. Returns false, keeping nothing, when no plugin is loading.
bool defer_static_registration_error(const std::string& message);
/// Held by the plugin loader around dlopen: what defer_static_registration_error kept meanwhile.
class StaticRegistrationErrors {
 public:
  StaticRegistrationErrors();
  ~StaticRegistrationErrors();
  StaticRegistrationErrors(const StaticRegistrationErrors&) = delete;
  StaticRegistrationErrors& operator=(const StaticRegistrationErrors&) = delete;
  /// The first error kept, or empty.
  [[nodiscard]] const std::string& first() const noexcept;
};

/// A registration at namespace scope (static initialisation); a duplicate name, or one that breaks
/// the name rules (names.hpp), terminates the program at start-up with the RegistrationError's
/// message (in a plugin, the loader reports it).
struct ControllerRegistration {
  template <class Gains, class Factory>
  ControllerRegistration(ControllerInfo info, Gains defaults, Factory factory) {
    try {
      register_controller(std::move(info), std::move(defaults), std::move(factory));
    } catch (const std::exception& e) {  // a RegistrationError, or the gains' own rule
      if (!defer_static_registration_error(e.what())) throw;
    }
  }
};

/// The registered names, sorted.
[[nodiscard]] std::vector<std::string> controller_names();
[[nodiscard]] bool is_registered(std::string_view name);
/// Throws std::invalid_argument for an unknown name (listing the known ones), as do the two below.
[[nodiscard]] const ControllerInfo& controller_info(std::string_view name);
/// The registered default gains (the set -g and a matrix's gains: modify).
[[nodiscard]] GainSet default_gains(std::string_view name);
/// Validates the gains (which must be this controller's, e.g. from default_gains(name)) and builds.
[[nodiscard]] ControllerPair make_controller(std::string_view name, const GainSet& gains,
                                             const VehicleParams& nominal);
/// Why make_controller(name, gains, nominal) throws (its message, whatever it throws), or nullopt
/// when it builds, the pair then moved into *built when given: the probe the readers run once before
/// flying, so that gains a factory refuses are bad input, not an error in flight.
[[nodiscard]] std::optional<std::string> build_problem(std::string_view name, const GainSet& gains,
                                                       const VehicleParams& nominal, ControllerPair* built = nullptr);

}  // namespace quadfault::core
