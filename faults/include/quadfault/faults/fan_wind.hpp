#pragma once
// Fan wind (section 5.3.4, eq 40): an electric fan at (-0.6, 0, 0.85) m blowing along +X.
//
// On the jet axis the speed is the paper's quadratic fit V_w = c2 x^2 + c1 x + c0 (eq 40: c2 = 1.4,
// c1 = -2.0, c0 = 2.4, m/s), where x is the world position projected on the jet direction; for the
// paper's fan (direction +X) x is the world X coordinate. That reading gives V_w(-0.6) = 4.10 m/s at
// the fan falling to 1.69 m/s at the vertex x = 0.714 m, as a jet does; the paper's quoted
// V_w(-0.25) ~ 2.8 m/s is 2.99 m/s with the printed coefficients (7 % apart; the coefficients are
// rounded). Reading x as the distance from the fan instead gives 1.87 m/s there, further off.
// Behind the fan the field is zero; past fit_end_m (the end of the measured range, default the
// vertex) the quadratic would rise again, so the speed holds at its value there.
//
// Off the axis (the paper measured only on it): a Gaussian round-jet profile,
//   V(x, r) = V_w(x) exp(-ln2 (r / b(s))^2),  b(s) = half_width_m + spread_rate s,
// with r the distance from the axis, s the distance along it from the fan and b the half-velocity
// radius; spread_rate 0.094 is the self-similar round jet's (Pope, Turbulent Flows, 2000, 5.1).
// The fan ramps linearly from zero at onset_s to full speed at onset_s + ramp_up_s.
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class FanWind;

struct FanWindParams {
  static constexpr std::string_view kType = "fan_wind";
  static constexpr std::string_view kSummary = "a fan jet (eq 40 on its axis, Gaussian spreading off it) blowing on the vehicle where it is";
  static constexpr std::string_view kExample = "{type: fan_wind, onset_s: 3, position_W_m: [-0.6, 0, 0.85], direction_W: [1, 0, 0]}";
  using Perturbation = FanWind;  ///< what a flight makes of these parameters
  Schedule schedule;
  core::Vec3 position_W_m = core::Vec3(-0.6, 0.0, 0.85);  ///< fan centre, world frame
  core::Vec3 direction_W = core::Vec3(1.0, 0.0, 0.0);          ///< jet direction, normalised on use
  double c0_mps = 2.4;           ///< eq 40 constant term
  double c1_per_s = -2.0;        ///< eq 40 linear coefficient (m/s per m)
  double c2_per_ms = 1.4;        ///< eq 40 quadratic coefficient (m/s per m^2)
  double fit_end_m = 0.714;      ///< axial coordinate where the fit stops (eq 40's vertex -c1/(2 c2))
  double half_width_m = 0.15;    ///< half-velocity radius at the fan (a desk fan's blade radius)
  double spread_rate = 0.094;    ///< growth of the half-velocity radius per metre along the jet
  double ramp_up_s = 0.0;        ///< time from onset to full speed, >= 0

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.vector("position_W_m", position_W_m, Need::optional, {"m", Range::any(), "fan centre, world frame"});
    v.vector("direction_W", direction_W, Need::optional, {"-", Range::any(), "jet direction, world frame (normalised on use; not zero)"});
    v.number("c0_mps", c0_mps, Need::optional, {"m/s", Range::any(), "eq 40 constant term (the profile must stay in [0, 30] m/s up to fit_end_m)"});
    v.number("c1_per_s", c1_per_s, Need::optional, {"1/s", Range::any(), "eq 40 linear coefficient, m/s per m of the axial coordinate"});
    v.number("c2_per_ms", c2_per_ms, Need::optional, {"1/(m s)", Range::any(), "eq 40 quadratic coefficient, m/s per m^2 of the axial coordinate"});
    v.number("fit_end_m", fit_end_m, Need::optional, {"m", Range::any(), "axial coordinate (world position along direction_W, from the world origin) where the fit stops; downstream of the fan"});
    v.number("half_width_m", half_width_m, Need::optional, {"m", Range::positive(), "half-velocity radius of the jet at the fan"});
    v.number("spread_rate", spread_rate, Need::optional, {"-", Range::closed(0, 1), "growth of the half-velocity radius per metre along the jet"});
    v.number("ramp_up_s", ramp_up_s, Need::optional, {"s", Range::non_negative(), "time from onset to full speed"});
  }
};

class FanWind final : public plant::VehiclePerturbation {
 public:
  explicit FanWind(const FanWindParams& params);
  void apply(const plant::PerturbationContext& ctx, std::mt19937_64& rng,
             plant::VehicleCondition& condition) noexcept override;
  /// The air velocity (m/s, world) at pos_W_m and time t_s: the field described above.
  [[nodiscard]] core::Vec3 wind_at(double t_s, const core::Vec3& pos_W_m) const noexcept;
  /// Eq 40 on the axis at axial coordinate x_m, fully ramped up (m/s).
  [[nodiscard]] double axis_speed_mps(double x_m) const noexcept;

 private:
  FanWindParams params_;
  core::Vec3 axis_W_;     ///< unit jet direction
  double fan_x_m_;        ///< the fan's own axial coordinate
};

}  // namespace quadfault::faults
