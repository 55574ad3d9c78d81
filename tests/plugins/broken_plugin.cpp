// The plugins the failure tests load, one per BROKEN_* definition (tests/plugins/CMakeLists.txt):
//   BROKEN_NO_ENTRY    a shared library without quadfault's entry point
//   BROKEN_STAMP       the entry point with another build's source digest
//   BROKEN_DUPLICATE   registers a name the executable already has ("dob")
//   BROKEN_FACTORY     registers a controller whose factory throws
//   BROKEN_STEP_THROWS registers dob's loops with an attitude step that throws through its noexcept
//   BROKEN_STATIC_DUP  registers "dob" through a static ControllerRegistration (inside dlopen)
//   BROKEN_TRUNCATES_ITSELF registers dob's loops behind a position loop of its own, whose factory empties
//                      the file named by QUADFAULT_TEST_TRUNCATE (its own, as a rebuild in place would)
//   BROKEN_NAME        registers a controller named "Bad Name" (not a matrix's name)
//   BROKEN_GAIN_NAME   registers a controller with a gain named "k=1" (-g cannot set it)
//   BROKEN_GAIN_RULE   registers a controller whose gains' own rule throws a plain invalid_argument, and one
//                      whose factory refuses a gain value the rule lets through
#include <cstdlib>
#include <fstream>
#include <memory>
#include <stdexcept>

#include "quadfault/core/fields.hpp"

#include "quadfault/matrix/plugin.hpp"

#if defined(BROKEN_NO_ENTRY)
extern "C" __attribute__((visibility("default"))) int not_a_quadfault_plugin() { return 1; }
#elif defined(BROKEN_STAMP)
extern "C" __attribute__((visibility("default"))) const quadfault_plugin_v1* quadfault_plugin_entry_v1() {
  static const quadfault_plugin_v1 info{QUADFAULT_PLUGIN_INTERFACE, QUADFAULT_VERSION,
                                        "0000000000000000000000000000000000000000000000000000000000000000",
                                        [] { return static_cast<const char*>(nullptr); }};
  return &info;
}
#else
namespace {
struct NoGains {
  template <class V>
  void visit(V&) {}
};
/// A rule across the gains (here on one) that throws std::invalid_argument, as a plugin may.
struct RuleGains {
  double k_per_s = 1.0;
  template <class V>
  void visit(V& v) {
    v.number("k_per_s", k_per_s, quadfault::core::Need::optional, {"1/s", quadfault::core::Range::positive(), "a gain"});
  }
  void validate() const {
    if (k_per_s == 3.0) throw std::invalid_argument("k_per_s may be anything but 3");
  }
};
#if defined(BROKEN_STEP_THROWS)
/// Throws; called from a noexcept step, it ends the process (std::terminate), as a plugin's bug would.
void (*const throw_from_step)() = [] { throw std::runtime_error("the attitude step threw"); };

class ThrowingAttitude final : public quadfault::core::AttitudeController {
 public:
  std::string_view name() const noexcept override { return "throwing"; }
  void reset() noexcept override {}
  bool step(const quadfault::core::AttitudeMeasurement&, const quadfault::core::AttitudeCommand&, double,
            quadfault::core::RotorSpeedCommand&) noexcept override {
    throw_from_step();
    return false;
  }
};
#endif
#if defined(BROKEN_STATIC_DUP)
/// The in-tree pattern, in a plugin: it runs inside dlopen, and the name is taken (it ended the
/// program there with std::terminate).
const quadfault::core::ControllerRegistration kStaticDob{
    {"dob", "a second dob, registered statically", "none"}, NoGains{},
    [](const NoGains&, const quadfault::core::VehicleParams&) { return quadfault::core::ControllerPair{}; }};
#endif
#if defined(BROKEN_TRUNCATES_ITSELF)
/// Forwards to dob's position loop: its code is this library's, so it runs from the loaded bytes.
class ForwardingPosition final : public quadfault::core::PositionController {
 public:
  explicit ForwardingPosition(std::unique_ptr<quadfault::core::PositionController> inner) : inner_(std::move(inner)) {}
  std::string_view name() const noexcept override { return "forwarding"; }
  void reset(const quadfault::core::PositionMeasurement& initial) noexcept override { inner_->reset(initial); }
  bool step(const quadfault::core::PositionMeasurement& meas, const quadfault::core::Reference& ref, double dt_s,
            quadfault::core::AttitudeCommand& cmd) noexcept override {
    return inner_->step(meas, ref, dt_s, cmd);
  }
  quadfault::core::Vec3 disturbance_estimate_W_mps2() const noexcept override { return inner_->disturbance_estimate_W_mps2(); }

