// Registration of `se3`: Lee, Leok, McClamroch (2010) geometric tracking on SE(3)
// (core/include/quadfault/core/baselines/se3_geometric.hpp).
#include <memory>

#include "quadfault/core/baselines/detail/baseline_controllers.hpp"
#include "quadfault/core/baselines/detail/baseline_gains.hpp"
#include "quadfault/core/controller_registry.hpp"

namespace quadfault::core::baselines {
namespace {

const ControllerRegistration kSe3{
    {"se3", "geometric tracking on SE(3): PD force with feed-forward, attitude error on SO(3), RotorPy's gains",
     "Lee, Leok, McClamroch (2010), Geometric tracking control of a quadrotor UAV on SE(3), IEEE CDC"},
    Se3RegisteredGains{}, [](const Se3RegisteredGains& g, const VehicleParams& nominal) {
      return ControllerPair{std::make_unique<Se3PositionController>("se3", g.law, nominal),
                            std::make_unique<Se3AttitudeController>(g.law, nominal, RotorCurve{})};
    }};

}  // namespace
}  // namespace quadfault::core::baselines
