// bench_compare (issue 15): which benchmarks moved beyond the noise between two runs of bench/run.sh.
// For every benchmark in both runs it takes the per-repetition times (cpu_time; real_time for the
// matrix benchmarks, whose work runs on worker threads) and applies the Mann-Whitney U test, as
// Google Benchmark's tools/compare.py does: exact two-sided p-value for small samples without ties,
// otherwise the normal approximation with tie and continuity corrections. A benchmark moved when
// p < alpha; the change is the ratio of the medians.
//
//   bench_compare --baseline OLD_DIR --current NEW_DIR [--alpha 0.05] [--out compare.md]
// OLD_DIR and NEW_DIR hold the *_bench.json files of a run (REPORT_DIR/bench or REPORT_DIR).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

/// Per-repetition times (ns) of every benchmark in the run's JSON files, in file order of names.
struct Run {
  std::map<std::string, std::vector<double>> times;
  std::vector<std::string> order;
};

double unit_ns(const std::string& unit) {
  if (unit == "us") return 1e3;
  if (unit == "ms") return 1e6;
  if (unit == "s") return 1e9;
  return 1.0;
}

Run read_run(const fs::path& dir_arg) {
  const fs::path dir = fs::exists(dir_arg / "bench") ? dir_arg / "bench" : dir_arg;
  Run run;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".json" && entry.path().stem().string().ends_with("_bench")) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::runtime_error(dir.string() + ": no *_bench.json (a bench/run.sh output folder?)");
  for (const fs::path& file : files) {
    std::ifstream in(file);
    const nlohmann::json doc = nlohmann::json::parse(in);
    for (const auto& b : doc.at("benchmarks")) {
      if (b.value("run_type", "iteration") != "iteration" || b.value("error_occurred", false)) continue;
      const std::string name = b.at("run_name").get<std::string>();
      const bool wall = name.find("workers:") != std::string::npos;
      const double t = b.at(wall ? "real_time" : "cpu_time").get<double>() * unit_ns(b.value("time_unit", "ns"));
      auto [it, fresh] = run.times.try_emplace(name);
      if (fresh) run.order.push_back(name);
      it->second.push_back(t);
    }
  }
  return run;
}

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

