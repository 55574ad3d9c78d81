#include "quadfault/reports/detail/plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/detail/gnuplot.hpp"
#include "quadfault/reports/detail/number_format.hpp"

namespace quadfault::reports {
namespace {

/// Columns of the data file, one index block per run. The measured column holds pos_W_m or vel_W_mps
/// (faults::MetricSpec::measured), the reference column ref_pos_W_m or the velocity step (faults::MetricSpec::reference).
constexpr int kColumnTime = 1, kColumnMeasured = 2, kColumnReference = 3, kColumnEstimate = 4, kColumnTrue = 5;

std::string data_file(const ScenarioReportInput& s) {
  const auto axis = static_cast<Eigen::Index>(s.spec.axis);
  const bool velocity = s.spec.quantity() == faults::MeasuredQuantity::velocity;
  std::string out = fmt::format("# quadfault plot data, scenario {}, axis {}\n", s.id, faults::axis_name(s.spec.axis));
  out += fmt::format("# one block per controller: t_s {} dist_est_mps2 dist_true_mps2 (non-finite samples left out)\n",
                     velocity ? "vel_mps ref_vel_mps" : "pos_m ref_pos_m");
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    if (i > 0) out += "\n\n";
    out += fmt::format("# controller {}\n", s.runs[i].controller);
    for (const plant::TraceSample& t : s.runs[i].flight.trace) {
      const double values[] = {t.t_s, s.spec.measured(t), s.spec.reference(t), t.dist_est_W_mps2[axis], t.dist_true_W_mps2[axis]};
      if (!std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); })) continue;
      out += fmt::format("{} {} {} {} {}\n", format_fixed(values[0], 4), format_fixed(values[1], 6), format_fixed(values[2], 6),
                         format_fixed(values[3], 6), format_fixed(values[4], 6));
    }
  }
  return out;
}

bool has_estimate(const ControllerRun& run, int axis) {
  return std::any_of(run.flight.trace.begin(), run.flight.trace.end(),
                     [axis](const plant::TraceSample& t) { return t.dist_est_W_mps2[static_cast<Eigen::Index>(axis)] != 0.0; });
}

/// Half-height of the zoom panel (the spec's unit): five band widths, or more so that every completed
/// run's final window fits. An aborted run has no final window of the study's (its "last second" is
/// the fall before a crash), so it does not size the zoom.
double zoom_half_height(const ScenarioReportInput& s) {
  double half = 5.0 * s.spec.band();
  for (const ControllerRun& run : s.runs) {
    if (run.flight.trace.empty() || run.flight.outcome != plant::FlightOutcome::completed) continue;
    const double window_start_s = s.spec.window_start(run.flight.trace.back().t_s);
    const double window_end_s = s.spec.window_end(run.flight.trace.back().t_s);
    for (const plant::TraceSample& t : run.flight.trace) {
      const double error = std::abs(s.spec.measured(t) - s.spec.target);
      if (t.t_s >= window_start_s && t.t_s <= window_end_s && std::isfinite(error)) half = std::max(half, 1.2 * error);
    }
  }
  return half;
}

std::string fault_marker(const faults::MetricSpec& spec) {
  if (!spec.fault_onset_s) return "unset arrow 1\nunset label 1\n";
  const std::string at = format_fixed(*spec.fault_onset_s, 4);
  return fmt::format(
      "set arrow 1 from {0}, graph 0 to {0}, graph 1 nohead dashtype 2 linewidth 1.5 linecolor rgb 'gray30' front\n"
      "set label 1 'fault onset' at {0}, graph 0.96 offset 0.5, 0 textcolor rgb 'gray30' front\n",
      at);
}

