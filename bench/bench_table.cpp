// bench_table: the Markdown report of the benchmark suites (issue 7). Reads Google Benchmark JSON
// files and a targets file, writes one table of the targets (name, median, target, ratio, pass) and
// one of every benchmark's medians. Medians come from the "median" aggregate when the run had
// repetitions, otherwise from the median of the runs in the file.
//
//   bench_table --targets bench/targets.json --out report/bench/bench.md report/bench/*.json
//
// A target row reads one value of one benchmark: "real_time" or "cpu_time" (converted to the row's
// unit: ns, us, ms, s) or "counter:NAME" (divided by 1024 for the unit KiB); with "over" it is the
// ratio of that value to the same value of another benchmark. ratio = value / bound; pass when the
// value is on the right side of the bound. A benchmark missing from the JSON gives "not measured".
// Bad input (a malformed file, entry or field, named; a time that is not a positive number; an --out
// that is one of the inputs) is exit 2, nothing written; an internal error exit 3.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "tool_io.hpp"

namespace {

using nlohmann::json;
using namespace quadfault::bench;

/// The median values of one benchmark, all times in ns.
struct Measured {
  std::map<std::string, double> values;  ///< "real_time", "cpu_time", "counter:NAME"
  std::optional<double> cv_percent;      ///< coefficient of variation of real_time, when aggregated
  long repetitions = 1;
  long threads = 1;
};

bool is_counter_key(const std::string& key) {
  static const std::vector<std::string> kFixed = {
      "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
      "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
      "aggregate_name", "aggregate_unit", "error_occurred", "error_message", "label"};
  return std::find(kFixed.begin(), kFixed.end(), key) == kFixed.end();
}

/// One run's values, times in ns; a time that is not a positive number is an error naming the field.
std::map<std::string, double> run_values(const json& run) {
  std::map<std::string, double> v;
  v["real_time"] = positive_time_ns(run, "real_time");
  v["cpu_time"] = positive_time_ns(run, "cpu_time");
  for (const auto& [key, value] : run.items())
    if (is_counter_key(key) && value.is_number()) v["counter:" + key] = value.get<double>();
  return v;
}

double median(std::vector<double> xs) {
  std::sort(xs.begin(), xs.end());
  const std::size_t n = xs.size();
  return n % 2 == 1 ? xs[n / 2] : 0.5 * (xs[n / 2 - 1] + xs[n / 2]);
}

struct Collected {
  std::map<std::string, Measured> benchmarks;
  std::vector<std::string> order;  ///< run names in file order
  std::vector<json> contexts;
  std::map<std::string, std::string> file_of;  ///< the input file each run name came from
};

/// The context fields context_text reads, checked: of the wrong type they are an error naming them.
void check_context(const json& ctx) {
  for (const char* key : {"host_name", "date", "library_build_type"})
    if (ctx.contains(key)) field(ctx, key, &json::is_string, "a string");
  for (const char* key : {"num_cpus", "mhz_per_cpu"})
    if (ctx.contains(key)) field(ctx, key, &json::is_number, "a number");
  if (ctx.contains("load_avg")) {
    const json& load = field(ctx, "load_avg", &json::is_array, "an array");
    if (!load.empty() && !load[0].is_number()) throw BadInput("field 'load_avg' is not an array of numbers: " + load.dump());
  }
}

/// One entry of the file into out (its medians, or its repetitions into iterations).
void collect_entry(const std::string& path, const json& run, Collected& out,
                   std::map<std::string, std::vector<std::map<std::string, double>>>& iterations,
                   std::map<std::string, json>& medians, std::map<std::string, json>& cvs) {
  if (!run.is_object()) throw BadInput("is not an object");
  if (field_or(run, "error_occurred", &json::is_boolean, "true or false", false)) return;
  const std::string name = run.contains("run_name") ? field(run, "run_name", &json::is_string, "a string").get<std::string>()
                                                    : field(run, "name", &json::is_string, "a string").get<std::string>();
  // One name in two input files would take the later file's values for both, without a word.
  if (const std::string& first = out.file_of.try_emplace(name, path).first->second; first != path)
    throw BadInput("benchmark '" + name + "' is also in " + first + ": the input files must not share a name");
  if (std::find(out.order.begin(), out.order.end(), name) == out.order.end()) out.order.push_back(name);
  Measured& m = out.benchmarks[name];
  m.threads = field_or(run, "threads", &json::is_number_integer, "an integer", 1L);
  m.repetitions = field_or(run, "repetitions", &json::is_number_integer, "an integer", 1L);
  const auto type = field_or<std::string>(run, "run_type", &json::is_string, "a string", "iteration");
  if (type == "aggregate") {
    const auto agg = field_or<std::string>(run, "aggregate_name", &json::is_string, "a string", "");
    if (agg == "median") medians[name] = run;
    // A cv aggregate stores the ratio stddev / mean in real_time (aggregate_unit "percentage").
    if (agg == "cv") cvs[name] = field(run, "real_time", &json::is_number, "a number");
  } else {
    iterations[name].push_back(run_values(run));
  }
}

void collect(const std::string& path, Collected& out) {
  const json doc = read_json_file(path);
  const json& benchmarks = benchmarks_of(doc, path);
  const json ctx = doc.value("context", json::object());
  try {
    if (!ctx.is_object()) throw BadInput("is not an object");
    check_context(ctx);
  } catch (const BadInput& e) {
    throw BadInput(path + ": context: " + e.what());
  }
  out.contexts.push_back(ctx);
  std::map<std::string, std::vector<std::map<std::string, double>>> iterations;
  std::map<std::string, json> medians, cvs;
  for (std::size_t index = 0; index < benchmarks.size(); ++index) {
    try {
      collect_entry(path, benchmarks[index], out, iterations, medians, cvs);
    } catch (const std::exception& e) {
      throw BadInput(path + ": benchmarks[" + std::to_string(index) + "]: " + e.what());
    }
  }
  for (auto& [name, m] : out.benchmarks) {
    if (const auto it = medians.find(name); it != medians.end()) {
      try {
        m.values = run_values(it->second);
      } catch (const BadInput& e) {
        throw BadInput(path + ": the median of " + name + ": " + e.what());
      }
    } else if (const auto runs = iterations.find(name); runs != iterations.end()) {
      for (const auto& [key, unused] : runs->second.front()) {
        std::vector<double> xs;
        for (const auto& r : runs->second)
          if (const auto v = r.find(key); v != r.end()) xs.push_back(v->second);
        m.values[key] = median(xs);
      }
    } else if (m.values.empty()) {
      throw BadInput(path + ": " + name + ": no repetition and no \"median\" aggregate to take its median from");
    }
    if (const auto it = cvs.find(name); it != cvs.end()) m.cv_percent = 100.0 * it->second.get<double>();
  }
}

std::string format(double x) {
  char buf[64];
  const double a = std::abs(x);
  if (a != 0.0 && (a >= 1e6 || a < 1e-2))
    std::snprintf(buf, sizeof buf, "%.3g", x);
  else if (a >= 100.0)
    std::snprintf(buf, sizeof buf, "%.0f", x);
  else
    std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

/// A time in ns with the unit that keeps it readable.
std::string format_time(double ns) {
  if (ns >= 1e9) return format(ns / 1e9) + " s";
  if (ns >= 1e6) return format(ns / 1e6) + " ms";
  if (ns >= 1e4) return format(ns / 1e3) + " us";
  return format(ns) + " ns";
}

double unit_divisor(const std::string& unit, const std::string& value_key) {
  if (value_key.rfind("counter:", 0) == 0) return unit == "KiB" ? 1024.0 : 1.0;
  return unit_ns(unit.empty() ? std::string("ns") : unit);
}

std::optional<double> lookup(const Collected& c, const std::string& bench, const std::string& key) {
  const auto it = c.benchmarks.find(bench);
  if (it == c.benchmarks.end()) return std::nullopt;
  const auto v = it->second.values.find(key);
  if (v == it->second.values.end()) return std::nullopt;
  return v->second;
}

/// One row of the targets file, checked.
struct Target {
  std::string row, benchmark, value_key, over, op, unit;
  std::optional<std::string> note;
  std::optional<double> bound;
};

Target read_target(const json& t) {
  if (!t.is_object()) throw BadInput("is not an object");
  const auto text = [&](const char* key, const char* absent) {
    return field_or<std::string>(t, key, &json::is_string, "a string", absent);
  };
  Target target{field(t, "row", &json::is_string, "a string").get<std::string>(),
                field(t, "benchmark", &json::is_string, "a string").get<std::string>(),
                text("value", "real_time"), text("over", ""), text("op", "<="), "", std::nullopt, std::nullopt};
  const bool counter = target.value_key.rfind("counter:", 0) == 0;
  if (!counter && target.value_key != "real_time" && target.value_key != "cpu_time")
    throw BadInput("field 'value' is not real_time, cpu_time or counter:NAME: \"" + target.value_key + "\"");
  if (target.op != "<=" && target.op != ">=") throw BadInput("field 'op' is not <= or >=: \"" + target.op + "\"");
  target.unit = target.over.empty() ? text("unit", counter ? "" : "ns") : "x";
  if (!counter && target.over.empty() && target.unit != "ns" && target.unit != "us" && target.unit != "ms" && target.unit != "s")
    throw BadInput("field 'unit' is not ns, us, ms or s (the value is a time): \"" + target.unit + "\"");
  if (t.contains("note")) target.note = text("note", "");
  if (t.contains("bound")) target.bound = field(t, "bound", &json::is_number, "a number").get<double>();
  return target;
}

/// The targets file's rows; an error names the file, the row's index and the field.
std::vector<Target> read_targets(const std::string& path) {
  const json doc = read_json_file(path);
  if (!doc.is_object() || !doc.contains("targets") || !doc["targets"].is_array())
    throw BadInput(path + ": no \"targets\" array");
  std::vector<Target> targets;
  for (std::size_t index = 0; index < doc["targets"].size(); ++index) {
    try {
      targets.push_back(read_target(doc["targets"][index]));
    } catch (const BadInput& e) {
      throw BadInput(path + ": targets[" + std::to_string(index) + "]: " + e.what());
    }
  }
  return targets;
}

std::string target_table(const std::vector<Target>& targets, const Collected& c) {
  std::ostringstream md;
  md << "| name | median | target | ratio | pass |\n|---|---:|---|---:|:---:|\n";
  for (const Target& t : targets) {
    std::optional<double> value = lookup(c, t.benchmark, t.value_key);
    if (value && !t.over.empty()) {
      const std::optional<double> base = lookup(c, t.over, t.value_key);
      value = base && *base != 0.0 ? std::optional<double>(*value / *base) : std::nullopt;
    } else if (value) {
      *value /= unit_divisor(t.unit, t.value_key);
    }
    const std::string unit_text = t.unit.empty() ? "" : (t.unit == "x" ? " x" : " " + t.unit);
    const std::string target_text =
        t.bound ? t.op + " " + format(*t.bound) + unit_text + (t.note ? " (" + *t.note + ")" : "") : t.note.value_or("(no target)");
    md << "| " << markdown_cell(t.row) << " | " << (value ? format(*value) + unit_text : std::string("not measured")) << " | "
       << markdown_cell(target_text) << " | ";
    if (value && t.bound) {
      const bool pass = t.op == "<=" ? *value <= *t.bound : *value >= *t.bound;
      md << format(*value / *t.bound) << " | " << (pass ? "yes" : "**no**") << " |\n";
    } else {
      md << "- | - |\n";
    }
  }
  return md.str();
}

std::string median_table(const Collected& c) {
  std::ostringstream md;
  md << "| benchmark | threads | real time | cpu time | cv (real) | repetitions | counters |\n"
        "|---|---:|---:|---:|---:|---:|---|\n";
  for (const auto& name : c.order) {
    const Measured& m = c.benchmarks.at(name);
    std::string counters;
    for (const auto& [key, value] : m.values)
      if (key.rfind("counter:", 0) == 0) counters += (counters.empty() ? "" : ", ") + key.substr(8) + " " + format(value);
    md << "| " << markdown_cell(name) << " | " << m.threads << " | " << format_time(m.values.at("real_time")) << " | "
       << format_time(m.values.at("cpu_time")) << " | "
       << (m.cv_percent ? format(*m.cv_percent) + " %" : std::string("-")) << " | " << m.repetitions << " | "
       << counters << " |\n";
  }
  return md.str();
}

std::string context_text(const std::vector<json>& contexts) {
  if (contexts.empty()) return "";
  const json& ctx = contexts.front();
  std::ostringstream md;
  md << "Machine: " << ctx.value("host_name", std::string("?")) << ", " << ctx.value("num_cpus", 0)
     << " CPUs at " << ctx.value("mhz_per_cpu", 0) << " MHz; run " << ctx.value("date", std::string("?"));
  if (ctx.contains("load_avg") && ctx["load_avg"].is_array() && !ctx["load_avg"].empty())
    md << "; load average at start " << format(ctx["load_avg"][0].get<double>());
  md << ". Google Benchmark library build: " << ctx.value("library_build_type", std::string("?")) << ".\n";
  return md.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Markdown table of Google Benchmark medians against quadfault's targets"};
  std::string targets_path, out_path;
  std::vector<std::string> inputs;
  app.add_option("--targets", targets_path, "targets file (JSON)")->required()->check(CLI::ExistingFile);
  app.add_option("--out", out_path, "Markdown file to write")->required();
  app.add_option("inputs", inputs, "Google Benchmark JSON files")->required()->check(CLI::ExistingFile);
  if (const std::optional<int> exit_code = parse_command_line(app, argc, argv)) return *exit_code;
  try {
    std::vector<std::filesystem::path> input_files(inputs.begin(), inputs.end());
    input_files.push_back(targets_path);
    check_out_path("--out", out_path, input_files);
    const std::vector<Target> targets = read_targets(targets_path);
    Collected c;
    for (const auto& path : inputs) collect(path, c);
    std::ostringstream md;
    md << "# Benchmarks\n\n" << context_text(c.contexts)
       << "Medians over the repetitions of each benchmark (the machine is shared: the median, not the "
          "mean, and the coefficient of variation shows the noise). Timings are not asserted in ctest.\n\n"
       << "## Targets\n\n" << target_table(targets, c) << "\n## All medians\n\n"
       << "cpu time is the cost of one call on one core; with threads > 1, real time is the wall time "
          "per call of the whole machine.\n\n"
       << median_table(c);
    write_out(out_path, md.str());
  } catch (const BadInput& e) {
    std::cerr << "bench_table: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "bench_table: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return 0;
}
