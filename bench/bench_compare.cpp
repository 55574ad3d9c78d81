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
#include "tool_io.hpp"

namespace fs = std::filesystem;

namespace {

using namespace quadfault::bench;

/// Per-repetition times (ns) of every benchmark in the run's JSON files, in file order of names.
struct Run {
  std::map<std::string, std::vector<double>> times;
  std::map<std::string, fs::path> file_of;  ///< the file each benchmark's repetitions came from
  std::vector<std::string> order;
  std::vector<fs::path> files;  ///< the JSON files read
};

constexpr const char* kTooFew = "too few repetitions to tell";

/// Longer than any benchmark name (Google Benchmark's are tens of bytes): a longer one is not a run's,
/// and std::regex_search recurses once per character (30,000 overflowed the stack).
constexpr std::size_t kMaxNameBytes = 1000;

/// Appends one Google Benchmark JSON file's repetitions to run; a malformed file or entry is an error
/// naming the file, the entry and the field (nlohmann's message says which and, for a syntax error,
/// the line and column). A name already read from another file of the run is refused: pooling two
/// files' repetitions would compare neither.
void read_file(const fs::path& file, Run& run) {
  run.files.push_back(file);
  const nlohmann::json doc = read_json_file(file);
  const nlohmann::json& benchmarks = benchmarks_of(doc, file);
  std::size_t repetitions = 0, aggregates = 0;
  for (std::size_t index = 0; index < benchmarks.size(); ++index) {
    const nlohmann::json& b = benchmarks[index];
    if (!b.is_object()) throw BadInput(file.string() + ": benchmarks[" + std::to_string(index) + "] is not an object");
    try {
      const auto run_type = field_or<std::string>(b, "run_type", &nlohmann::json::is_string, "a string", "iteration");
      const bool errored = field_or(b, "error_occurred", &nlohmann::json::is_boolean, "true or false", false);
      aggregates += run_type == "aggregate";
      if (run_type != "iteration" || errored) continue;  // aggregates and failed runs are not repetitions
      const std::string name = field(b, "run_name", &nlohmann::json::is_string, "a string").get<std::string>();
      if (name.size() > kMaxNameBytes)
        throw BadInput(fmt::format("field 'run_name' is {} bytes long, longer than a benchmark name (at most {})",
                                   name.size(), kMaxNameBytes));
      // The matrix benchmarks' work runs on worker threads: their wall time is the cost.
      const double t = positive_time_ns(b, name.find("workers:") != std::string::npos ? "real_time" : "cpu_time");
      auto [it, fresh] = run.times.try_emplace(name);
      if (fresh) run.order.push_back(name);
      const fs::path& first_file = run.file_of.try_emplace(name, file).first->second;
      if (first_file != file)
        throw BadInput(fmt::format("benchmark '{}' is also in {}: one run's files must not share a name (their "
                                   "repetitions would be pooled)",
                                   name, first_file.string()));
      it->second.push_back(t);
      ++repetitions;
    } catch (const std::exception& e) {
      throw BadInput(file.string() + ": benchmarks[" + std::to_string(index) + "]: " + e.what());
    }
  }
  if (repetitions == 0 && aggregates > 0)
    throw BadInput(file.string() + ": no per-repetition entries, only aggregates (run with --benchmark_repetitions "
                                   "and without --benchmark_report_aggregates_only)");
}

Run read_run(const fs::path& dir_arg) {
  const fs::path dir = fs::exists(dir_arg / "bench") ? dir_arg / "bench" : dir_arg;
  Run run;
  std::vector<fs::path> files;
  std::error_code ec;
  for (auto entry = fs::directory_iterator(dir, ec); !ec && entry != fs::directory_iterator(); entry.increment(ec))
    if (entry->path().extension() == ".json" && entry->path().stem().string().ends_with("_bench")) files.push_back(entry->path());
  if (ec) throw BadInput(dir.string() + ": cannot be listed: " + ec.message());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw BadInput(dir.string() + ": no *_bench.json (a bench/run.sh output folder?)");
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

/// A change, ratio - 1, as a percentage from x 0.01 to x 100 (-99.0 % to +9900.0 %); beyond, as the
/// factor ("x 150", "x 0.005"), whose percentage would read "+14900.0 %" or "-99.5 %", from
/// exact_ratio, the same ratio in long double, whose range holds any ratio of two doubles (1e-300 ns
/// against 1e299 ns overflows a double: it read "+inf %"; the reverse "-100.0 %"): "x 1e+599".
std::string change_text(double ratio, long double exact_ratio) {
  if (ratio >= 0.01 && ratio <= 100.0) return fmt::format("{:+.1f} %", 100.0 * (ratio - 1.0));
  return fmt::format("x {:.3g}", exact_ratio);
}

/// The verdict of one benchmark. When smallest_p(n1, n2) >= alpha no result of n1 and n2 repetitions
/// can reach p < alpha (at 0.05: 2 vs 2 gives p >= 1/3, 3 vs 3 >= 0.1, 3 vs 4 >= 0.057; 4 vs 4 can
/// reach 0.029), so "within noise" would claim what the sample cannot show.
std::string verdict_of(std::size_t n1, std::size_t n2, double p, double ratio, double alpha) {
  if (smallest_p(static_cast<int>(n1), static_cast<int>(n2)) >= alpha) return kTooFew;
  if (p >= alpha) return "within noise";
  return ratio < 1.0 ? "faster" : "slower";
}

std::string compare(const Run& old_run, const Run& new_run, const std::string& baseline_dir, double alpha,
                    const std::string& reference_pattern) {
  std::string md = fmt::format(
      "## Comparison with {}\n\nMann-Whitney U test per benchmark over the repetitions of each run (cpu_time; real "
      "time for the matrix), two-sided, alpha = {}. A benchmark moved when p < alpha; \"within noise\" otherwise, "
      "and \"{}\" when no result of that many repetitions could reach p < alpha (the exact test's smallest p for n1 "
      "and n2 values is 2 / C(n1 + n2, n1): 1/3 for 2 vs 2, 0.1 for 3 vs 3). Change = current median / baseline "
      "median - 1.\n\n",
      baseline_dir, alpha, kTooFew);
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
  int moved = 0, compared = 0, untold = 0;
  for (const std::string& name : new_run.order) {
    const auto it = old_run.times.find(name);
    if (it == old_run.times.end()) continue;
    const std::vector<double>& a = it->second;
    const std::vector<double>& b = new_run.times.at(name);
    const double ma = median(a), mb = median(b), p = mann_whitney_p(a, b);
    const double change = mb / ma - 1.0;
    const long double exact_ratio = static_cast<long double>(mb) / ma;
    const std::string verdict = verdict_of(a.size(), b.size(), p, mb / ma, alpha);
    moved += verdict == "faster" || verdict == "slower";
    untold += verdict == kTooFew;
    ++compared;
    const std::string against =
        references.empty() ? "-"
                           : change_text((1.0 + change) / (1.0 + reference), exact_ratio / (1.0L + reference));
    md += fmt::format("| {} | {:.4g} ns | {:.4g} ns | {} | {} vs {} | {:.4f} | {} | {} |\n", markdown_cell(name), ma, mb,
                      change_text(mb / ma, exact_ratio), a.size(), b.size(), p, verdict, against);
  }
  if (compared == 0) throw BadInput("no benchmark is in both runs: nothing to compare");
  std::vector<std::string> only_old, only_new;
  for (const std::string& name : old_run.order)
    if (!new_run.times.contains(name)) only_old.push_back(name);
  for (const std::string& name : new_run.order)
    if (!old_run.times.contains(name)) only_new.push_back(name);
  if (!only_old.empty()) md += fmt::format("\nOnly in the baseline (not compared): {}.\n", fmt::join(only_old, ", "));
  if (!only_new.empty()) md += fmt::format("\nOnly in the current run (not compared): {}.\n", fmt::join(only_new, ", "));
  md += fmt::format("\n{} of {} benchmarks moved beyond the noise.", moved, compared);
  if (untold > 0)
    md += fmt::format(" {} of the {} had too few repetitions to tell (no result of theirs could reach p < {}).", untold,
                      compared, alpha);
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
  if (const std::optional<int> exit_code = parse_command_line(app, argc, argv)) return *exit_code;
  const bool out_path_given = out_option->count() > 0;
  if (!(alpha > 0.0 && alpha < 1.0)) {
    std::cerr << "bench_compare: --alpha " << alpha << " must be in (0, 1)\n";
    return kExitBadInput;
  }
  try {
    std::regex check(reference_pattern);
  } catch (const std::regex_error& e) {
    std::cerr << "bench_compare: --reference '" << reference_pattern << "' is not a regular expression: " << e.what() << "\n";
    return kExitBadInput;
  }
  try {
    const Run old_run = read_run(baseline_dir), new_run = read_run(current_dir);
    if (out_path_given) {
      std::vector<fs::path> inputs = old_run.files;
      inputs.insert(inputs.end(), new_run.files.begin(), new_run.files.end());
      check_out_path("--out", out_path, inputs);
    }
    const std::string md = compare(old_run, new_run, baseline_dir, alpha, reference_pattern);
    if (out_path_given) write_out(out_path, md);
    std::cout << md;
  } catch (const BadInput& e) {
    std::cerr << "bench_compare: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "bench_compare: internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return 0;
}
