#pragma once
// Rotor-speed telemetry dropout (the ESC telemetry stream stalls: a bus error, a lost UART frame
// run): from onset_s until end_s no new report reaches the attitude controller. It keeps reading
// the last report it had before onset, for all four rotors, and the measurement says it is stale
// (AttitudeMeasurement::rotor_speed_age_s, the time since that report). The ESCs keep estimating,
// so after the window the reports are current again at once. Only a law that reads the telemetry
// sees it.
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/faults/sensor_stream.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class RotorTelemetryDropout;

struct RotorTelemetryDropoutParams {
  static constexpr std::string_view kType = "rotor_telemetry_dropout";
  static constexpr std::string_view kSummary =
      "no rotor-speed report reaches the attitude controller in the window; it holds the last one and says stale";
  static constexpr std::string_view kExample = "{type: rotor_telemetry_dropout, onset_s: 2, end_s: 2.5}";
  using Perturbation = RotorTelemetryDropout;  ///< what a flight makes of these parameters
  static constexpr SensorStream kStream = SensorStream::onboard;  ///< the on-board measurement
  Schedule schedule;                           ///< the window without reports

  void validate(double duration_s) const { schedule.validate(duration_s); }
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
  }
};

class RotorTelemetryDropout final : public plant::SensorPerturbation {
 public:
  explicit RotorTelemetryDropout(const RotorTelemetryDropoutParams& params);
  void perturb_onboard(double t_s, std::mt19937_64& rng, core::AttitudeMeasurement& meas) noexcept override;

 private:
  RotorTelemetryDropoutParams params_;
  core::Vec4 held_rpm_ = core::Vec4::Zero();  ///< the last report before the window
  double held_t_s_ = 0.0;                     ///< when it was read
  bool holding_ = false;                      ///< a report has been kept
};

}  // namespace quadfault::faults
