// controller_latency (issue 15): the distribution of single control-step times of every registered
// controller, where Google Benchmark gives only a median. For each controller (the registry's
// names, so new laws and baselines appear without a line here) and each step, position (eq 13-22),
// attitude with mixer (eq 23-25) and full (one of each, as BM_FullStep), it times >= 10^6 single
// steps with the TSC around each (step_timer.hpp), replaying inputs recorded from the catalog's
// closed-loop flights (recorded_inputs.hpp; the controller is reset at the start of each flight,
// outside the timing), on three placements:
//   1 core           one thread pinned to the first allowed CPU, nothing else of ours running;
//   2 cores          two threads pinned to two CPUs, each with its own controller, started together
//                    (the two threads' samples make one distribution);
//   busy neighbour   one thread as "1 core" while a second, pinned to the other CPU, streams writes
//                    over a 64 MiB buffer (shared caches and memory bandwidth under load).
// The timer's own cost (an empty timed region) is measured the same way and reported; the step
// times include it. Writes JSON and a Markdown table (bench/run.sh appends it to bench.md).
//
//   controller_latency --catalog faults/catalog --json latency.json --md latency.md [--steps N] [--plugin PATH.so]...
//
// Bad input is exit 2, before anything is measured: a bad argument (--steps outside 1 .. 10^8), an
// output path the quadfault CLI would refuse (reports/cli/output_paths.hpp: a folder, device or
// symlink, an input, a place no file can be created), a bad catalog or one whose recording flight
// does not complete. The outputs are written atomically (reports::write_file_atomically); a write
// that still fails, or any other error, is exit 3.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <barrier>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "quadfault/core/controller_registry.hpp"
#include "tool_io.hpp"
#ifdef QUADFAULT_BENCH_PLUGINS
#include "quadfault/matrix/plugin_loader.hpp"
#endif
#include "recorded_inputs.hpp"
#include "step_timer.hpp"

namespace qc = quadfault::core;
namespace qb = quadfault::bench;

namespace {

enum class Step { position, attitude, full, timer };
constexpr const char* kStepNames[] = {"position", "attitude", "full", "timer"};

struct Distribution {
  double p50_ns = 0, p90_ns = 0, p99_ns = 0, p999_ns = 0, max_ns = 0;
  std::size_t samples = 0;
};

/// Nearest-rank percentiles of the samples (ticks), in ns.
Distribution summarize(std::vector<std::uint32_t> ticks, double ns_per_tick) {
  std::sort(ticks.begin(), ticks.end());
  const auto at = [&](double q) {
    const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(ticks.size())));
    return ns_per_tick * ticks[std::clamp<std::size_t>(rank, 1, ticks.size()) - 1];
  };
  return {at(0.50), at(0.90), at(0.99), at(0.999), ns_per_tick * ticks.back(), ticks.size()};
}

/// Times n steps of one kind of a fresh instance of controller `name`, replaying the flights in a
/// cycle; the samples go to out (reserved by the caller). Returns the number of failed steps.
std::size_t time_steps(const std::string& name, Step step, const std::vector<qb::RecordedFlight>& flights,
                       std::size_t n, std::vector<std::uint32_t>& out) {
  qc::ControllerPair pair = qc::make_controller(name, qc::default_gains(name), qc::VehicleParams{});
  qc::AttitudeCommand cmd;
  qc::RotorSpeedCommand rotors;
  std::size_t failed = 0;
  const auto record = [&](std::uint64_t t0, std::uint64_t t1, bool ok) {
    out.push_back(static_cast<std::uint32_t>(std::min<std::uint64_t>(t1 - t0, UINT32_MAX)));
    failed += ok ? 0 : 1;
  };
  const std::size_t warm_up = std::min<std::size_t>(n / 10, 20000);
  const std::size_t target = out.size() + n;
  std::size_t skipped = 0;
  while (out.size() < target) {
    for (const qb::RecordedFlight& flight : flights) {
      pair.position->reset(flight.position.front().measurement);
      pair.attitude->reset();
      const double attitude_dt_s = flight.attitude.front().dt_s;
      if (step == Step::attitude) {
        for (const qb::AttitudeTick& in : flight.attitude) {
          const std::uint64_t t0 = qb::ticks();
          const bool ok = pair.attitude->step(in.measurement, in.command, in.dt_s, rotors);
          const std::uint64_t t1 = qb::ticks();
          if (skipped < warm_up) { ++skipped; continue; }
          record(t0, t1, ok);
          if (out.size() == target) return failed;
        }
        continue;
      }
      for (const qb::PositionTick& in : flight.position) {
        bool ok = true;
        const std::uint64_t t0 = qb::ticks();
        if (step == Step::position) {
          ok = pair.position->step(in.measurement, in.reference, in.dt_s, cmd);
        } else if (step == Step::full) {
          ok = pair.position->step(in.measurement, in.reference, in.dt_s, cmd);
          ok = pair.attitude->step(in.attitude, cmd, attitude_dt_s, rotors) && ok;
        }
        const std::uint64_t t1 = qb::ticks();
        if (skipped < warm_up) { ++skipped; continue; }
        record(t0, t1, ok);
        if (out.size() == target) return failed;
      }
    }
  }
  return failed;
}

void pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  if (pthread_setaffinity_np(pthread_self(), sizeof(set), &set) != 0)
    throw std::runtime_error(fmt::format("cannot pin a thread to CPU {}", cpu));
}

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return {0};
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

/// Streams writes over 64 MiB until stop: a neighbour that loads the shared caches and memory.
void busy_neighbour(int cpu, const std::atomic<bool>& stop, std::atomic<bool>& running) {
  pin_to(cpu);
  std::vector<std::uint64_t> buffer(std::size_t{8} << 20);
  running = true;
  std::uint64_t x = 1;
  while (!stop.load(std::memory_order_relaxed))
    for (std::size_t i = 0; i < buffer.size(); i += 8) buffer[i] = (x = x * 6364136223846793005ull + 1);
}

struct Result {
  std::string controller, step, placement;
  Distribution d;
  std::size_t failed = 0;
};

struct Run {
  const std::vector<qb::RecordedFlight>& flights;
  std::size_t steps;
  double ns_per_tick;
  std::vector<int> cpus;
  std::uint64_t resolution_ticks;
};

Result measure(const Run& run, const std::string& name, Step step, const std::string& placement) {
  std::vector<std::uint32_t> samples;
  std::size_t failed = 0;
  if (placement == "2 cores") {
    std::vector<std::uint32_t> second;
    samples.reserve(2 * run.steps);
    second.reserve(run.steps);
    std::barrier start(2);
    std::size_t failed_second = 0;
    std::thread other([&] {
      pin_to(run.cpus[1]);
      start.arrive_and_wait();
      failed_second = time_steps(name, step, run.flights, run.steps, second);
    });
    pin_to(run.cpus[0]);
    start.arrive_and_wait();
    failed = time_steps(name, step, run.flights, run.steps, samples);
    other.join();
    samples.insert(samples.end(), second.begin(), second.end());
    failed += failed_second;
  } else {
    samples.reserve(run.steps);
    std::atomic<bool> stop = false, running = false;
    std::thread neighbour;
    if (placement == "busy neighbour") {
      neighbour = std::thread(busy_neighbour, run.cpus[1], std::cref(stop), std::ref(running));
      while (!running) std::this_thread::yield();
    }
    pin_to(run.cpus[0]);
    failed = time_steps(name, step, run.flights, run.steps, samples);
    stop = true;
    if (neighbour.joinable()) neighbour.join();
  }
  return {name, kStepNames[static_cast<int>(step)], placement, summarize(std::move(samples), run.ns_per_tick), failed};
}

nlohmann::ordered_json to_json(const Result& r) {
  nlohmann::ordered_json j;
  j["controller"] = r.controller;
  j["step"] = r.step;
  j["placement"] = r.placement;
  j["p50_ns"] = r.d.p50_ns;
  j["p90_ns"] = r.d.p90_ns;
  j["p99_ns"] = r.d.p99_ns;
  j["p99.9_ns"] = r.d.p999_ns;
  j["max_ns"] = r.d.max_ns;
  j["samples"] = r.d.samples;
  j["failed_steps"] = r.failed;
  return j;
}

std::string markdown(const std::vector<Result>& results, const Result& timer, const Run& run, std::size_t position_ticks,
                     std::size_t attitude_ticks) {
  std::string md = "## Control-step latency (controller_latency)\n\n";
  const std::string per_core = run.cpus.size() >= 2 ? fmt::format("2 cores: {} per core", run.steps)
                                                     : "one CPU allowed: the 2-core placements were skipped";
  md += fmt::format(
      "Single-step times of every registered controller, {} steps per distribution ({}), "
      "inputs replayed from the catalog's {} closed-loop flights ({} position and {} attitude ticks, dob on the "
      "reference plant). Clock: {}, {:.4f} ns per tick, resolution {:.1f} ns (smallest step of back-to-back reads). The times include the timer: an empty timed region "
      "takes p50 {:.1f} ns, p99 {:.1f} ns, max {:.1f} ns (measured the same way, 1 core). Percentiles are "
      "nearest-rank; max is a single sample (an interrupt or a migration of the VM's vCPU shows there).\n\n",
      run.steps, per_core, run.flights.size(), position_ticks, attitude_ticks, qb::kClockName, run.ns_per_tick,
      run.ns_per_tick * static_cast<double>(run.resolution_ticks), timer.d.p50_ns, timer.d.p99_ns, timer.d.max_ns);
  md += "| controller | step | placement | p50 (ns) | p90 (ns) | p99 (ns) | p99.9 (ns) | max (ns) | failed steps |\n";
  md += "|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const Result& r : results)
    md += fmt::format("| {} | {} | {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {} |\n", r.controller, r.step,
                      r.placement, r.d.p50_ns, r.d.p90_ns, r.d.p99_ns, r.d.p999_ns, r.d.max_ns, r.failed);
  return md;
}

