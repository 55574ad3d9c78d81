// `quadfault fly`: one flight of a scenario file (or the built-in 1 m step) with one controller;
// writes the trace CSV.
#include <charconv>
#include <cstdint>
#include <limits>
#include <system_error>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "gain_overrides.hpp"
#include "output_paths.hpp"
#include "quadfault/faults/scenario_flight.hpp"
#include "quadfault/faults/scenario_parser.hpp"
#include "quadfault/matrix/flight_judge.hpp"
#include "quadfault/plant/trace_csv.hpp"
#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/detail/number_format.hpp"

namespace quadfault::cli {

namespace {

struct FlyOptions {
  std::string scenario_file;
  std::string controller = "dob";
  std::vector<std::string> gains;
  std::string seed;  ///< empty: the scenario's; parsed by parse_seed (CLI11 would wrap -1 to 2^64 - 1)
  std::string plant = "bullet";
  std::optional<int> decimation;
  std::string out = "trace.csv";
  bool paired = false;
};

/// The built-in flight: hover at 1 m, a 1 m climb at t = 1 s, 10 s, no fault.
plant::FlightModel builtin_step() {
  plant::FlightModel config;
  config.initial.pos_W_m = core::Vec3(0.0, 0.0, 1.0);
  config.duration_s = 10.0;
  config.reference = std::make_shared<core::StepReference>(core::Vec3(0, 0, 1), core::Vec3(0, 0, 2), 1.0);
  return config;
}

/// The metrics part of the summary line: the step metrics of the scenario's metric: section, the
/// tracking metrics when the scenario is judged by them or the flight is paired, and the fault's own
/// effect against the fault-free flight when paired.
std::string metrics_summary(const faults::Scenario& scenario, const plant::FlightResult& result,
                            const plant::FlightResult* fault_free) {
  const matrix::Judgement j = matrix::judge(scenario, result, fault_free);
  const auto value = [](const reports::Metric& m, std::string_view unit) { return reports::metric_text(m, 4, unit); };
  std::string line;
  if (!faults::is_trajectory(scenario.reference))
    line += fmt::format("; SSE {} of the step, RMSE on {} {}", value(j.step.sse_abs_pct, " %"),
                        faults::axis_name(scenario.metric.axis),
                        scenario.metric.quantity() == faults::MeasuredQuantity::velocity ? value(j.step.rmse_mps, " m/s") : value(j.step.rmse_m, " m"));
  if (j.tracking) line += "; " + reports::tracking_summary_line(*j.tracking, faults::resolve_tracking(scenario));
  if (j.tracking && fault_free)
    line += fmt::format("; fault-induced: RMSE 3D {}, SSE {}, peak deviation from the fault-free path {}",
                        value(j.tracking->fault_delta_rmse_3d_m, " m"), value(j.tracking->fault_delta_sse_abs_pct, " %"),
                        value(j.tracking->fault_peak_deviation_m, " m"));
  return line;
}

/// A seed from the command line: decimal digits only, within std::uint64_t.
std::uint64_t parse_seed(const std::string& text) {
  std::uint64_t seed = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (text.empty() || ec != std::errc{} || end != text.data() + text.size())
    throw UsageError(fmt::format("--seed '{}': expected an integer in [0, {}]", faults::shown(text),
                                 std::numeric_limits<std::uint64_t>::max()));
  return seed;
}

int fly(const FlyOptions& opt) {
  check_output_file("-o", opt.out, {opt.scenario_file});
  const std::optional<std::uint64_t> seed = opt.seed.empty() ? std::nullopt : std::optional(parse_seed(opt.seed));
  std::optional<faults::Scenario> scenario;
  if (!opt.scenario_file.empty()) scenario = faults::parse_scenario_file(opt.scenario_file);
  if (scenario && seed) scenario->seed = *seed;
  if (!scenario && opt.paired) {
    std::cerr << "quadfault fly: --paired needs a scenario file (the built-in step has no fault)\n";
    return kExitBadInput;
  }
  const auto fly_one = [&](const std::optional<faults::Scenario>& flown) {
    plant::FlightModel config = flown ? faults::make_flight_model(*flown) : builtin_step();
    if (seed) config.seed = *seed;
    config.plant = opt.plant == "reference" ? plant::PlantKind::reference : plant::PlantKind::bullet;
    if (opt.decimation) config.trace_decimation = *opt.decimation;
    // The scenario passed its own checks (the flight set-up's rules among them); what is left is a
    // command-line value such as --decimation: a bad one is exit 2, not an internal error.
    try {
      config.validate();
    } catch (const std::invalid_argument& e) {
      throw UsageError(fmt::format("{}: {}", opt.scenario_file.empty() ? "the built-in flight" : opt.scenario_file, e.what()));
    }
    const core::GainSet gains = gains_with_overrides(opt.controller, opt.gains);
    // A factory may refuse gains its rule let through (controller_registry.hpp): bad input.
    core::ControllerPair controller;
    if (const auto problem = core::build_problem(opt.controller, gains, config.vehicle, &controller))
      throw UsageError(fmt::format("controller '{}' refuses these gains: {}", opt.controller, *problem));
    return plant::fly(config, *controller.position, *controller.attitude);
  };
  const plant::FlightResult result = fly_one(scenario);
  std::optional<plant::FlightResult> fault_free;
  if (opt.paired) fault_free = fly_one(matrix::without_faults(*scenario));
  std::ostringstream csv;
  plant::write_trace_csv(csv, result);
  reports::write_file_atomically(opt.out, csv.str());
  // A message that starts with the outcome and its time (a crash's) is the outcome line itself.
  const std::string outcome = fmt::format("{} at t = ", plant::to_string(result.outcome));
  if (result.message.starts_with(outcome))
    std::cout << fmt::format("{}: {}", opt.controller, result.message);
  else
    std::cout << fmt::format("{}: {} at t = {:.3f} s{}", opt.controller, plant::to_string(result.outcome),
                             result.end_time_s, result.message.empty() ? "" : " (" + result.message + ")");
  if (!result.trace.empty()) {
    // The trace records every --decimation steps: its last sample may come before the flight's end.
    const plant::TraceSample& last = result.trace.back();
    const std::string when = last.t_s == result.end_time_s ? "final position" : fmt::format("position at the last sample (t = {:.3f} s)", last.t_s);
    std::cout << fmt::format("; {} ({}, {}, {}) m", when, reports::format_fixed(last.pos_W_m.x(), 4),
                             reports::format_fixed(last.pos_W_m.y(), 4), reports::format_fixed(last.pos_W_m.z(), 4));
  }
  std::cout << fmt::format("; {} samples -> {}", result.trace.size(), opt.out);
  if (scenario) std::cout << metrics_summary(*scenario, result, fault_free ? &*fault_free : nullptr);
  std::cout << "\n";
  return kExitOk;
}

}  // namespace

Action add_fly_command(CLI::App& app) {
  auto opt = std::make_shared<FlyOptions>();
  CLI::App* cmd = app.add_subcommand("fly", "Fly one scenario (default: a built-in 1 m climb) and write its trace CSV");
  cmd->add_option("scenario", opt->scenario_file, "Scenario YAML file (faults/catalog/*.yaml); omitted: the built-in step")
      ->check(CLI::ExistingFile);
  cmd->add_option("-c,--controller", opt->controller, "Registered controller (quadfault list controllers)")
      ->check(registered_controller())
      ->capture_default_str();
  cmd->add_option("-g,--gain", opt->gains, "Gain override KEY=VALUE (repeatable; quadfault list gains CONTROLLER)");
  cmd->add_option("--seed", opt->seed, "Override the scenario's seed")->check(non_empty());
  cmd->add_option("--plant", opt->plant, "bullet (the simulation) or reference (independent RK4)")
      ->check(CLI::IsMember({"bullet", "reference"}))
      ->capture_default_str();
  cmd->add_option("--decimation", opt->decimation,
                  "Record one sample every N physics steps (default: the plant's, 20 = 50 Hz at 1 kHz)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  cmd->add_option("-o,--out", opt->out, "Trace CSV to write")->capture_default_str();
  cmd->add_flag("--paired", opt->paired,
                "Also fly the scenario without its faults (same seed) and print the fault's own effect");
  return [opt] { return fly(*opt); };
}

}  // namespace quadfault::cli
