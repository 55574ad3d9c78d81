#include "quadfault/matrix/detail/tracking_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "quadfault/faults/fields.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/runner.hpp"
#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/detail/gnuplot.hpp"
#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/detail/number_format.hpp"
#include "quadfault/reports/detail/parallel_for.hpp"
#include "quadfault/reports/table.hpp"

namespace quadfault::matrix {

namespace fs = std::filesystem;

namespace {

// The fixed names under OUT (the path plots are named by their study points).
constexpr std::string_view kTrackingDir = "tracking", kCellsCsv = "cells.csv", kCellsMd = "cells.md",
                           kSeedsCsv = "seeds.csv", kSeedsMd = "seeds.md";

/// The study point of a cell: its variant id without the seed.
std::string point_of(const CellResult& r) {
  std::string point = r.scenario;
  if (r.parameter) point += "~" + *r.parameter + "=" + faults::number_text(r.value);
  return point;
}

reports::Table cells_table(const std::vector<CellResult>& results, bool markdown) {
  reports::Table t;
  t.header = {"cell", "scenario", "controller", "seed", "outcome", "failed", "failure"};
  for (const auto& c : reports::kTrackingColumns) {
    t.header.emplace_back(markdown ? c.definition->title : c.key);
    if (!markdown) t.header.push_back(std::string(c.key) + "_status");
  }
  for (const CellResult& r : results) {
    if (!r.tracking) continue;
    std::vector<std::string> row{r.id, r.scenario, r.controller, std::to_string(r.seed), r.outcome,
                                 r.tracking->failed ? "yes" : "no", r.tracking->failure};
    for (const auto& c : reports::kTrackingColumns) {
      const reports::Metric& m = (*r.tracking).*c.member;
      if (markdown) {
        row.push_back(reports::markdown_cell(m, c.definition->decimals));
      } else {
        row.push_back(reports::csv_value(m));
        row.emplace_back(reports::to_string(m.status()));
      }
    }
    t.add_row(std::move(row));
  }
  return t;
}

struct Group {
  std::string point, controller;
  std::vector<const CellResult*> cells;
};

std::vector<Group> groups_of(const MatrixSpec& spec, const std::vector<CellResult>& results) {
  std::vector<Group> groups;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  for (const CellResult& r : results) {
    if (!r.tracking) continue;
    const auto key = std::make_pair(point_of(r), r.controller);
    const auto [it, fresh] = index.try_emplace(key, groups.size());
    if (fresh) groups.push_back({key.first, key.second, {}});
    groups[it->second].cells.push_back(&r);
  }
  (void)spec;
  return groups;
}

std::vector<double> values_of(const Group& g, reports::Metric reports::TrackingMetrics::*member) {
  std::vector<double> v;
  for (const CellResult* r : g.cells)
    if (((*r->tracking).*member).ok()) v.push_back(*((*r->tracking).*member).value());
  return v;
}

reports::Table seeds_table(const MatrixSpec& spec, const std::vector<CellResult>& results, bool markdown) {
  const std::pair<std::string_view, reports::Metric reports::TrackingMetrics::*> metrics[] = {
      {"rmse_3d_m", &reports::TrackingMetrics::rmse_3d_m},
      {"fault_delta_rmse_3d_m", &reports::TrackingMetrics::fault_delta_rmse_3d_m}};
  reports::Table t;
  t.header = {"point", "controller", "seeds", "failure_rate"};
  for (const auto& [key, member] : metrics)
    for (const char* stat : {"mean", "std", "worst", "cvar_0.5"}) t.header.push_back(fmt::format("{}_{}", key, stat));
  for (const Group& g : groups_of(spec, results)) {
    const auto failed = std::count_if(g.cells.begin(), g.cells.end(), [](const CellResult* r) { return r->tracking->failed; });
    const double rate = static_cast<double>(failed) / static_cast<double>(g.cells.size());
    std::vector<std::string> row{g.point, g.controller, std::to_string(g.cells.size()),
                                 markdown ? reports::format_fixed(rate, 2) : reports::format_fixed(rate, reports::kMachineDecimals)};
    for (const auto& [key, member] : metrics) {
      const SeedAggregate a = aggregate_seeds(values_of(g, member));
      for (const double x : {a.mean, a.std_dev, a.worst, a.cvar_50})
        row.push_back(a.count == 0 ? (markdown ? "n/a" : "")
                                   : reports::format_fixed(x, markdown ? 4 : reports::kMachineDecimals));
    }
    t.add_row(std::move(row));
  }
  return t;
}

std::optional<double> onset_of(const MatrixSpec& spec, const std::string& scenario) {
  for (const auto& s : spec.scenarios) {
    if (s.name != scenario) continue;
    std::optional<double> onset;
    for (const auto& fault : s.faults) {
      const double t = std::visit([](const auto& f) { return f.schedule.onset_s; }, fault);
      onset = onset ? std::min(*onset, t) : t;
    }
    return onset;
  }
  return std::nullopt;
}

/// One study point's figure (its first seed's cells, one per controller) in OUT/tracking: horizontal
/// path, altitude, |d| against time. Returns its index line.
std::string path_plot(const MatrixSpec& spec, const std::string& variant, const std::vector<const CellResult*>& runs,
                      const fs::path& out_dir) {
  const fs::path dir = out_dir / kTrackingDir;
  const std::string stem = file_safe(variant);
  std::string data, xy, z, err;
  int block = 0;
  for (const CellResult* r : runs) {
    const plant::FlightResult flight = read_cell_trace(out_dir, *r);
    data += fmt::format("# {}\n", r->controller);
    for (const auto& s : flight.trace)
      data += fmt::format("{} {} {} {} {} {} {} {}\n", s.t_s, s.pos_W_m.x(), s.pos_W_m.y(), s.pos_W_m.z(), s.ref_pos_W_m.x(),
                          s.ref_pos_W_m.y(), (s.pos_W_m - s.ref_pos_W_m).norm(), s.ref_pos_W_m.z());
    data += "\n\n";
    const std::string title = reports::gnuplot_string(r->controller);
    const std::string source = reports::gnuplot_string(stem + ".dat");
    if (block == 0) {
      xy += fmt::format("{} index 0 using 5:6 with lines linewidth 3 linecolor rgb 'gray' title 'reference', \\\n  ", source);
      z += fmt::format("{} index 0 using 1:8 with lines linewidth 3 linecolor rgb 'gray' title 'reference', \\\n  ", source);
    }
    // One colour per controller in every panel (the reference is gray).
    static constexpr const char* kColours[] = {"#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9"};
    const std::string style = fmt::format("with lines linewidth 1.5 linecolor rgb '{}' title {}", kColours[block % 6], title);
    xy += fmt::format("{}{} index {} using 2:3 {}", block ? ", \\\n  " : "", source, block, style);
    z += fmt::format("{}{} index {} using 1:4 {}", block ? ", \\\n  " : "", source, block, style);
    err += fmt::format("{}{} index {} using 1:7 {}", block ? ", \\\n  " : "", source, block, style);
    ++block;
  }
  const std::optional<double> onset = onset_of(spec, runs.front()->scenario);
  const std::string onset_line =
      onset ? fmt::format("set arrow from {0}, graph 0 to {0}, graph 1 nohead dashtype 2 linecolor rgb 'red'\n", *onset) : "";
  const std::string body = fmt::format(
      "unset arrow\nset multiplot layout 2,2 title {}\nset grid\nset key bottom right\n"
      "set title 'horizontal path'\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\nplot {}\n"
      "set size noratio\nset title 'altitude'\nset xlabel 't (s)'\nset ylabel 'z (m)'\n{}plot {}\n"
      "set title 'tracking error |p - p_r| (fault onset dashed)'\nset ylabel 'error (m)'\nplot {}\nunset multiplot\n",
      reports::gnuplot_string(variant), xy, onset_line, z, err);
  reports::write_file_atomically(dir / (stem + ".dat"), data);
  std::vector<std::string> images;
  const auto failure = reports::draw_svg_png(dir, stem, body, "gnuplot", images);
  return failure ? fmt::format("- {}: no plot ({})\n", variant, *failure)
                 : fmt::format("- [{}: path, altitude, error](tracking/{}.svg)\n", variant, stem);
}

/// One figure per study point (path_plot), drawn on the worker pool (each figure's files are its own).
std::string path_plots(const MatrixSpec& spec, const std::vector<CellResult>& results, const fs::path& out_dir,
                       int threads) {
  if (!spec.store_traces) return "- Path plots: none (the matrix sets store_traces: false)\n";
  if (const auto why = reports::gnuplot_unavailable_reason("gnuplot", out_dir)) return "- Path plots: none (" + *why + ")\n";
  std::map<std::string, std::vector<const CellResult*>> by_variant;
  std::vector<std::string> order;
  std::map<std::string, std::uint64_t> first_seed;
  for (const CellResult& r : results) {
    if (!r.tracking || r.metrics.outcome == plant::FlightOutcome::error) continue;
    const auto [it, fresh] = first_seed.try_emplace(point_of(r), r.seed);
    if (r.seed != it->second) continue;
    if (!by_variant.count(r.variant_id)) order.push_back(r.variant_id);
    by_variant[r.variant_id].push_back(&r);
  }
  std::vector<std::string> index_lines(order.size());
  reports::parallel_for(order.size(), threads, [&](std::size_t i) {
    index_lines[i] = path_plot(spec, order[i], by_variant.at(order[i]), out_dir);
  });
  std::string index;
  for (const std::string& line : index_lines) index += line;
  return index;
}

}  // namespace

SeedAggregate aggregate_seeds(std::vector<double> values) {
  SeedAggregate a;
  a.count = static_cast<int>(values.size());
  if (values.empty()) return a;
  const double n = static_cast<double>(values.size());
  a.mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double squares = 0.0;
  for (const double v : values) squares += (v - a.mean) * (v - a.mean);
  a.std_dev = std::sqrt(squares / n);
  std::sort(values.begin(), values.end(), std::greater<>());
  a.worst = values.front();
  const std::size_t tail = (values.size() + 1) / 2;
  a.cvar_50 = std::accumulate(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(tail), 0.0) /
              static_cast<double>(tail);
  return a;
}

std::string write_tracking_outputs(const MatrixSpec& spec, const std::vector<CellResult>& results, const fs::path& out_dir,
                                   int threads) {
  if (std::none_of(results.begin(), results.end(), [](const CellResult& r) { return r.tracking.has_value(); })) return "";
  const fs::path dir = out_dir / kTrackingDir;
  reports::write_file_atomically(dir / kCellsCsv, reports::to_csv(cells_table(results, false)));
  reports::write_file_atomically(dir / kCellsMd, "# " + spec.name + ": tracking metrics of every cell\n\n" +
                                                       reports::to_markdown(cells_table(results, true)));
  reports::write_file_atomically(dir / kSeedsCsv, reports::to_csv(seeds_table(spec, results, false)));
  reports::write_file_atomically(
      dir / kSeedsMd, "# " + spec.name + ": across seeds\n\nRMSE 3D and fault-induced RMSE (m) of completed flights: "
                        "mean, population standard deviation, worst, CVaR 0.5 (mean of the worst half, rounded up); "
                        "failure rate: share of the seeds whose flight did not complete (diverged, crashed, controller "
                        "failed) or left the safety tube.\n\n" +
                            reports::to_markdown(seeds_table(spec, results, true)));
  return "- [Tracking metrics of every cell](tracking/cells.md) ([CSV](tracking/cells.csv))\n"
         "- [Tracking across seeds](tracking/seeds.md) ([CSV](tracking/seeds.csv))\n" +
         path_plots(spec, results, out_dir, threads);
}

std::optional<std::string> why_tracking_unwritable(const fs::path& out_dir) {
  return reports::why_any_unwritable(out_dir / kTrackingDir, {kCellsCsv, kCellsMd, kSeedsCsv, kSeedsMd});
}

}  // namespace quadfault::matrix
