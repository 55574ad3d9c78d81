#pragma once
// Scenario-file forms of the trajectory references of core/ (issue 14): circle, figure-8, Lissajous
// and minimum snap. Each is read by the strict parser through visit(), validated (core's own checks,
// the start inside the flight, and the demand against the tilt limit: reference_feasibility.hpp) and
// built by make_trajectory(). A hovering reference is the existing `hold` type (core::HoverReference).
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "quadfault/core/reference_trajectory.hpp"
#include "quadfault/core/types.hpp"
#include "quadfault/faults/fields.hpp"

namespace quadfault::faults {

inline constexpr std::string_view kCirclePlaneNames[] = {"xy", "xz", "yz"};
inline constexpr std::string_view kDirectionNames[] = {"ccw", "cw"};

/// The start of a periodic trajectory, shared by circle, figure-8 and Lissajous: it starts at
/// start_s, its angular rate ramps in over ramp_s (core::PhaseRamp), its yaw is held at yaw_rad.
struct RampedStart {
  double start_s = 0.0;
  double ramp_s = 2.0;
  double yaw_rad = 0.0;
  template <class V>
  void visit_start(V& v) {
    v.number("start_s", start_s, Need::required);
    v.number("ramp_s", ramp_s, Need::optional);
    v.number("yaw_rad", yaw_rad, Need::optional);
  }
  /// start_s inside [0, duration_s), ramp_s > 0, yaw_rad finite (keys relative to the reference).
  void validate_start(double duration_s) const;
  /// Copies the three into core's parameters of the same names.
  template <class CoreParams>
  void copy_start_to(CoreParams& p) const {
    p.start_s = start_s;
    p.ramp_s = ramp_s;
    p.yaw_rad = yaw_rad;
  }
};

/// core::CircleParams; exactly one of speed_mps and period_s.
struct CircleReferenceSpec : RampedStart {
  static constexpr std::string_view kType = "circle";
  core::Vec3 centre_W_m = core::Vec3::Zero();
  double radius_m = 0.0;
  int plane = 0;                       ///< index into kCirclePlaneNames
  std::optional<double> speed_mps;
  std::optional<double> period_s;      ///< of one lap: speed = 2 pi radius / period
  int direction = 0;                   ///< index into kDirectionNames: ccw turns u to v (xy: seen from +Z)
  double phase_rad = 0.0;
  template <class V>
  void visit(V& v) {
    v.vector("centre_W_m", centre_W_m, Need::required);
    v.number("radius_m", radius_m, Need::required);
    v.choice("plane", plane, kCirclePlaneNames, Need::optional);
    v.optional_number("speed_mps", speed_mps);
    v.optional_number("period_s", period_s);
    v.choice("direction", direction, kDirectionNames, Need::optional);
    v.number("phase_rad", phase_rad, Need::optional);
    visit_start(v);
  }
};

/// core::Figure8Params (Gerono's lemniscate); exactly one of peak_speed_mps and period_s.
struct Figure8ReferenceSpec : RampedStart {
  static constexpr std::string_view kType = "figure8";
  core::Vec3 centre_W_m = core::Vec3::Zero();
  double amplitude_m = 0.0;
  std::optional<double> peak_speed_mps;
  std::optional<double> period_s;      ///< of one figure: peak speed = sqrt 2 amplitude 2 pi / period
  template <class V>
  void visit(V& v) {
    v.vector("centre_W_m", centre_W_m, Need::required);
    v.number("amplitude_m", amplitude_m, Need::required);
    v.optional_number("peak_speed_mps", peak_speed_mps);
    v.optional_number("period_s", period_s);
    visit_start(v);
  }
};

/// core::LissajousParams.
struct LissajousReferenceSpec : RampedStart {
  static constexpr std::string_view kType = "lissajous";
  core::Vec3 centre_W_m = core::Vec3::Zero();
  core::Vec3 amplitude_m = core::Vec3::Zero();
  core::Vec3 harmonic = core::Vec3::Zero();
  core::Vec3 phase_rad = core::Vec3::Zero();
  double period_s = 0.0;
  template <class V>
  void visit(V& v) {
    v.vector("centre_W_m", centre_W_m, Need::required);
    v.vector("amplitude_m", amplitude_m, Need::required);
    v.vector("harmonic", harmonic, Need::required);
    v.vector("phase_rad", phase_rad, Need::optional);
    v.number("period_s", period_s, Need::required);
    visit_start(v);
  }
};

/// core::MinSnapParams.
struct MinSnapReferenceSpec {
  static constexpr std::string_view kType = "min_snap";
  std::vector<core::Vec3> waypoints_W_m;
  double average_speed_mps = 0.0;
  double start_s = 0.0;
  double yaw_rad = 0.0;
  template <class V>
  void visit(V& v) {
    v.vector_list("waypoints_W_m", waypoints_W_m, Need::required);
    v.number("average_speed_mps", average_speed_mps, Need::required);
    v.number("start_s", start_s, Need::required);
    v.number("yaw_rad", yaw_rad, Need::optional);
  }
};

/// The core reference of a spec (throws core::InvalidParameter on values validate would reject).
[[nodiscard]] std::shared_ptr<const core::ReferenceTrajectory> make_trajectory(const CircleReferenceSpec& r);
[[nodiscard]] std::shared_ptr<const core::ReferenceTrajectory> make_trajectory(const Figure8ReferenceSpec& r);
[[nodiscard]] std::shared_ptr<const core::ReferenceTrajectory> make_trajectory(const LissajousReferenceSpec& r);
[[nodiscard]] std::shared_ptr<const core::ReferenceTrajectory> make_trajectory(const MinSnapReferenceSpec& r);

/// Throws InvalidParameter (key relative to the reference section) for an impossible trajectory: a value
/// core rejects, a start outside [0, duration_s], or a demand beyond the default input limits of the
/// controllers (core::InputLimits: tilt 0.5 rad, thrust 22 N) at any time of the flight; the error
/// names the peak and the limit, at the key that sets the speed.
void validate_trajectory(const CircleReferenceSpec& r, double duration_s);
void validate_trajectory(const Figure8ReferenceSpec& r, double duration_s);
void validate_trajectory(const LissajousReferenceSpec& r, double duration_s);
void validate_trajectory(const MinSnapReferenceSpec& r, double duration_s);

}  // namespace quadfault::faults
