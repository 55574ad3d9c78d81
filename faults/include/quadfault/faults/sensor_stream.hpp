#pragma once
// Which measurements a sensor fault perturbs: plant::SensorPerturbation has a hook for each stream,
// the motion-capture samples (perturb, drops_sample: at mocap_hz) and the on-board measurement of
// every attitude step (perturb_onboard: at attitude_hz). A sensor fault's parameters state theirs as
// `static constexpr SensorStream kStream`: the scenario reader refuses a window that holds no tick
// of it (the fault would never act).

namespace quadfault::faults {

enum class SensorStream { mocap, onboard, both };

[[nodiscard]] constexpr bool perturbs_mocap(SensorStream s) noexcept { return s != SensorStream::onboard; }
[[nodiscard]] constexpr bool perturbs_onboard(SensorStream s) noexcept { return s != SensorStream::mocap; }

}  // namespace quadfault::faults