/// The most steps per distribution: the 2-core placement holds two threads' samples of 4 bytes and
/// merges them into one vector of 2 N, 12 bytes a step (1.2 GB at 10^8; the default is 10^6).
constexpr std::size_t kMaxSteps = 100'000'000;

/// The outputs checked as the quadfault CLI checks its own (exit 2 before anything is measured):
/// neither may be a file of the catalog it reads, and they are two files (the Markdown would replace
/// the JSON), also when neither exists yet ("a.json" and "./a.json").
void check_outputs(const std::string& json_path, const std::string& md_path, const std::string& catalog) {
  std::vector<std::filesystem::path> inputs{catalog};
  std::error_code ec;
  for (auto it = std::filesystem::directory_iterator(catalog, ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec))
    inputs.push_back(it->path());
  qb::check_out_path("--json", json_path, inputs);
  qb::check_out_path("--md", md_path, inputs);
  const auto resolved = [](const std::string& path) {
    std::error_code ignored;
    return std::filesystem::weakly_canonical(std::filesystem::absolute(path), ignored);
  };
  if (resolved(json_path) == resolved(md_path))
    throw qb::BadInput(fmt::format("--md '{}': is the --json file; the two outputs need two paths", md_path));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Control-step latency distributions of every registered controller");
  std::string catalog, json_path, md_path;
  std::size_t steps = 1'000'000;
  app.add_option("--catalog", catalog, "Scenario catalog folder whose flights are recorded")->required();
  app.add_option("--json", json_path, "JSON output")->required();
  app.add_option("--md", md_path, "Markdown output")->required();
  app.add_option("--steps", steps, "Timed steps per distribution (>= 10^6 for a p99.9 worth reading; at most 10^8)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, kMaxSteps));
#ifdef QUADFAULT_BENCH_PLUGINS
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins, "Load controllers from a plugin (a shared library; repeatable): timed like the tree's");
#endif
  if (const std::optional<int> exit_code = qb::parse_command_line(app, argc, argv)) return *exit_code;
#ifdef QUADFAULT_BENCH_PLUGINS
  try {
    quadfault::matrix::load_plugins(std::vector<std::filesystem::path>(plugins.begin(), plugins.end()));
  } catch (const quadfault::matrix::PluginError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return qb::kExitBadInput;
  }
#endif
  try {
    check_outputs(json_path, md_path, catalog);
  } catch (const qb::BadInput& e) {
    std::cerr << "controller_latency: " << e.what() << "\n";
    return qb::kExitBadInput;
  }
  try {
    const std::vector<qb::RecordedFlight> flights = qb::record_catalog(catalog);
    std::size_t position_ticks = 0, attitude_ticks = 0;
    for (const auto& f : flights) {
      position_ticks += f.position.size();
      attitude_ticks += f.attitude.size();
    }
    const Run run{flights, steps, qb::ns_per_tick(), allowed_cpus(), qb::resolution_ticks()};
    std::vector<std::string> placements = {"1 core"};
    if (run.cpus.size() >= 2) placements.insert(placements.end(), {"2 cores", "busy neighbour"});
    else std::cerr << "controller_latency: one CPU allowed, the 2-core placements are skipped\n";

    const Result timer = measure(run, "dob", Step::timer, "1 core");
    std::vector<Result> results;
    for (const std::string& name : qc::controller_names())
      for (Step step : {Step::position, Step::attitude, Step::full})
        for (const std::string& placement : placements) {
          results.push_back(measure(run, name, step, placement));
          std::cerr << fmt::format("latency: {:<8} {:<8} {:<14} p50 {:7.1f} ns  p99.9 {:8.1f} ns\n", name,
                                   results.back().step, placement, results.back().d.p50_ns, results.back().d.p999_ns);
        }

    nlohmann::ordered_json doc;
    doc["clock"] = qb::kClockName;
    doc["ns_per_tick"] = run.ns_per_tick;
    doc["resolution_ns"] = run.ns_per_tick * static_cast<double>(run.resolution_ticks);
    doc["steps_per_distribution"] = steps;
    doc["cpus"] = run.cpus;
    doc["recorded"] = {{"flights", flights.size()}, {"position_ticks", position_ticks}, {"attitude_ticks", attitude_ticks}};
    doc["timer_overhead"] = to_json(timer);
    doc["results"] = nlohmann::ordered_json::array();
    for (const Result& r : results) doc["results"].push_back(to_json(r));
    // Checked before measuring: a write that fails now (a full disk) is an internal error, each file
    // whole or not there.
    qb::write_out(json_path, doc.dump(2) + "\n");
    qb::write_out(md_path, markdown(results, timer, run, position_ticks, attitude_ticks));
  } catch (const qb::BadInput& e) {  // a bad catalog, or one whose recording flight does not complete
    std::cerr << "controller_latency: " << e.what() << "\n";
    return qb::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "controller_latency: internal error: " << e.what() << "\n";
    return qb::kExitInternalError;
  }
  return 0;
}
