// bench_compare (issue 15): which benchmarks moved beyond the noise between two runs of bench/run.sh.
// For every benchmark in both runs it takes the per-repetition times (cpu_time; real_time for the
// matrix benchmarks, whose work runs on worker threads) and applies the Mann-Whitney U test, as
// Google Benchmark's tools/compare.py does (scipy's default): exact two-sided p-value when a sample has
// at most 8 values and none are tied, otherwise the normal approximation with tie and continuity
// corrections (bench/mann_whitney.hpp).
// A benchmark moved when p < alpha; the change is the ratio of the medians.
// A shared machine's speed drifts between runs, and five repetitions can make a 1 % drift significant
// for every benchmark whose repetitions spread less than that. The reference benchmarks time code outside quadfault (libm's sin, cos and pow, a
// bare Bullet world: --reference); their median change is the machine's, and each benchmark's change
// is also given against it.
//
//   bench_compare --baseline OLD_DIR --current NEW_DIR [--alpha 0.05] [--reference REGEX] [--out compare.md]
// OLD_DIR and NEW_DIR hold the *_bench.json files of a run (REPORT_DIR/bench or REPORT_DIR). Bad
// input (a missing folder, a malformed file or entry, a bad --reference) is exit 2, nothing written.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "mann_whitney.hpp"

namespace fs = std::filesystem;

namespace {

using quadfault::bench::mann_whitney_p;
using quadfault::bench::median;

/// Per-repetition times (ns) of every benchmark in the run's JSON files, in file order of names.
struct Run {
  std::map<std::string, std::vector<double>> times;
  std::vector<std::string> order;
  std::vector<fs::path> files;  ///< the JSON files read
};

/// Longer than any benchmark name (Google Benchmark's are tens of bytes): a longer one is not a run's,
/// and std::regex_search recurses once per character (30,000 overflowed the stack).
constexpr std::size_t kMaxNameBytes = 1000;

double unit_ns(const std::string& unit) {
  if (unit == "ns") return 1.0;
  if (unit == "us") return 1e3;
  if (unit == "ms") return 1e6;
  if (unit == "s") return 1e9;
  throw std::runtime_error("field 'time_unit' is not ns, us, ms or s: \"" + unit + "\"");
}

/// b[key], which must be there and be of the JSON type `is` tests; else an error naming the field
/// and its value.
const nlohmann::json& field(const nlohmann::json& b, const char* key, bool (nlohmann::json::*is)() const noexcept,
                            const char* type) {
  const auto it = b.find(key);
  if (it == b.end()) throw std::runtime_error(std::string("field '") + key + "' is missing");
  if (!((*it).*is)()) throw std::runtime_error(std::string("field '") + key + "' is not " + type + ": " + it->dump());
  return *it;
}

/// Appends one Google Benchmark JSON file's repetitions to run; a malformed file or entry is an error
/// naming the file, the entry and the field (nlohmann's message says which and, for a syntax error,
/// the line and column).
void read_file(const fs::path& file, Run& run) {
  std::error_code ec;
  if (!fs::is_regular_file(fs::status(file, ec)))  // a FIFO would block the read, a folder fail it
    throw std::runtime_error(file.string() + ": is not a regular file");
  run.files.push_back(file);
  std::ifstream in(file);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file.string() + ": not JSON: " + e.what());
  }
  if (!doc.contains("benchmarks") || !doc["benchmarks"].is_array())
    throw std::runtime_error(file.string() + ": no \"benchmarks\" array (Google Benchmark's JSON output?)");
  const nlohmann::json& benchmarks = doc["benchmarks"];
  for (std::size_t index = 0; index < benchmarks.size(); ++index) {
    const nlohmann::json& b = benchmarks[index];
    if (!b.is_object()) throw std::runtime_error(file.string() + ": benchmarks[" + std::to_string(index) + "] is not an object");
    try {
      const std::string run_type =
          b.contains("run_type") ? field(b, "run_type", &nlohmann::json::is_string, "a string").get<std::string>() : "iteration";
      const bool errored = b.contains("error_occurred") &&
                           field(b, "error_occurred", &nlohmann::json::is_boolean, "true or false").get<bool>();
      if (run_type != "iteration" || errored) continue;  // aggregates and failed runs are not repetitions
      const std::string name = field(b, "run_name", &nlohmann::json::is_string, "a string").get<std::string>();
      if (name.size() > kMaxNameBytes)
        throw std::runtime_error(fmt::format("field 'run_name' is {} bytes long, longer than a benchmark name (at most {})",
                                             name.size(), kMaxNameBytes));
      // The matrix benchmarks' work runs on worker threads: their wall time is the cost.
      const char* time_key = name.find("workers:") != std::string::npos ? "real_time" : "cpu_time";
      const double time = field(b, time_key, &nlohmann::json::is_number, "a number").get<double>();
      if (!(std::isfinite(time) && time > 0.0))
        throw std::runtime_error(std::string("field '") + time_key + "' is not a positive time: " + b[time_key].dump());
      const double t =
          time * unit_ns(b.contains("time_unit") ? field(b, "time_unit", &nlohmann::json::is_string, "a string").get<std::string>() : "ns");
      if (!std::isfinite(t))
        throw std::runtime_error(std::string("field '") + time_key + "' overflows in nanoseconds: " + b[time_key].dump());
      auto [it, fresh] = run.times.try_emplace(name);
      if (fresh) run.order.push_back(name);
      it->second.push_back(t);
    } catch (const std::exception& e) {
      throw std::runtime_error(file.string() + ": benchmarks[" + std::to_string(index) + "]: " + e.what());
    }
  }
}

