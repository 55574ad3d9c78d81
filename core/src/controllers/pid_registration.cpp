// Registration of `pid`: the PX4 v1.14 multicopter cascade (core/include/quadfault/core/baselines/
// px4_position_control.hpp, px4_attitude_control.hpp).
#include <memory>

#include "quadfault/core/baselines/detail/baseline_controllers.hpp"
#include "quadfault/core/baselines/detail/baseline_gains.hpp"
#include "quadfault/core/controller_registry.hpp"

namespace quadfault::core::baselines {
namespace {

const ControllerRegistration kPid{
    {"pid",
     "PX4 cascade: P position, PID velocity to tilt + thrust (anti-windup, tilt limit), quaternion P attitude, PID "
     "body rates",
     "PX4-Autopilot v1.14: mc_pos_control PositionControl, mc_att_control AttitudeControl, rate_control RateControl"},
    PidGains{}, [](const PidGains& g, const VehicleParams& nominal) {
      const RotorCurve rotor;  // the identified curves, eq 34-35
      return ControllerPair{std::make_unique<PidPositionController>(g.position(), nominal, rotor),
                            std::make_unique<PidAttitudeController>(g.attitude(), nominal, rotor)};
    }};

}  // namespace
}  // namespace quadfault::core::baselines
