#pragma once
// A PD cascade, written outside quadfault against its installed headers: a PD position loop with
// gravity feed-forward that tilts the thrust vector exactly (no small-angle inversion), and a PD
// attitude loop on the Euler angles feeding the vehicle's mixer. It has no integrator and no
// disturbance observer, so a payload or a head wind leaves a steady-state error of about
// disturbance / kp: the fault matrix shows that beside dob and bs.
#include <quadfault/core/controller.hpp>
#include <quadfault/core/fields.hpp>
#include <quadfault/core/mixer.hpp>
#include <quadfault/core/vehicle_params.hpp>

namespace pd_example {

using quadfault::core::Need;
using quadfault::core::Range;

/// The gains, reflected by visit(): `-g kp_z_per_s2=5`, a matrix's `gains:`, `quadfault list gains pd`.
struct PdGains {
  double kp_xy_per_s2 = 2.0;   ///< horizontal position gain: a = kp e_p + kd e_v
  double kd_xy_per_s = 2.4;    ///< horizontal velocity gain (zeta = kd / (2 sqrt(kp)) = 0.85)
  double kp_z_per_s2 = 4.0;    ///< vertical position gain (natural frequency 2 rad/s)
  double kd_z_per_s = 3.2;     ///< vertical velocity gain (zeta 0.8)
  double max_tilt_rad = 0.5;   ///< largest angle between the thrust vector and the vertical
  double max_thrust_N = 22.0;  ///< collective thrust bound (4 rotors at 8000 RPM give 22.8 N, eq 34)
  double kp_att = 100.0;       ///< attitude gain: mixer input (eq 25's scaled U2..U4) per rad of error
  double kd_att = 12.0;        ///< attitude damping: mixer input per rad/s of Euler rate

  template <class V>
  void visit(V& v) {
    v.number("kp_xy_per_s2", kp_xy_per_s2, Need::optional, {"1/s^2", Range::positive(), "horizontal position gain"});
    v.number("kd_xy_per_s", kd_xy_per_s, Need::optional, {"1/s", Range::positive(), "horizontal velocity gain"});
    v.number("kp_z_per_s2", kp_z_per_s2, Need::optional, {"1/s^2", Range::positive(), "vertical position gain"});
    v.number("kd_z_per_s", kd_z_per_s, Need::optional, {"1/s", Range::positive(), "vertical velocity gain"});
    v.number("max_tilt_rad", max_tilt_rad, Need::optional, {"rad", Range::left_open(0.0, 1.2), "thrust vector tilt bound"});
    v.number("max_thrust_N", max_thrust_N, Need::optional, {"N", Range::positive(), "collective thrust bound"});
    v.number("kp_att", kp_att, Need::optional, {"1/rad", Range::positive(), "attitude gain (mixer units per rad)"});
    v.number("kd_att", kd_att, Need::optional, {"s/rad", Range::non_negative(), "attitude damping (mixer units per rad/s)"});
  }
};

/// Ground station, 50 Hz: desired acceleration a = a_r + kp (p_r - p) + kd (v_r - v) (world, Z up),
/// thrust vector f = m (a + g e_z) with its tilt bounded, attitude command from f's direction and the
/// reference heading, collective thrust |f|.
class PdPositionController final : public quadfault::core::PositionController {
 public:
  PdPositionController(const PdGains& gains, const quadfault::core::VehicleParams& nominal);
  [[nodiscard]] std::string_view name() const noexcept override { return "pd"; }
  void reset(const quadfault::core::PositionMeasurement&) noexcept override {}
  [[nodiscard]] bool step(const quadfault::core::PositionMeasurement& meas, const quadfault::core::Reference& ref,
                          double dt_s, quadfault::core::AttitudeCommand& cmd) noexcept override;
  [[nodiscard]] quadfault::core::Vec3 disturbance_estimate_W_mps2() const noexcept override {
    return quadfault::core::Vec3::Zero();
  }

 private:
  PdGains gains_;
  quadfault::core::VehicleParams vehicle_;
};

/// On board, 500 Hz: u = kp_att (q_d - q) - kd_att q' on (roll, pitch, yaw), yaw error wrapped to
/// (-pi, pi], into the vehicle's mixer (eq 25 with eq 37's gains) with the commanded thrust.
class PdAttitudeController final : public quadfault::core::AttitudeController {
 public:
  explicit PdAttitudeController(const PdGains& gains);
  [[nodiscard]] std::string_view name() const noexcept override { return "pd-attitude"; }
  void reset() noexcept override {}
  [[nodiscard]] bool step(const quadfault::core::AttitudeMeasurement& meas, const quadfault::core::AttitudeCommand& cmd,
                          double dt_s, quadfault::core::RotorSpeedCommand& out) noexcept override;

 private:
  PdGains gains_;
  quadfault::core::Mixer mixer_;
};

/// Registers "pd" (what the example's executable and its plugin both call).
void register_pd_controller();

}  // namespace pd_example
