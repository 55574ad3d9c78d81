// Registration of `indi`: incremental nonlinear dynamic inversion of the rate loop (Smeur, Chu,
// de Croon 2016; core/include/quadfault/core/baselines/indi_attitude.hpp).
// Outer loop: Lee's PD on position with acceleration feed-forward (se3's position part), not Tal
// and Karaman's acceleration increment. That law closes on the filtered accelerometer, which lives
// on the vehicle while this position loop runs at the ground station, 50 Hz and 40 ms behind over the
// link: an increment on a specific force that old, against a thrust the ground station never saw,
// breaks the synchronisation INDI relies on. Sharing se3's outer loop also makes se3 against indi a
// comparison of the inner loops alone.
#include <memory>

#include "quadfault/core/baselines/detail/baseline_controllers.hpp"
#include "quadfault/core/baselines/detail/baseline_gains.hpp"
#include "quadfault/core/controller_registry.hpp"

namespace quadfault::core::baselines {
namespace {

const ControllerRegistration kIndi{
    {"indi", "INDI rate loop (rotor-speed increments, G from eq 34-35 at the filtered speeds) under Lee's PD position loop",
     "Smeur, Chu, de Croon (2016), Adaptive incremental nonlinear dynamic inversion for attitude control of micro air "
     "vehicles, JGCD 39(3)"},
    IndiRegisteredGains{}, [](const IndiRegisteredGains& g, const VehicleParams& nominal) {
      return ControllerPair{std::make_unique<Se3PositionController>("indi", g.outer, nominal),
                            std::make_unique<IndiAttitudeController>(g.inner, nominal, RotorCurve{})};
    }};

}  // namespace
}  // namespace quadfault::core::baselines
