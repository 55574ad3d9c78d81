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
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

/// The median values of one benchmark, all times in ns.
struct Measured {
  std::map<std::string, double> values;  ///< "real_time", "cpu_time", "counter:NAME"
  std::optional<double> cv_percent;      ///< coefficient of variation of real_time, when aggregated
  long repetitions = 1;
  long threads = 1;
};

double time_unit_ns(const std::string& unit) {
  if (unit == "ns") return 1.0;
  if (unit == "us") return 1e3;
  if (unit == "ms") return 1e6;
  if (unit == "s") return 1e9;
  throw std::runtime_error("unknown time_unit '" + unit + "'");
}

bool is_counter_key(const std::string& key) {
  static const std::vector<std::string> kFixed = {
      "name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
      "repetition_index", "threads", "iterations", "real_time", "cpu_time", "time_unit",
      "aggregate_name", "aggregate_unit", "error_occurred", "error_message", "label"};
  return std::find(kFixed.begin(), kFixed.end(), key) == kFixed.end();
}

/// One run's values, times in ns.
std::map<std::string, double> run_values(const json& run) {
  std::map<std::string, double> v;
  const double scale = time_unit_ns(run.value("time_unit", std::string("ns")));
  v["real_time"] = run.at("real_time").get<double>() * scale;
  v["cpu_time"] = run.at("cpu_time").get<double>() * scale;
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
};

void collect(const std::string& path, Collected& out) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  out.contexts.push_back(doc.value("context", json::object()));
  std::map<std::string, std::vector<std::map<std::string, double>>> iterations;
  std::map<std::string, json> medians, cvs;
  for (const auto& run : doc.at("benchmarks")) {
    if (run.value("error_occurred", false)) continue;
    const std::string name = run.value("run_name", run.at("name").get<std::string>());
    if (std::find(out.order.begin(), out.order.end(), name) == out.order.end()) out.order.push_back(name);
    Measured& m = out.benchmarks[name];
    m.threads = run.value("threads", 1L);
    m.repetitions = run.value("repetitions", 1L);
    const std::string type = run.value("run_type", std::string("iteration"));
    if (type == "aggregate") {
      const std::string agg = run.value("aggregate_name", std::string());
      if (agg == "median") medians[name] = run;
      if (agg == "cv") cvs[name] = run;
    } else {
      iterations[name].push_back(run_values(run));
    }
  }
  for (auto& [name, m] : out.benchmarks) {
    if (const auto it = medians.find(name); it != medians.end()) {
      m.values = run_values(it->second);
    } else if (const auto runs = iterations.find(name); runs != iterations.end()) {
      for (const auto& [key, unused] : runs->second.front()) {
        std::vector<double> xs;
        for (const auto& r : runs->second)
          if (const auto v = r.find(key); v != r.end()) xs.push_back(v->second);
        m.values[key] = median(xs);
      }
    }
    // A cv aggregate stores the ratio stddev / mean in real_time (aggregate_unit "percentage").
    if (const auto it = cvs.find(name); it != cvs.end())
      m.cv_percent = 100.0 * it->second.at("real_time").get<double>();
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
  return time_unit_ns(unit.empty() ? std::string("ns") : unit);
}

std::optional<double> lookup(const Collected& c, const std::string& bench, const std::string& key) {
  const auto it = c.benchmarks.find(bench);
  if (it == c.benchmarks.end()) return std::nullopt;
  const auto v = it->second.values.find(key);
  if (v == it->second.values.end()) return std::nullopt;
  return v->second;
}

std::string target_table(const json& targets, const Collected& c) {
  std::ostringstream md;
  md << "| name | median | target | ratio | pass |\n|---|---:|---|---:|:---:|\n";
  for (const auto& t : targets.at("targets")) {
    const std::string row = t.at("row");
    const std::string bench = t.at("benchmark");
    const std::string key = t.value("value", std::string("real_time"));
    const std::string over = t.value("over", std::string());
    const std::string op = t.value("op", std::string("<="));
    if (op != "<=" && op != ">=") throw std::runtime_error("target '" + row + "': op must be <= or >=, got " + op);
    std::optional<double> bound;
    if (t.contains("bound")) bound = t.at("bound").get<double>();
    std::string unit = over.empty() ? t.value("unit", std::string(key.rfind("counter:", 0) == 0 ? "" : "ns")) : "x";
    std::optional<double> value = lookup(c, bench, key);
    if (value && !over.empty()) {
      const std::optional<double> base = lookup(c, over, key);
      value = base && *base != 0.0 ? std::optional<double>(*value / *base) : std::nullopt;
    } else if (value) {
      *value /= unit_divisor(unit, key);
    }
    const std::string unit_text = unit.empty() ? "" : (unit == "x" ? " x" : " " + unit);
    const std::string target_text =
        bound ? op + " " + format(*bound) + unit_text + (t.contains("note") ? " (" + t.at("note").get<std::string>() + ")" : "")
              : t.value("note", std::string("(no target)"));
    md << "| " << row << " | " << (value ? format(*value) + unit_text : std::string("not measured")) << " | "
       << target_text << " | ";
    if (value && bound) {
      const bool pass = op == "<=" ? *value <= *bound : *value >= *bound;
      md << format(*value / *bound) << " | " << (pass ? "yes" : "**no**") << " |\n";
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
    md << "| " << name << " | " << m.threads << " | " << format_time(m.values.at("real_time")) << " | "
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
  CLI11_PARSE(app, argc, argv);
  try {
    std::ifstream tin(targets_path);
    json targets;
    try {
      targets = json::parse(tin);
    } catch (const json::exception& e) {
      throw std::runtime_error(targets_path + ": " + e.what());
    }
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
    const std::string tmp = out_path + ".tmp";
    {
      std::ofstream out(tmp);
      out << md.str();
      if (!out) throw std::runtime_error("cannot write " + tmp);
    }
    if (std::rename(tmp.c_str(), out_path.c_str()) != 0) throw std::runtime_error("cannot rename " + tmp + " to " + out_path);
  } catch (const std::exception& e) {
    std::cerr << "bench_table: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
