#include "recorded_inputs.hpp"

#include <memory>
#include <stdexcept>
#include <string>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/catalog.hpp"
#include "quadfault/faults/scenario_error.hpp"
#include "tool_io.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::bench {
namespace {

/// Forwards to the real controllers and appends each step's inputs to the flight record. The
/// attitude loop runs on every physics step the position loop runs on (500 Hz divides into 50 Hz
/// ticks), after it, so the last attitude input seen completes the previous position tick.
class RecordingPosition final : public core::PositionController {
 public:
  RecordingPosition(core::PositionController& inner, RecordedFlight& out) : inner_(inner), out_(out) {}
  std::string_view name() const noexcept override { return inner_.name(); }
  void reset(const core::PositionMeasurement& initial) noexcept override { inner_.reset(initial); }
  bool step(const core::PositionMeasurement& meas, const core::Reference& ref, double dt_s,
            core::AttitudeCommand& cmd) noexcept override {
    out_.position.push_back({meas, ref, dt_s, {}});
    return inner_.step(meas, ref, dt_s, cmd);
  }
  core::Vec3 disturbance_estimate_W_mps2() const noexcept override { return inner_.disturbance_estimate_W_mps2(); }

 private:
  core::PositionController& inner_;
  RecordedFlight& out_;
};

class RecordingAttitude final : public core::AttitudeController {
 public:
  RecordingAttitude(core::AttitudeController& inner, RecordedFlight& out) : inner_(inner), out_(out) {}
  std::string_view name() const noexcept override { return inner_.name(); }
  void reset() noexcept override { inner_.reset(); }
  bool step(const core::AttitudeMeasurement& meas, const core::AttitudeCommand& cmd, double dt_s,
            core::RotorSpeedCommand& rotors) noexcept override {
    if (!out_.position.empty() && out_.position.size() > paired_) {
      out_.position.back().attitude = meas;
      paired_ = out_.position.size();
    }
    out_.attitude.push_back({meas, cmd, dt_s});
    return inner_.step(meas, cmd, dt_s, rotors);
  }

 private:
  core::AttitudeController& inner_;
  RecordedFlight& out_;
  std::size_t paired_ = 0;
};

}  // namespace

std::vector<RecordedFlight> record_catalog(const std::filesystem::path& catalog_dir) {
  std::vector<faults::Scenario> catalog;
  try {
    catalog = faults::load_catalog(catalog_dir);
  } catch (const faults::ScenarioError& e) {
    throw BadInput(e.what());
  }
  std::vector<RecordedFlight> flights;
  for (const faults::Scenario& scenario : catalog) {
    plant::FlightModel config = faults::make_flight_model(scenario);
    config.plant = plant::PlantKind::reference;
    core::ControllerPair dob = core::make_controller("dob", core::default_gains("dob"), config.vehicle);
    RecordedFlight& flight = flights.emplace_back();
    RecordingPosition position(*dob.position, flight);
    RecordingAttitude attitude(*dob.attitude, flight);
    const plant::FlightResult result = plant::fly(config, position, attitude);
    if (result.outcome != plant::FlightOutcome::completed)
      throw BadInput(scenario.source_file + ": scenario " + scenario.name + ": its recording flight (dob on the "
                              "reference plant) did not complete: " + result.message +
                              "; the inputs replayed are those of flights that complete (faults/catalog's do)");
  }
  return flights;
}

}  // namespace quadfault::bench
