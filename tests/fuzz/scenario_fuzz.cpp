// libFuzzer target: the scenario reader in strict mode (issue 11). Any input either raises
// ScenarioError (a located bad-input error, exit 2) or is accepted; an accepted scenario must also
// pass everything `quadfault fly` and a matrix cell do with it: its FlightModel validates, every
// registered controller is built for its vehicle, the first kFlownS seconds fly in both plants and
// the flight is judged by the scenario's metrics ("whatever the reader accepts, the plant accepts").
// Anything else (another exception, a crash, a sanitizer report) is a finding: the target aborts.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/scenario_error.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/faults/scenario_parser.hpp"
#include "quadfault/matrix/flight_judge.hpp"

namespace {

/// Flown seconds per plant: the set-up, the first position-loop ticks and the link's first packets
/// (2.5 position periods at the default 50 Hz), short enough for ~100 inputs/s under ASan.
constexpr double kFlownS = 0.05;

void fly_and_judge(const quadfault::faults::Scenario& scenario, quadfault::plant::PlantKind kind,
                   const std::string& controller) {
  using namespace quadfault;
  plant::FlightModel model = faults::make_flight_model(scenario);
  model.duration_s = std::min(model.duration_s, kFlownS);
  model.plant = kind;
  model.validate();
  auto pair = core::make_controller(controller, core::default_gains(controller), model.vehicle);
  const plant::FlightResult flight = plant::fly(model, *pair.position, *pair.attitude);
  (void)matrix::judge(scenario, flight, nullptr);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace quadfault;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  faults::Scenario scenario;
  try {
    scenario = faults::parse_scenario_text(text, "fuzz.yaml");
  } catch (const faults::ScenarioError&) {
    return 0;  // rejected with a located message: the promised behaviour
  }
  try {
    const auto names = core::controller_names();
    const core::VehicleParams vehicle = faults::make_flight_model(scenario).vehicle;  // one reference built, not six
    for (const std::string& name : names) (void)core::make_controller(name, core::default_gains(name), vehicle);
    // One controller flies per input, chosen by the input so that the corpus covers all of them.
    const std::string& flown = names[size % names.size()];
    fly_and_judge(scenario, plant::PlantKind::bullet, flown);
    fly_and_judge(scenario, plant::PlantKind::reference, flown);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "accepted by the reader, rejected by the flight set-up: %s\n", e.what());
    std::abort();
  }
  return 0;
}
