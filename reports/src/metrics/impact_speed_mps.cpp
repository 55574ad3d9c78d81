// Impact speed (m/s): the descent speed at the ground contact that crashed the flight
// (plant::Impact::speed_mps). A crash metric: not_applicable for a completed flight,
// flight_aborted for one that diverged or failed.
#include "metric_input.hpp"
#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::reports {
namespace {

Metric impact_speed(const detail::MetricInput& in) { return Metric::of(in.flight.impact->speed_mps); }

}  // namespace

constinit const MetricDefinition metric_definitions::impact_speed_mps{
    "Impact (m/s)", 2, "m/s", "a crashed flight's descent speed when it touched the ground", false, std::nullopt,
    MetricDefinition::Source::crash, &impact_speed};

}  // namespace quadfault::reports
