#pragma once
// Where controllers are registered: a new controller is one file in core/ plus one entry in
// controller_registry.cpp.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "quadfault/core/attitude_backstepping.hpp"
#include "quadfault/core/backstepping_params.hpp"
#include "quadfault/core/controller.hpp"

namespace quadfault::core {

/// Every gain a registered controller takes, with the paper's defaults.
struct ControllerGains {
  BacksteppingParams position;
  AttitudeParams attitude;
  void validate() const;
};

struct ControllerPair {
  std::unique_ptr<PositionController> position;
  std::unique_ptr<AttitudeController> attitude;
};

/// Registered names: "dob" (DOB-backstepping, the paper's controller), "bs" (plain backstepping,
/// c1i = 0.05), "bs-hi" (plain backstepping with the paper's high integral gain c1i = 0.5).
[[nodiscard]] std::vector<std::string> controller_names();
/// The default gains of a registered controller; throws std::invalid_argument for an unknown name.
[[nodiscard]] ControllerGains default_gains(std::string_view name);
/// Sets one gain by its field name (e.g. "c1i_per_s2", "kr", "observer_limit_mps2");
/// throws std::invalid_argument naming the unknown key.
void set_gain(ControllerGains& gains, std::string_view key, double value);
/// The names set_gain accepts.
[[nodiscard]] std::vector<std::string> gain_names();
/// Builds a registered controller with the given gains (validated) for the nominal vehicle; throws
/// std::invalid_argument if the gains switch the registered law's observer on or off.
[[nodiscard]] ControllerPair make_controller(std::string_view name, const ControllerGains& gains,
                                             const VehicleParams& nominal);

}  // namespace quadfault::core
