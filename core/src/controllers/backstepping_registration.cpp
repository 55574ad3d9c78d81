// Registration of the paper's controllers: DOB-backstepping and its two plain-backstepping
// variants (section 5, Fig 7a). All share the attitude loop of eq 23-25.
#include <memory>

#include "quadfault/core/backstepping_gains.hpp"
#include "quadfault/core/backstepping_position.hpp"

namespace quadfault::core {

std::function<ControllerPair(const BacksteppingGains&, const VehicleParams&)> backstepping_factory(std::string name) {
  return [name = std::move(name)](const BacksteppingGains& g, const VehicleParams& nominal) {
    return ControllerPair{std::make_unique<BacksteppingPositionController>(name, nominal, g.position),
                          std::make_unique<AttitudeBacksteppingController>(g.attitude)};
  };
}

namespace {

constexpr const char* kPaper =
    "Dong, Gu, Zhu, Ding (2014), High-performance trajectory tracking control of a quadrotor with "
    "disturbance observer, Sensors and Actuators A 211, 67-77";

const ControllerRegistration kDob{
    {"dob", "DOB-backstepping: PI position loop (eq 15), backstepping velocity loop (eq 21), observer (eq 19, 22)", kPaper},
    BacksteppingGains{}, backstepping_factory("dob")};
const ControllerRegistration kBs{{"bs", "plain backstepping: dob without the observer (w~ = 0), c1i = 0.05", kPaper},
                                 BacksteppingGains::plain(0.05), backstepping_factory("bs")};
const ControllerRegistration kBsHi{{"bs-hi", "plain backstepping with the paper's high integral gain c1i = 0.5", kPaper},
                                   BacksteppingGains::plain(0.5), backstepping_factory("bs-hi")};

}  // namespace

}  // namespace quadfault::core