/// Number of arrangements of n1 + n2 distinct values whose U statistic is u, for every u (the exact
/// null distribution, by the recurrence c(n1, n2, u) = c(n1 - 1, n2, u - n2) + c(n1, n2 - 1, u)).
std::vector<double> exact_u_counts(int n1, int n2) {
  // table[a][b] is the distribution for sizes (a, b); built up in b for each a.
  std::vector<std::vector<std::vector<double>>> t(static_cast<std::size_t>(n1 + 1),
                                                  std::vector<std::vector<double>>(static_cast<std::size_t>(n2 + 1)));
  for (int a = 0; a <= n1; ++a)
    for (int b = 0; b <= n2; ++b) {
      auto& d = t[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
      d.assign(static_cast<std::size_t>(a * b + 1), 0.0);
      if (a == 0 || b == 0) { d[0] = 1.0; continue; }
      const auto& left = t[static_cast<std::size_t>(a - 1)][static_cast<std::size_t>(b)];
      const auto& down = t[static_cast<std::size_t>(a)][static_cast<std::size_t>(b - 1)];
      for (std::size_t u = 0; u < d.size(); ++u) {
        if (u >= static_cast<std::size_t>(b) && u - static_cast<std::size_t>(b) < left.size()) d[u] += left[u - static_cast<std::size_t>(b)];
        if (u < down.size()) d[u] += down[u];
      }
    }
  return t[static_cast<std::size_t>(n1)][static_cast<std::size_t>(n2)];
}

/// Two-sided p-value of the Mann-Whitney U test of x against y.
double u_test_p(const std::vector<double>& x, const std::vector<double>& y) {
  const int n1 = static_cast<int>(x.size()), n2 = static_cast<int>(y.size());
  std::vector<std::pair<double, int>> all;
  for (double v : x) all.push_back({v, 0});
  for (double v : y) all.push_back({v, 1});
  std::sort(all.begin(), all.end());
  // Mid-ranks; tie term sum (t^3 - t).
  double rank_sum_x = 0.0, ties = 0.0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    const double mid = 0.5 * static_cast<double>(i + j + 1);
    for (std::size_t k = i; k < j; ++k) rank_sum_x += all[k].second == 0 ? mid : 0.0;
    const double t = static_cast<double>(j - i);
    ties += t * t * t - t;
    i = j;
  }
  const double U = rank_sum_x - n1 * (n1 + 1) / 2.0;
  const double mean = n1 * n2 / 2.0;
  if (ties == 0.0 && n1 * n2 <= 2500) {
    const std::vector<double> counts = exact_u_counts(n1, n2);
    double total = 0.0, tail = 0.0;
    const double u_low = std::min(U, n1 * n2 - U);
    for (std::size_t u = 0; u < counts.size(); ++u) {
      total += counts[u];
      if (static_cast<double>(u) <= u_low) tail += counts[u];
    }
    return std::min(1.0, 2.0 * tail / total);
  }
  const double n = n1 + n2;
  const double var = n1 * n2 / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (var <= 0.0) return 1.0;
  const double z = (std::abs(U - mean) - 0.5) / std::sqrt(var);
  return std::erfc(std::max(z, 0.0) / std::sqrt(2.0));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Which benchmarks moved beyond the noise between two bench/run.sh outputs (Mann-Whitney U test)");
  std::string baseline_dir, current_dir, out_path;
  double alpha = 0.05;
  app.add_option("--baseline", baseline_dir, "Output folder of the earlier run")->required()->check(CLI::ExistingDirectory);
  app.add_option("--current", current_dir, "Output folder of this run")->required()->check(CLI::ExistingDirectory);
  app.add_option("--alpha", alpha, "Significance level of the two-sided test")->capture_default_str();
  app.add_option("--out", out_path, "Also write the Markdown table here");
  CLI11_PARSE(app, argc, argv);
  try {
    const Run old_run = read_run(baseline_dir), new_run = read_run(current_dir);
    std::string md = fmt::format(
        "## Comparison with {}\n\nMann-Whitney U test per benchmark over the repetitions of each run (cpu_time; real "
        "time for the matrix), two-sided, alpha = {}. A benchmark moved when p < alpha; \"within noise\" otherwise. "
        "Change = current median / baseline median - 1.\n\n"
        "| benchmark | baseline median | current median | change | repetitions | p | verdict |\n"
        "|---|---:|---:|---:|---:|---:|---|\n",
        baseline_dir, alpha);
    int moved = 0, compared = 0;
    for (const std::string& name : new_run.order) {
      const auto it = old_run.times.find(name);
      if (it == old_run.times.end()) continue;
      const std::vector<double>& a = it->second;
      const std::vector<double>& b = new_run.times.at(name);
      const double ma = median(a), mb = median(b), p = u_test_p(a, b);
      const double change = mb / ma - 1.0;
      std::string verdict = "within noise";
      if (a.size() < 2 || b.size() < 2) verdict = "too few repetitions";
      else if (p < alpha) verdict = change < 0.0 ? "faster" : "slower";
      moved += verdict == "faster" || verdict == "slower";
      ++compared;
      md += fmt::format("| {} | {:.4g} ns | {:.4g} ns | {:+.1f} % | {} vs {} | {:.4f} | {} |\n", name, ma, mb,
                        100.0 * change, a.size(), b.size(), p, verdict);
    }
    md += fmt::format("\n{} of {} benchmarks moved beyond the noise.\n", moved, compared);
    std::cout << md;
    if (!out_path.empty()) std::ofstream(out_path) << md;
  } catch (const std::exception& e) {
    std::cerr << "bench_compare: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
