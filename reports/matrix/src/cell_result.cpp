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
                                                    plant::FlightOutcome::controller_failed, plant::FlightOutcome::crashed,
                                                    plant::FlightOutcome::error};

std::optional<plant::FlightOutcome> named_flight_outcome(const std::string& outcome) noexcept {
  for (plant::FlightOutcome o : kFlightOutcomes)
    if (plant::to_string(o) == outcome) return o;
  return std::nullopt;
}

/// Every outcome run_cell writes; throws naming the field otherwise.
void require_runner_outcome(const std::string& outcome) {
  if (named_flight_outcome(outcome)) return;
  std::vector<std::string_view> known;
  for (plant::FlightOutcome o : kFlightOutcomes) known.push_back(plant::to_string(o));
  throw std::runtime_error(fmt::format("key 'outcome': value '{}': not an outcome the runner writes ({})",
                                       core::shown(outcome), fmt::join(known, ", ")));
}

/// j[key] as a T, once `valid` has accepted the JSON value (before any conversion: a float beyond
/// int's range must not be cast); else an error naming the key, its value and what it must be.
template <class T, class Valid>
T field(const nlohmann::json& j, std::string_view key, std::string_view must_be, Valid valid) {
  const auto it = j.find(key);
  if (it == j.end()) throw std::runtime_error(fmt::format("key '{}' is missing", key));
  if (!valid(*it))
    throw std::runtime_error(fmt::format("key '{}': value '{}': must be {}", key, core::shown(it->dump()), must_be));
  return it->get<T>();
}
std::string text_field(const nlohmann::json& j, std::string_view key) {
  return field<std::string>(j, key, "a string", [](const nlohmann::json& v) { return v.is_string(); });
}
bool flag_field(const nlohmann::json& j, std::string_view key) {
  return field<bool>(j, key, "true or false", [](const nlohmann::json& v) { return v.is_boolean(); });
}
double finite_field(const nlohmann::json& j, std::string_view key) {
  return field<double>(j, key, "a finite number",
                       [](const nlohmann::json& v) { return v.is_number() && std::isfinite(v.get<double>()); });
}

reports::Metric metric_from(const nlohmann::json& j) {
  const auto status = status_from(text_field(j, "status"));
  if (status == reports::MetricStatus::ok) return reports::Metric::of(finite_field(j, "value"));
  return reports::Metric::missing(status);
}

}  // namespace

plant::FlightOutcome flight_outcome(const std::string& outcome) noexcept {
  return named_flight_outcome(outcome).value_or(plant::FlightOutcome::error);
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
    r.id = text_field(j, "id");
    r.variant_id = text_field(j, "variant_id");
    r.scenario = text_field(j, "scenario");
    r.controller = text_field(j, "controller");
    if (!j.at("parameter").is_null()) r.parameter = text_field(j, "parameter");
    r.value = finite_field(j, "value");
    r.seed = field<std::uint64_t>(j, "seed", "a whole number in [0, 2^64)",
                                  [](const nlohmann::json& v) { return v.is_number_unsigned(); });
    r.has_paper = flag_field(j, "has_paper");
    r.outcome = text_field(j, "outcome");
    require_runner_outcome(r.outcome);
    r.message = text_field(j, "message");
    r.metrics.outcome = flight_outcome(r.outcome);
    r.metrics.message = r.message;
    r.metrics.end_time_s = field<double>(j, "end_time_s", "a finite time >= 0", [](const nlohmann::json& v) {
      return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() >= 0.0;
    });
    // A flight's trace holds at most FlightModel::kMaxTraceSamples samples.
    r.metrics.sample_count =
        field<int>(j, "sample_count", fmt::format("a whole number in [0, {}]", plant::FlightModel::kMaxTraceSamples),
                   [](const nlohmann::json& v) {
                     return v.is_number_integer() && v.get<std::int64_t>() >= 0 &&
                            v.get<std::int64_t>() <= plant::FlightModel::kMaxTraceSamples;
                   });
    for (const auto& column : reports::kMetricColumns)
      r.metrics.*column.member = metric_from(j.at("metrics").at(std::string(column.key)));
    if (j.contains("tracking")) {
      const nlohmann::json& t = j.at("tracking");
      reports::TrackingMetrics tracking;
      for (const auto& column : reports::kTrackingColumns)
        tracking.*column.member = metric_from(t.at(std::string(column.key)));
      tracking.failed = flag_field(t, "failed");
      tracking.failure = text_field(t, "failure");
      r.tracking = std::move(tracking);
    }
    r.digest = text_field(j, "digest");
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("malformed cell file: ") + e.what());
  }
}

}  // namespace quadfault::matrix
