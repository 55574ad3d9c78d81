// Controller-step costs (issue 7), ns per call: the DOB position step (eq 13-22), the plain
// backstepping step, the attitude step with the mixer (eq 23-25) and the full step (position +
// observer + attitude + mixer). Each runs on 1 and 2 threads with one controller per thread: the
// cpu_time column is the cost of one call on one core, the real_time column the wall time per call
// of the whole machine (half the 1-thread value when two cores scale perfectly).
// BM_Registered/<name>/{position,attitude,full} time every controller of the registry the same way
// through its interfaces (main() registers them from core::controller_names(), so new laws and
// baselines are timed without a line here, and so are a plugin's with `--plugin PATH.so`,
// repeatable); controller_latency gives their tail latencies.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <string>

#include "bench_inputs.hpp"
#ifdef QUADFAULT_BENCH_PLUGINS
#include "plugin_args.hpp"
#endif
#include "quadfault/core/attitude_backstepping.hpp"
#include "quadfault/core/backstepping_gains.hpp"
#include "quadfault/core/backstepping_position.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/core/detail/fast_trig.hpp"
#include "quadfault/core/detail/fixed_power.hpp"

namespace qc = quadfault::core;
namespace qb = quadfault::bench;

namespace {

constexpr double kPositionDt_s = 0.02;   // 50 Hz ground-station loop (section 5.3.1)
constexpr double kAttitudeDt_s = 0.002;  // 500 Hz on-board loop

/// A concrete position controller (final class: the calls are not virtual) with the registry's gains.
qc::BacksteppingPositionController position_controller(const char* name) {
  return qc::BacksteppingPositionController(name, qc::VehicleParams{}, qc::default_gains(name).as<qc::BacksteppingGains>().position);
}

void position_step(benchmark::State& state, const char* name) {
  auto ctl = position_controller(name);
  const auto& inputs = qb::controller_inputs();
  ctl.reset(inputs[0].position);
  qc::AttitudeCommand cmd;
  std::size_t i = 0;
  for (auto _ : state) {
    const qb::ControllerInputs& in = inputs[i++ & (qb::kInputCount - 1)];
    const bool ok = ctl.step(in.position, in.reference, kPositionDt_s, cmd);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(cmd);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_DobPositionStep(benchmark::State& state) { position_step(state, "dob"); }
void BM_BsPositionStep(benchmark::State& state) { position_step(state, "bs"); }

void BM_AttitudeMixerStep(benchmark::State& state) {
  qc::AttitudeBacksteppingController ctl(qc::default_gains("dob").as<qc::BacksteppingGains>().attitude);
  const auto& inputs = qb::controller_inputs();
  qc::RotorSpeedCommand rotors;
  std::size_t i = 0;
  for (auto _ : state) {
    const qb::ControllerInputs& in = inputs[i & (qb::kInputCount - 1)];
    // A command near hover that changes every call: thrust within 1 % of m g, the target angles
    // of another input.
    const qb::ControllerInputs& other = inputs[(i + 17) & (qb::kInputCount - 1)];
    const qc::AttitudeCommand& cmd = other.attitude_command;
    ++i;
    const bool ok = ctl.step(in.attitude, cmd, kAttitudeDt_s, rotors);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(rotors);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

/// One call = one position step and one attitude step on its command.
template <typename Position, typename Attitude>
void full_loop(benchmark::State& state, Position& position, Attitude& attitude) {
  const auto& inputs = qb::controller_inputs();
  position.reset(inputs[0].position);
  qc::AttitudeCommand cmd;
  qc::RotorSpeedCommand rotors;
  std::size_t i = 0;
  for (auto _ : state) {
    const qb::ControllerInputs& in = inputs[i++ & (qb::kInputCount - 1)];
    const bool ok_position = position.step(in.position, in.reference, kPositionDt_s, cmd);
    const bool ok_attitude = attitude.step(in.attitude, cmd, kAttitudeDt_s, rotors);
    benchmark::DoNotOptimize(ok_position);
    benchmark::DoNotOptimize(ok_attitude);
    benchmark::DoNotOptimize(rotors);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

/// The full step of the concrete DOB controller classes.
void BM_FullStep(benchmark::State& state) {
  auto position = position_controller("dob");
  qc::AttitudeBacksteppingController attitude(qc::default_gains("dob").as<qc::BacksteppingGains>().attitude);
  full_loop(state, position, attitude);
}

/// The same full step through the registry's interfaces (virtual calls), as plant::fly() runs it.
void BM_FullStepRegistry(benchmark::State& state) {
  auto pair = qc::make_controller("dob", qc::default_gains("dob"), qc::VehicleParams{});
  full_loop(state, *pair.position, *pair.attitude);
}

enum class RegisteredStep { position, attitude, full };

/// One step of a registered controller through its interfaces, inputs as above; the attitude step
/// alone executes a near-hover command that changes every call (as BM_AttitudeMixerStep).
void registered_step(benchmark::State& state, const std::string& name, RegisteredStep which) {
  auto pair = qc::make_controller(name, qc::default_gains(name), qc::VehicleParams{});
  if (which == RegisteredStep::full) {
    full_loop(state, *pair.position, *pair.attitude);
    return;
  }
  const auto& inputs = qb::controller_inputs();
  pair.position->reset(inputs[0].position);
  qc::AttitudeCommand cmd;
  qc::RotorSpeedCommand rotors;
  std::size_t i = 0;
  for (auto _ : state) {
    const qb::ControllerInputs& in = inputs[i & (qb::kInputCount - 1)];
    bool ok = false;
    if (which == RegisteredStep::position) {
      ok = pair.position->step(in.position, in.reference, kPositionDt_s, cmd);
    } else {
      const qb::ControllerInputs& other = inputs[(i + 17) & (qb::kInputCount - 1)];
      ok = pair.attitude->step(in.attitude, other.attitude_command, kAttitudeDt_s, rotors);
    }
    ++i;
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(cmd);
    benchmark::DoNotOptimize(rotors);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
}

// The building blocks that replaced libm in the steps, beside the libm calls they replaced: the
// three angles of a position step, and the inverse of eq 34 in the mixer.
void BM_SinCosThreeAngles(benchmark::State& state) {
  const auto& inputs = qb::controller_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const qc::Vec3& euler = inputs[i++ & (qb::kInputCount - 1)].position.euler_rad;
    const qc::SinCos roll = qc::sin_cos(euler.x()), pitch = qc::sin_cos(euler.y()), yaw = qc::sin_cos(euler.z());
    benchmark::DoNotOptimize(roll.cos * pitch.cos);
    benchmark::DoNotOptimize(yaw);
  }
}

void BM_StdSinCosThreeAngles(benchmark::State& state) {
  const auto& inputs = qb::controller_inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const qc::Vec3& euler = inputs[i++ & (qb::kInputCount - 1)].position.euler_rad;
    benchmark::DoNotOptimize(std::cos(euler.x()) * std::cos(euler.y()));
    benchmark::DoNotOptimize(std::sin(euler.z()));
    benchmark::DoNotOptimize(std::cos(euler.z()));
  }
}

/// Per-rotor thrusts near hover (1.34 N, eq 34) that change every call.
double rotor_thrust_N(std::size_t i) { return 1.3 + 0.1 * qb::controller_inputs()[i & (qb::kInputCount - 1)].position.vel_W_mps.x(); }

void BM_FixedPowerInverseThrust(benchmark::State& state) {
  const qc::FixedPower power(1.0 / 1.37);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(power(rotor_thrust_N(i++)));
}

void BM_StdPowInverseThrust(benchmark::State& state) {
  double exponent = 1.0 / 1.37;
  benchmark::DoNotOptimize(exponent);  // a run-time exponent, as in RotorCurve
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(std::pow(rotor_thrust_N(i++), exponent));
}

}  // namespace

BENCHMARK(BM_SinCosThreeAngles);
BENCHMARK(BM_StdSinCosThreeAngles);
BENCHMARK(BM_FixedPowerInverseThrust);
BENCHMARK(BM_StdPowInverseThrust);
BENCHMARK(BM_DobPositionStep)->Threads(1)->Threads(2);
BENCHMARK(BM_BsPositionStep)->Threads(1)->Threads(2);
BENCHMARK(BM_AttitudeMixerStep)->Threads(1)->Threads(2);
BENCHMARK(BM_FullStep)->Threads(1)->Threads(2);
BENCHMARK(BM_FullStepRegistry)->Threads(1)->Threads(2);

int main(int argc, char** argv) {
#ifdef QUADFAULT_BENCH_PLUGINS
  if (!qb::load_plugin_args(argc, argv)) return 2;  // --plugin PATH.so: its controllers join BM_Registered
#endif
  for (const std::string& name : qc::controller_names()) {
    const std::pair<const char*, RegisteredStep> steps[] = {
        {"position", RegisteredStep::position}, {"attitude", RegisteredStep::attitude}, {"full", RegisteredStep::full}};
    for (const auto& [label, which] : steps)
      benchmark::RegisterBenchmark(("BM_Registered/" + name + "/" + label).c_str(),
                                   [name, which = which](benchmark::State& s) { registered_step(s, name, which); })
          ->Threads(1)
          ->Threads(2);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
