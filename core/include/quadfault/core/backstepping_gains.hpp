#pragma once
// The gains of the paper's controllers (dob, bs, bs-hi; registered in
// core/src/controllers/backstepping_registration.cpp): the trajectory law of eq 13-22 and the
// attitude law of eq 23-25, with the paper's values (eq 37-39).
#include "quadfault/core/attitude_backstepping.hpp"
#include "quadfault/core/backstepping_params.hpp"
#include "quadfault/core/controller_registry.hpp"

namespace quadfault::core {

struct BacksteppingGains {
  BacksteppingParams position;
  AttitudeParams attitude;

  /// Plain backstepping (w~ = 0 in eq 21) with the integral gain c1i of eq 15.
  [[nodiscard]] static BacksteppingGains plain(double c1i_per_s2) {
    BacksteppingGains g;
    g.position.use_observer = false;
    g.position.c1i_per_s2 = c1i_per_s2;
    return g;
  }
  void validate() const {
    position.validate();
    attitude.validate();
  }
  template <class V>
  void visit(V& v) {
    position.visit(v);
    position.limits.visit(v);
    attitude.visit(v);
    attitude.mixer.visit(v);
  }
};

/// The factory of the paper's laws: the backstepping position loop named `name` and the attitude
/// backstepping with its mixer.
[[nodiscard]] std::function<ControllerPair(const BacksteppingGains&, const VehicleParams&)> backstepping_factory(
    std::string name);

}  // namespace quadfault::core
