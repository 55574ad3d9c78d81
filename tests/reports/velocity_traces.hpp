#pragma once
// Synthetic speed-control flights shaped like the paper's Fig 8 (constant-velocity reference, wind
// along -X): the velocity on x steps from hover to 1 m/s at 1 s, a gust at 4 s knocks it back by
// 0.5 m/s. "dob" reaches the target speed, "bs" stays 8 % short. The positions are decoys (pos = t,
// ref_pos = 0) that velocity metrics must ignore.
#include <cmath>

#include "quadfault/faults/metric_spec.hpp"
#include "synthetic_traces.hpp"

namespace quadfault::reports::testing::fig8 {

inline constexpr double kStepTime_s = 1.0, kTarget_mps = 1.0;
inline constexpr double kTau_s = 0.2;                               ///< "dob" approach time constant
inline constexpr double kBsTau_s = 0.3, kBsFraction = 0.92;         ///< "bs": slower, 8 % short
inline constexpr double kGustTime_s = 4.0, kGustDrop_mps = 0.5, kGustTau_s = 0.25;
inline constexpr double kDuration_s = 8.0, kDt_s = 0.01;

/// x velocity, 0 -> 1 m/s at 1 s, 2 % band, final window 2 s, fault (gust) onset 4 s.
inline faults::MetricSpec velocity_spec() {
  faults::MetricSpec spec;
  spec.axis = 0;
  spec.step_mps = kTarget_mps;
  spec.step_time_s = kStepTime_s;
  spec.initial = 0.0;
  spec.target = kTarget_mps;
  spec.fault_onset_s = kGustTime_s;
  judge_last_seconds(spec);
  return spec;
}

/// The approach `approach` minus the gust D exp(-(t - tf) / tau_g) from tf on.
inline Signal with_gust(Signal approach) {
  return [approach = std::move(approach)](double t_s) {
    const double gust = t_s < kGustTime_s ? 0.0 : kGustDrop_mps * std::exp(-(t_s - kGustTime_s) / kGustTau_s);
    return approach(t_s) - gust;
  };
}

inline plant::FlightResult velocity_flight(const Signal& v) {
  return sampled_velocity_flight(kDuration_s, kDt_s, 0, v, [](double t_s) { return t_s; }, [](double) { return 0.0; });
}

inline plant::FlightResult dob_flight() {
  return velocity_flight(with_gust(exponential_approach(kStepTime_s, 0.0, kTarget_mps, kTau_s)));
}

inline plant::FlightResult bs_flight() {
  return velocity_flight(with_gust(exponential_approach(kStepTime_s, 0.0, kTarget_mps, kBsTau_s, kBsFraction)));
}

}  // namespace quadfault::reports::testing::fig8
