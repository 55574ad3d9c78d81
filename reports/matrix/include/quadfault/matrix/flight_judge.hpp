#pragma once
// Flies a scenario with one controller and judges it: the step metrics of its metric: section (none
// for a trajectory reference), the tracking metrics (trajectory references, or a scenario with a
// tracking: section, or any paired flight), and with pairing the fault's own effect measured against
// a second flight of the same scenario and seed without its faults (issue 14's paired protocol).
// Shared by the matrix cells and `quadfault fly`.
#include <optional>
#include <string>

#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/scenario.hpp"
#include "quadfault/plant/flight.hpp"
#include "quadfault/plant/trace.hpp"
#include "quadfault/reports/metrics.hpp"
#include "quadfault/reports/tracking_metrics.hpp"

namespace quadfault::matrix {

/// Whether the scenario is judged by the tracking metrics without pairing.
[[nodiscard]] bool judged_by_tracking(const faults::Scenario& scenario) noexcept;

/// The scenario with every fault removed (same seed, rates, reference and metric).
[[nodiscard]] faults::Scenario without_faults(const faults::Scenario& scenario);

/// The metrics of one flight of scenario: step metrics, and tracking metrics when the scenario is
/// judged by them or a fault-free flight is given (then with the fault's own effect against it).
struct Judgement {
  reports::FlightMetrics step;                       ///< not_applicable everywhere for a trajectory
  std::optional<reports::TrackingMetrics> tracking;
};
[[nodiscard]] Judgement judge(const faults::Scenario& scenario, const plant::FlightResult& flight,
                              const plant::FlightResult* fault_free);

struct JudgedFlight {
  plant::FlightResult flight;                        ///< the scenario as given
  std::optional<plant::FlightResult> fault_free;     ///< the paired flight
  reports::FlightMetrics step;                       ///< not_applicable everywhere for a trajectory
  std::optional<reports::TrackingMetrics> tracking;  ///< see judged_by_tracking; always when paired
};

/// Flies and judges; throws what make_flight_model, make_controller and the metrics throw.
[[nodiscard]] JudgedFlight fly_and_judge(const faults::Scenario& scenario, const std::string& controller_base,
                                         const core::GainSet& gains, bool paired,
                                         plant::PlantKind plant = plant::PlantKind::bullet);

}  // namespace quadfault::matrix
