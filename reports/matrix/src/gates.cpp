#include "quadfault/matrix/gates.hpp"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/tracking_metrics.hpp"

namespace quadfault::matrix {

namespace {

bool contains(const std::vector<std::string>& list, const std::string& x) {
  return list.empty() || std::find(list.begin(), list.end(), x) != list.end();
}

bool in_scope(const GateScope& scope, const CellResult& r) {
  return contains(scope.controllers, r.controller) && contains(scope.scenarios, r.scenario) &&
         (!scope.paper_only || r.has_paper) && (!scope.nominal_only || !r.parameter);
}

std::string scope_text(const GateScope& s) {
  std::string text = s.paper_only ? "paper scenarios" : "scenarios";
  if (!s.scenarios.empty()) text += fmt::format(" {}", fmt::join(s.scenarios, ", "));
  if (s.nominal_only) text += " (nominal points)";
  return text;
}

const reports::Metric& metric_of(const CellResult& r, const std::string& key) {
  static const reports::Metric kNotTracked;  // not_applicable: the cell carries no tracking metrics
  constexpr std::string_view prefix = "tracking.";
  if (key.rfind(prefix, 0) == 0) {
    const reports::TrackingColumn* column = reports::tracking_column(std::string_view(key).substr(prefix.size()));
    return r.tracking && column ? (*r.tracking).*column->member : kNotTracked;
  }
  return r.metrics.*reports::metric_column(key).member;
}

std::string missing_text(const reports::Metric& m) { return std::string(reports::to_string(m.status())); }

GateResult threshold(const Gate& g, const std::vector<CellResult>& results) {
  GateResult out;
  out.description = fmt::format("{} {}{}{} for {} on every cell of the {}", g.metric,
                                g.min ? fmt::format(">= {} ", *g.min) : "", g.min && g.max ? "and " : "",
                                g.max ? fmt::format("<= {}", *g.max) : "",
                                g.scope.controllers.empty() ? "every controller" : fmt::format("{}", fmt::join(g.scope.controllers, ", ")),
                                scope_text(g.scope));
  for (const CellResult& r : results) {
    if (!in_scope(g.scope, r)) continue;
    ++out.checked;
    const reports::Metric& m = metric_of(r, g.metric);
    if (!m.ok()) out.failures.push_back(fmt::format("{}: {} is {}", r.id, g.metric, missing_text(m)));
    else if ((g.max && *m.value() > *g.max) || (g.min && *m.value() < *g.min))
      out.failures.push_back(fmt::format("{}: {} = {:.4f}", r.id, g.metric, *m.value()));
  }
  return out;
}

GateResult compare(const Gate& g, const std::vector<CellResult>& results) {
  GateResult out;
  out.description = fmt::format("{} of {} <= {} of {} in every variant of the {}", g.metric, g.better,
                                g.metric, g.worse, scope_text(g.scope));
  std::map<std::string, std::pair<const CellResult*, const CellResult*>> variants;
  for (const CellResult& r : results) {
    if (!in_scope(GateScope{{}, g.scope.scenarios, g.scope.paper_only, g.scope.nominal_only}, r)) continue;
    if (r.controller == g.better) variants[r.variant_id].first = &r;
    if (r.controller == g.worse) variants[r.variant_id].second = &r;
  }
  for (const auto& [variant, pair] : variants) {
    if (!pair.first || !pair.second) continue;
    ++out.checked;
    const reports::Metric& b = metric_of(*pair.first, g.metric);
    const reports::Metric& w = metric_of(*pair.second, g.metric);
    if (!b.ok()) out.failures.push_back(fmt::format("{}: {} {} is {}", variant, g.better, g.metric, missing_text(b)));
    else if (w.ok() && *b.value() > *w.value())
      out.failures.push_back(fmt::format("{}: {} {:.4f} > {} {:.4f}", variant, g.better, *b.value(), g.worse, *w.value()));
  }
  return out;
}

GateResult no_divergence(const Gate& g, const std::vector<CellResult>& results) {
  GateResult out;
  out.description = fmt::format("every cell of the {} completes its flight", scope_text(g.scope));
  for (const CellResult& r : results) {
    if (!in_scope(g.scope, r)) continue;
    ++out.checked;
    if (r.outcome != "completed") out.failures.push_back(fmt::format("{}: {} ({})", r.id, r.outcome, r.message));
  }
  return out;
}

GateResult no_crash(const Gate& g, const std::vector<CellResult>& results) {
  GateResult out;
  out.description = fmt::format("no cell of the {} crashes into the ground", scope_text(g.scope));
  for (const CellResult& r : results) {
    if (!in_scope(g.scope, r)) continue;
    ++out.checked;
    if (r.outcome == plant::to_string(plant::FlightOutcome::crashed))
      out.failures.push_back(fmt::format("{}: crashed ({})", r.id, r.message));
  }
  return out;
}

}  // namespace

std::vector<GateResult> evaluate_gates(const MatrixSpec& spec, const std::vector<CellResult>& results) {
  std::vector<GateResult> out;
  for (const Gate& g : spec.gates) {
    GateResult r = g.kind == GateKind::threshold       ? threshold(g, results)
                   : g.kind == GateKind::compare       ? compare(g, results)
                   : g.kind == GateKind::no_divergence ? no_divergence(g, results)
                                                       : no_crash(g, results);
    r.name = g.name;
    // A gate that looked at nothing proves nothing: it fails rather than passing vacuously.
    if (r.checked == 0) r.failures.push_back("no cell in scope");
    r.holds = r.failures.empty();
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace quadfault::matrix
