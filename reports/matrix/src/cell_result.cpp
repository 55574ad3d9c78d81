#include "quadfault/matrix/cell_result.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "quadfault/core/detail/shown_text.hpp"

#include "quadfault/reports/metric_columns.hpp"

namespace quadfault::matrix {

namespace {

using Json = nlohmann::ordered_json;

/// A metric as the cell file holds it. JSON has no infinity or NaN (nlohmann writes null, which
/// the reader refuses): an ok metric that is not finite is a bug of the metrics or of the checks on
/// their inputs (a step of at least 1 mm, a reference within reach), and is said so, not written.
Json metric_exact(std::string_view key, const reports::Metric& m) {
  if (m.ok() && !std::isfinite(*m.value()))
    throw std::logic_error(fmt::format("metric '{}' is {} with status ok; a measured metric must be finite", key,
                                       *m.value()));
  Json j;
  j["status"] = std::string(reports::to_string(m.status()));
  j["value"] = m.value() ? Json(*m.value()) : Json(nullptr);
  return j;
}

reports::MetricStatus status_from(const std::string& text) {
  using S = reports::MetricStatus;
  for (S s : {S::ok, S::never_settled, S::never_reached, S::flight_aborted, S::not_applicable})
    if (reports::to_string(s) == text) return s;
  throw std::runtime_error("metric status '" + text + "' is unknown");
}

constexpr plant::FlightOutcome kFlightOutcomes[] = {plant::FlightOutcome::completed, plant::FlightOutcome::diverged,
                                                    plant::FlightOutcome::controller_failed, plant::FlightOutcome::crashed};

std::optional<plant::FlightOutcome> named_flight_outcome(const std::string& outcome) noexcept {
  for (plant::FlightOutcome o : kFlightOutcomes)
    if (plant::to_string(o) == outcome) return o;
  return std::nullopt;
}

/// Every outcome run_cell writes: a flight's, or kErrorOutcome; throws naming the field otherwise.
void require_runner_outcome(const std::string& outcome) {
  if (named_flight_outcome(outcome) || outcome == kErrorOutcome) return;
  std::vector<std::string_view> known;
  for (plant::FlightOutcome o : kFlightOutcomes) known.push_back(plant::to_string(o));
  known.push_back(kErrorOutcome);
  throw std::runtime_error(fmt::format("key 'outcome': value '{}': not an outcome the runner writes ({})",
                                       core::shown(outcome), fmt::join(known, ", ")));
}

reports::Metric metric_from(const nlohmann::json& j) {
  const auto status = status_from(j.at("status").get<std::string>());
  if (status == reports::MetricStatus::ok) return reports::Metric::of(j.at("value").get<double>());
  return reports::Metric::missing(status);
}

}  // namespace

plant::FlightOutcome flight_outcome(const std::string& outcome) noexcept {
  return named_flight_outcome(outcome).value_or(plant::FlightOutcome::controller_failed);
}

CellResult identity_of(const Cell& cell, const std::string& digest) {
  CellResult r;
  r.id = cell.id;
  r.variant_id = cell.variant_id;
  r.scenario = cell.scenario;
  r.controller = cell.controller;
  r.parameter = cell.parameter;
  r.value = cell.value;
  r.seed = cell.seed;
  r.has_paper = cell.has_paper;
  r.digest = digest;
  return r;
}

nlohmann::ordered_json to_json(const CellResult& r) {
  Json j;
  j["id"] = r.id;
  j["variant_id"] = r.variant_id;
  j["scenario"] = r.scenario;
  j["controller"] = r.controller;
  j["parameter"] = r.parameter ? Json(*r.parameter) : Json(nullptr);
  j["value"] = r.value;
  j["seed"] = r.seed;
  j["has_paper"] = r.has_paper;
  j["outcome"] = r.outcome;
  j["message"] = r.message;
  j["end_time_s"] = r.metrics.end_time_s;
  j["sample_count"] = r.metrics.sample_count;
  Json metrics = Json::object();
  for (const auto& column : reports::kMetricColumns)
    metrics[std::string(column.key)] = metric_exact(column.key, r.metrics.*column.member);
  j["metrics"] = std::move(metrics);
  if (r.tracking) {
    Json tracking = Json::object();
    for (const auto& column : reports::kTrackingColumns)
      tracking[std::string(column.key)] = metric_exact(column.key, (*r.tracking).*column.member);
    tracking["failed"] = r.tracking->failed;
    tracking["failure"] = r.tracking->failure;
    j["tracking"] = std::move(tracking);
  }
  j["digest"] = r.digest;
  return j;
}

CellResult cell_result_from_json(const nlohmann::json& j) {
  try {
    CellResult r;
    r.id = j.at("id").get<std::string>();
    r.variant_id = j.at("variant_id").get<std::string>();
    r.scenario = j.at("scenario").get<std::string>();
    r.controller = j.at("controller").get<std::string>();
    if (!j.at("parameter").is_null()) r.parameter = j.at("parameter").get<std::string>();
    r.value = j.at("value").get<double>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.has_paper = j.at("has_paper").get<bool>();
    r.outcome = j.at("outcome").get<std::string>();
    require_runner_outcome(r.outcome);
    r.message = j.at("message").get<std::string>();
    r.metrics.outcome = flight_outcome(r.outcome);
    r.metrics.message = r.message;
    r.metrics.end_time_s = j.at("end_time_s").get<double>();
    r.metrics.sample_count = j.at("sample_count").get<int>();
    for (const auto& column : reports::kMetricColumns)
      r.metrics.*column.member = metric_from(j.at("metrics").at(std::string(column.key)));
    if (j.contains("tracking")) {
      const nlohmann::json& t = j.at("tracking");
      reports::TrackingMetrics tracking;
      for (const auto& column : reports::kTrackingColumns)
        tracking.*column.member = metric_from(t.at(std::string(column.key)));
      tracking.failed = t.at("failed").get<bool>();
      tracking.failure = t.at("failure").get<std::string>();
      r.tracking = std::move(tracking);
    }
    r.digest = j.at("digest").get<std::string>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed cell file: ") + e.what());
  }
}

}  // namespace quadfault::matrix