Run read_run(const fs::path& dir_arg) {
  const fs::path dir = fs::exists(dir_arg / "bench") ? dir_arg / "bench" : dir_arg;
  Run run;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".json" && entry.path().stem().string().ends_with("_bench")) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(dir.string() + ": no *_bench.json (a bench/run.sh output folder?)");
  for (const fs::path& file : files) read_file(file, run);
  return run;
}

/// The change of the benchmarks of code outside quadfault (names matching the pattern): what the
/// machine's own speed did between the runs.
std::vector<double> reference_changes(const Run& old_run, const Run& new_run, const std::regex& reference) {
  std::vector<double> changes;
  for (const std::string& name : new_run.order) {
    const auto it = old_run.times.find(name);
    if (it != old_run.times.end() && std::regex_search(name, reference))
      changes.push_back(median(new_run.times.at(name)) / median(it->second) - 1.0);
  }
  return changes;
}

std::string compare(const Run& old_run, const Run& new_run, const std::string& baseline_dir, double alpha,
                    const std::string& reference_pattern) {
  std::string md = fmt::format(
      "## Comparison with {}\n\nMann-Whitney U test per benchmark over the repetitions of each run (cpu_time; real "
      "time for the matrix), two-sided, alpha = {}. A benchmark moved when p < alpha; \"within noise\" otherwise. "
      "Change = current median / baseline median - 1.\n\n",
      baseline_dir, alpha);
  std::vector<double> references = reference_changes(old_run, new_run, std::regex(reference_pattern));
  double reference = 0.0;
  if (references.empty()) {
    md += fmt::format("No reference benchmark (a name matching `{}`) is in both runs, so what the machine's own speed "
                      "did between them is not known.\n\n",
                      reference_pattern);
  } else {
    reference = median(references);
    const auto [low, high] = std::minmax_element(references.begin(), references.end());
    md += fmt::format(
        "Reference benchmarks (names matching `{}`: code outside quadfault, such as libm or a bare Bullet world): {} "
        "in both runs, changes {:+.1f} % to {:+.1f} %, median {:+.1f} %. Their move is the machine's speed between the "
        "runs, not the code's; the last column divides it out: (1 + change) / {:.4f} - 1.\n\n",
        reference_pattern, references.size(), 100.0 * *low, 100.0 * *high, 100.0 * reference, 1.0 + reference);
  }
  md += "| benchmark | baseline median | current median | change | repetitions | p | verdict | change against the reference |\n"
        "|---|---:|---:|---:|---:|---:|---|---:|\n";
  int moved = 0, compared = 0;
  for (const std::string& name : new_run.order) {
    const auto it = old_run.times.find(name);
    if (it == old_run.times.end()) continue;
    const std::vector<double>& a = it->second;
    const std::vector<double>& b = new_run.times.at(name);
    const double ma = median(a), mb = median(b), p = mann_whitney_p(a, b);
    const double change = mb / ma - 1.0;
    std::string verdict = "within noise";
    if (a.size() < 2 || b.size() < 2) verdict = "too few repetitions";
    else if (p < alpha) verdict = change < 0.0 ? "faster" : "slower";
    moved += verdict == "faster" || verdict == "slower";
    ++compared;
    const std::string against =
        references.empty() ? "-" : fmt::format("{:+.1f} %", 100.0 * ((1.0 + change) / (1.0 + reference) - 1.0));
    md += fmt::format("| {} | {:.4g} ns | {:.4g} ns | {:+.1f} % | {} vs {} | {:.4f} | {} | {} |\n", name, ma, mb,
                      100.0 * change, a.size(), b.size(), p, verdict, against);
  }
  if (compared == 0) throw std::runtime_error("no benchmark is in both runs: nothing to compare");
  std::vector<std::string> only_old, only_new;
  for (const std::string& name : old_run.order)
    if (!new_run.times.contains(name)) only_old.push_back(name);
  for (const std::string& name : new_run.order)
    if (!old_run.times.contains(name)) only_new.push_back(name);
  if (!only_old.empty()) md += fmt::format("\nOnly in the baseline (not compared): {}.\n", fmt::join(only_old, ", "));
  if (!only_new.empty()) md += fmt::format("\nOnly in the current run (not compared): {}.\n", fmt::join(only_new, ", "));
  md += fmt::format("\n{} of {} benchmarks moved beyond the noise.", moved, compared);
  if (!references.empty()) md += fmt::format(" The machine's own speed moved by {:+.1f} %: see the last column.", 100.0 * reference);
  return md + "\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Which benchmarks moved beyond the noise between two bench/run.sh outputs (Mann-Whitney U test)");
  std::string baseline_dir, current_dir, out_path, reference_pattern = "^BM_(Std|BareWorld)";
  double alpha = 0.05;
  app.add_option("--baseline", baseline_dir, "Output folder of the earlier run")->required()->check(CLI::ExistingDirectory);
  app.add_option("--current", current_dir, "Output folder of this run")->required()->check(CLI::ExistingDirectory);
  app.add_option("--alpha", alpha, "Significance level of the two-sided test")->capture_default_str();
  app.add_option("--reference", reference_pattern,
                 "Benchmarks of code outside quadfault (ECMAScript regex on the name): their change is the machine's")
      ->capture_default_str();
  const CLI::Option* out_option = app.add_option("--out", out_path, "Also write the Markdown table here");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // --help is 0; a bad argument is bad input: 2
  }
  const bool out_path_given = out_option->count() > 0;
  if (!(alpha > 0.0 && alpha < 1.0)) {
    std::cerr << "bench_compare: --alpha " << alpha << " must be in (0, 1)\n";
    return 2;
  }
  try {
    std::regex check(reference_pattern);
  } catch (const std::regex_error& e) {
    std::cerr << "bench_compare: --reference '" << reference_pattern << "' is not a regular expression: " << e.what() << "\n";
    return 2;
  }
  try {
    const Run old_run = read_run(baseline_dir), new_run = read_run(current_dir);
    if (out_path_given && out_path.empty()) throw std::runtime_error("--out: empty path");
    for (const Run* run : {&old_run, &new_run})
      for (const fs::path& input : run->files) {
        std::error_code ec;
        if (!out_path.empty() && fs::equivalent(out_path, input, ec))
          throw std::runtime_error("--out " + out_path + ": is the input " + input.string() + "; refusing to overwrite an input");
      }
    const std::string md = compare(old_run, new_run, baseline_dir, alpha, reference_pattern);
    if (!out_path.empty()) {
      // Written beside and renamed into place: a failed write leaves no file.
      const fs::path partial = out_path + ".partial";
      std::ofstream out(partial);
      out << md;
      out.close();
      if (!out) {
        std::error_code ignored;
        fs::remove(partial, ignored);
        throw std::runtime_error(out_path + ": cannot be written");
      }
      std::error_code renamed;
      fs::rename(partial, out_path, renamed);
      if (renamed) {
        std::error_code ignored;
        fs::remove(partial, ignored);
        throw std::runtime_error(out_path + ": cannot be written (" + renamed.message() + ")");
      }
    }
    std::cout << md;
  } catch (const std::exception& e) {
    std::cerr << "bench_compare: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