/// The plot commands of the response figure (two panels), without terminal and output.
std::string response_body(const ScenarioReportInput& s, const std::string& data) {
  const faults::MetricSpec& spec = s.spec;
  const std::string upper = format_fixed(spec.target + spec.band(), 6);
  const std::string lower = format_fixed(spec.target - spec.band(), 6);
  std::string curves = fmt::format(
      "{} index 0 using {}:{} with lines dashtype 2 linewidth 1.5 linecolor rgb 'black' title 'reference', \\\n"
      "  {} with lines dashtype 3 linewidth 1.5 linecolor rgb 'gray40' title {}, \\\n"
      "  {} with lines dashtype 3 linewidth 1.5 linecolor rgb 'gray40' notitle",
      gnuplot_string(data), kColumnTime, kColumnReference, upper, gnuplot_string(fmt::format("{} % band", format_fixed(spec.band_pct, 1))), lower);
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    curves += fmt::format(", \\\n  {} index {} using {}:{} with lines linewidth 2 linecolor {} title {}", gnuplot_string(data), i,
                          kColumnTime, kColumnMeasured, i + 1, gnuplot_string(s.runs[i].controller));
  }
  const std::string ylabel = spec.quantity() == faults::MeasuredQuantity::velocity ? fmt::format("v{} (m/s)", faults::axis_name(spec.axis))
                                                                          : fmt::format("{} (m)", faults::axis_name(spec.axis));
  const double zoom = zoom_half_height(s);
  return fmt::format(
      "set multiplot layout 2, 1 title {title}\n"
      "set grid\nset key outside right top\nset xlabel 't (s)'\nset ylabel '{ylabel}'\n{fault}"
      "set autoscale y\nset title 'response'\nplot {curves}\n"
      "set yrange [{lo}:{hi}]\nset title 'zoom on the band'\nplot {curves}\n"
      "unset multiplot\n",
      fmt::arg("title", gnuplot_string(s.title)), fmt::arg("ylabel", ylabel), fmt::arg("fault", fault_marker(spec)),
      fmt::arg("curves", curves), fmt::arg("lo", format_fixed(spec.target - zoom, 6)),
      fmt::arg("hi", format_fixed(spec.target + zoom, 6)));
}

std::string observer_body(const ScenarioReportInput& s, const std::string& data, const std::vector<std::size_t>& runs) {
  std::string curves;
  for (const std::size_t i : runs) {
    if (!curves.empty()) curves += ", \\\n  ";
    const std::string& name = s.runs[i].controller;
    curves += fmt::format(
        "{0} index {1} using {2}:{3} with lines linewidth 2 linecolor {4} title {5}, \\\n"
        "  {0} index {1} using {2}:{6} with lines dashtype 2 linewidth 1.5 linecolor {4} title {7}",
        gnuplot_string(data), i, kColumnTime, kColumnEstimate, i + 1, gnuplot_string(name + ": estimate w~"), kColumnTrue,
        gnuplot_string(name + ": true w"));
  }
  return fmt::format(
      "set title {}\nset grid\nset key outside right top\nset xlabel 't (s)'\nset ylabel 'disturbance on {} (m/s^2)'\n{}plot {}\n",
      gnuplot_string(s.title + ": observer estimate vs true disturbance"), faults::axis_name(s.spec.axis), fault_marker(s.spec), curves);
}

}  // namespace

ScenarioPlots write_scenario_plots(const ScenarioReportInput& scenario, const std::filesystem::path& plot_dir,
                                   const std::string& gnuplot_executable) {
  ScenarioPlots out;
  const std::string data = scenario.id + ".dat";
  write_file_atomically(plot_dir / data, data_file(scenario));
  const auto drawn = [&](std::optional<std::string> failure) {
    if (!failure) return;
    out.notes.push_back(*failure);
    out.gnuplot_failed = true;
  };
  drawn(draw_svg_png(plot_dir, scenario.id + "_response", response_body(scenario, data), gnuplot_executable, out.images));
  std::vector<std::size_t> observed;
  for (std::size_t i = 0; i < scenario.runs.size(); ++i) {
    if (has_estimate(scenario.runs[i], scenario.spec.axis)) observed.push_back(i);
  }
  if (observed.empty()) {
    out.notes.emplace_back("no observer plot: no controller in this scenario has a non-zero disturbance estimate");
    return out;
  }
  drawn(draw_svg_png(plot_dir, scenario.id + "_observer", observer_body(scenario, data, observed), gnuplot_executable, out.images));
  return out;
}

}  // namespace quadfault::reports