 private:
  std::unique_ptr<quadfault::core::PositionController> inner_;
};
#endif
/// A gain whose name -g NAME=VALUE cannot spell.
struct OddGainName {
  double k = 1.0;
  template <class V>
  void visit(V& v) {
    v.number("k=1", k, quadfault::core::Need::optional, {"-", quadfault::core::Range::positive(), "a gain"});
  }
};
}  // namespace
QUADFAULT_PLUGIN() {
#if defined(BROKEN_DUPLICATE)
  quadfault::core::register_controller({"dob", "a second dob", "none"}, NoGains{},
                                       [](const NoGains&, const quadfault::core::VehicleParams&) {
                                         return quadfault::core::ControllerPair{};
                                       });
#elif defined(BROKEN_FACTORY)
  quadfault::core::register_controller({"throws", "a factory that throws", "none"}, NoGains{},
                                       [](const NoGains&, const quadfault::core::VehicleParams&)
                                           -> quadfault::core::ControllerPair {
                                         throw std::runtime_error("no vehicle suits this controller");
                                       });
#elif defined(BROKEN_STEP_THROWS)
  quadfault::core::register_controller({"step-throws", "an attitude step that throws", "none"}, NoGains{},
                                       [](const NoGains&, const quadfault::core::VehicleParams& vehicle) {
                                         auto pair = quadfault::core::make_controller("dob", quadfault::core::default_gains("dob"), vehicle);
                                         pair.attitude = std::make_unique<ThrowingAttitude>();
                                         return pair;
                                       });
#elif defined(BROKEN_TRUNCATES_ITSELF)
  quadfault::core::register_controller(
      {"truncates-itself", "empties its own library file, then flies dob's loops", "none"}, NoGains{},
      [](const NoGains&, const quadfault::core::VehicleParams& vehicle) {
        if (const char* path = std::getenv("QUADFAULT_TEST_TRUNCATE")) std::ofstream(path, std::ios::trunc).flush();
        auto pair = quadfault::core::make_controller("dob", quadfault::core::default_gains("dob"), vehicle);
        pair.position = std::make_unique<ForwardingPosition>(std::move(pair.position));
        return pair;
      });
#elif defined(BROKEN_NAME)
  quadfault::core::register_controller({"Bad Name", "a name no matrix can use", "none"}, NoGains{},
                                       [](const NoGains&, const quadfault::core::VehicleParams& vehicle) {
                                         return quadfault::core::make_controller("dob", quadfault::core::default_gains("dob"), vehicle);
                                       });
#elif defined(BROKEN_GAIN_NAME)
  quadfault::core::register_controller({"odd-gain", "a gain -g cannot set", "none"}, OddGainName{},
                                       [](const OddGainName&, const quadfault::core::VehicleParams& vehicle) {
                                         return quadfault::core::make_controller("dob", quadfault::core::default_gains("dob"), vehicle);
                                       });
#elif defined(BROKEN_GAIN_RULE)
  quadfault::core::register_controller({"plain-rule", "gains whose rule throws a plain invalid_argument", "none"},
                                       RuleGains{}, [](const RuleGains&, const quadfault::core::VehicleParams& vehicle) {
                                         // Its loops are dob's: only the gains' rule is under test.
                                         return quadfault::core::make_controller("dob", quadfault::core::default_gains("dob"), vehicle);
                                       });
  // A factory that refuses gains its rule lets through (k_per_s = 5), as the registry allows.
  quadfault::core::register_controller({"picky-factory", "a factory that refuses k_per_s = 5", "none"}, RuleGains{},
                                       [](const RuleGains& g, const quadfault::core::VehicleParams& vehicle) {
                                         if (g.k_per_s == 5.0) throw std::invalid_argument("no law for k_per_s = 5");
                                         return quadfault::core::make_controller("dob", quadfault::core::default_gains("dob"), vehicle);
                                       });
#endif
}
#endif
