#include "quadfault/core/controller_registry.hpp"

#include <functional>
#include <map>
#include <stdexcept>

#include "quadfault/core/backstepping_position.hpp"

namespace quadfault::core {

namespace {

struct Registration {
  std::string name;
  std::function<ControllerGains()> defaults;
};

/// The registered controllers. All share the attitude loop of eq 23-25 and the trajectory law of
/// eq 13-21; they differ in the observer and the integral gain (section 5, Fig 7a).
const std::vector<Registration>& registrations() {
  static const std::vector<Registration> kRegistry = {
      {"dob", [] { return ControllerGains{}; }},
      {"bs",
       [] {
         ControllerGains g;
         g.position.use_observer = false;
         return g;
       }},
      {"bs-hi",
       [] {
         ControllerGains g;
         g.position.use_observer = false;
         g.position.c1i_per_s2 = 0.5;
         return g;
       }},
  };
  return kRegistry;
}

using GainField = std::function<double&(ControllerGains&)>;

const std::map<std::string, GainField, std::less<>>& gain_fields() {
  static const std::map<std::string, GainField, std::less<>> kFields = {
      {"c1p_per_s", [](ControllerGains& g) -> double& { return g.position.c1p_per_s; }},
      {"c1i_per_s2", [](ControllerGains& g) -> double& { return g.position.c1i_per_s2; }},
      {"c2_per_s", [](ControllerGains& g) -> double& { return g.position.c2_per_s; }},
      {"observer_bandwidth_radps", [](ControllerGains& g) -> double& { return g.position.observer_bandwidth_radps; }},
      {"observer_limit_mps2", [](ControllerGains& g) -> double& { return g.position.observer_limit_mps2; }},
      {"max_tilt_rad", [](ControllerGains& g) -> double& { return g.position.limits.max_tilt_rad; }},
      {"min_thrust_N", [](ControllerGains& g) -> double& { return g.position.limits.min_thrust_N; }},
      {"max_thrust_N", [](ControllerGains& g) -> double& { return g.position.limits.max_thrust_N; }},
      {"ka_per_s", [](ControllerGains& g) -> double& { return g.attitude.ka_per_s; }},
      {"kr", [](ControllerGains& g) -> double& { return g.attitude.kr; }},
      {"thrust_gain_rpm", [](ControllerGains& g) -> double& { return g.attitude.mixer.thrust_gain_rpm; }},
      {"roll_gain_rpm", [](ControllerGains& g) -> double& { return g.attitude.mixer.roll_gain_rpm; }},
      {"pitch_gain_rpm", [](ControllerGains& g) -> double& { return g.attitude.mixer.pitch_gain_rpm; }},
      {"yaw_gain_rpm", [](ControllerGains& g) -> double& { return g.attitude.mixer.yaw_gain_rpm; }},
  };
  return kFields;
}

const Registration& find(std::string_view name) {
  for (const auto& r : registrations())
    if (r.name == name) return r;
  std::string known;
  for (const auto& r : registrations()) known += (known.empty() ? "" : ", ") + r.name;
  throw std::invalid_argument("unknown controller '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace

void ControllerGains::validate() const {
  position.validate();
  attitude.validate();
}

std::vector<std::string> controller_names() {
  std::vector<std::string> names;
  for (const auto& r : registrations()) names.push_back(r.name);
  return names;
}

ControllerGains default_gains(std::string_view name) { return find(name).defaults(); }

std::vector<std::string> gain_names() {
  std::vector<std::string> names;
  for (const auto& [key, field] : gain_fields()) names.push_back(key);
  return names;
}

void set_gain(ControllerGains& gains, std::string_view key, double value) {
  const auto it = gain_fields().find(key);
  if (it == gain_fields().end()) {
    std::string known;
    for (const auto& n : gain_names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown gain '" + std::string(key) + "' (known: " + known + ")");
  }
  it->second(gains) = value;
}

ControllerPair make_controller(std::string_view name, const ControllerGains& gains,
                               const VehicleParams& nominal) {
  const Registration& reg = find(name);
  gains.validate();
  // The name says which law runs: gains may tune it but not switch the observer on or off.
  if (gains.position.use_observer != reg.defaults().position.use_observer)
    throw std::invalid_argument("controller '" + reg.name + "': gains.position.use_observer = " +
                                (gains.position.use_observer ? "true" : "false") + " contradicts the registration");
  ControllerPair pair;
  pair.position = std::make_unique<BacksteppingPositionController>(reg.name, nominal, gains.position);
  pair.attitude = std::make_unique<AttitudeBacksteppingController>(gains.attitude);
  return pair;
}

}  // namespace quadfault::core
