#include "quadfault/matrix/runner.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

#include "quadfault/core/detail/shown_text.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/matrix/cell_runner.hpp"
#include "quadfault/matrix/output_lock.hpp"
#include "quadfault/matrix/progress.hpp"
#include "quadfault/plant/trace_csv.hpp"
#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/detail/parallel_for.hpp"

namespace quadfault::matrix {

namespace fs = std::filesystem;

namespace {
/// A decimal count of digits only, whole: std::from_chars takes no sign, space or trailing text here.
bool whole_count(std::string_view digits, int& out) {
  if (digits.empty() || digits.front() == '-') return false;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), out);
  return ec == std::errc() && end == digits.data() + digits.size();
}
}  // namespace

Shard parse_shard(const std::string& text, std::string_view source) {
  const auto slash = text.find('/');
  Shard shard;
  if (slash == std::string::npos || !whole_count(std::string_view(text).substr(0, slash), shard.index) ||
      !whole_count(std::string_view(text).substr(slash + 1), shard.count))
    throw std::invalid_argument(fmt::format("{} '{}': expected K/N, e.g. 2/4", source, core::shown(text)));
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    throw std::invalid_argument(fmt::format("{} '{}': need 1 <= K <= N", source, core::shown(text)));
  // More shards than a matrix may have cells leaves shards that no merge can ever complete.
  if (static_cast<std::size_t>(shard.count) > kMaxCells)
    throw std::invalid_argument(fmt::format("{} '{}': need N <= {}, the most cells a matrix may have", source,
                                            core::shown(text), kMaxCells));
  return shard;
}

fs::path cells_dir(const fs::path& out_dir) { return out_dir / "cells"; }
void create_cells_dir(const fs::path& out_dir) {
  std::error_code ec;
  fs::create_directories(cells_dir(out_dir), ec);
  if (ec) throw OutputUnusable(fmt::format("cannot create the cells folder '{}': {}", cells_dir(out_dir).string(), ec.message()));
  // It may exist already, owned by another user: a cell file must be creatable in it.
  if (const auto reason = reports::why_unwritable(cells_dir(out_dir) / "cell.json"))
    throw OutputUnusable(fmt::format("the cells folder '{}': {}", cells_dir(out_dir).string(), *reason));
}
fs::path cell_json_path(const fs::path& out_dir, const std::string& id) { return cells_dir(out_dir) / (id + ".json"); }
fs::path cell_trace_path(const fs::path& out_dir, const std::string& id) {
  return cells_dir(out_dir) / (id + ".trace.csv");
}
std::string shard_manifest_name(const Shard& shard) {
  return "shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".json";
}

std::vector<const Cell*> select_shard(const std::vector<Cell>& cells, const std::optional<Shard>& shard) {
  std::vector<const Cell*> out;
  for (const Cell& c : cells)
    if (!shard || static_cast<int>(c.index % static_cast<std::size_t>(shard->count)) == shard->index - 1)
      out.push_back(&c);
  return out;
}

namespace {

/// How to get past a corrupt cell: its files go, the next run flies it again.
std::string fly_again_hint(const fs::path& out_dir, const std::string& id) {
  return fmt::format(" (remove {} and {}, or run with --no-resume, to fly the cell again)",
                     cell_json_path(out_dir, id).string(), cell_trace_path(out_dir, id).string());
}

/// Whether file is there; throws CorruptCellFile when it is something the runner does not write (a
/// directory, a FIFO that would block the read, a device).
bool cell_file_exists(const fs::path& file, const fs::path& out_dir, const std::string& id) {
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!fs::exists(status)) return false;
  if (!fs::is_regular_file(status))
    throw CorruptCellFile(fmt::format("{}: is not a regular file{}", file.string(), fly_again_hint(out_dir, id)));
  return true;
}

}  // namespace

std::optional<nlohmann::json> current_cell_json(const MatrixSpec& spec, const fs::path& out_dir, const std::string& id) {
  if (!cell_file_exists(cell_json_path(out_dir, id), out_dir, id)) return std::nullopt;
  std::ifstream in(cell_json_path(out_dir, id));
  if (!in) return std::nullopt;
  auto doc = nlohmann::json::parse(in, nullptr, false);
  if (doc.is_discarded() || !doc.is_object() || doc.value("digest", "") != spec.digest) return std::nullopt;
  return doc;
}

namespace {

/// The first identity field (id excepted) in which a cell file's result differs from its cell's, as
/// "key 'K': value 'V': the matrix's cell has 'W'"; empty when they agree. An edited field would be
/// read as another cell's (a scenario the matrix lacks, a paper study that has no paper section).
std::string identity_mismatch(const CellResult& stored, const CellResult& expected) {
  const auto number = [](double v) { return faults::number_text(v); };
  const std::pair<const char*, std::pair<std::string, std::string>> fields[] = {
      {"variant_id", {stored.variant_id, expected.variant_id}},
      {"scenario", {stored.scenario, expected.scenario}},
      {"controller", {stored.controller, expected.controller}},
      {"parameter", {stored.parameter.value_or("null"), expected.parameter.value_or("null")}},
      {"value", {number(stored.value), number(expected.value)}},
      {"seed", {std::to_string(stored.seed), std::to_string(expected.seed)}},
      {"has_paper", {stored.has_paper ? "true" : "false", expected.has_paper ? "true" : "false"}}};
  for (const auto& [key, values] : fields)
    if (values.first != values.second)
      return fmt::format("key '{}': value '{}': the matrix's cell has '{}'", key, core::shown(values.first),
                         core::shown(values.second));
  return "";
}

}  // namespace

std::optional<CellResult> read_finished_cell(const MatrixSpec& spec, const fs::path& out_dir, const Cell& cell) {
  const std::string& id = cell.id;
  const std::optional<nlohmann::json> doc = current_cell_json(spec, out_dir, id);
  if (!doc) return std::nullopt;
  CellResult result;
  try {
    result = cell_result_from_json(*doc);
  } catch (const std::runtime_error& e) {
    throw CorruptCellFile(fmt::format("{}: {}{}", cell_json_path(out_dir, id).string(), e.what(), fly_again_hint(out_dir, id)));
  }
  // A cell file copied under another cell's name: the runner names each file by its cell's id.
  if (result.id != id)
    throw CorruptCellFile(fmt::format("{}: key 'id': value '{}': the file of cell {} records another cell{}",
                                      cell_json_path(out_dir, id).string(), result.id, id, fly_again_hint(out_dir, id)));
  if (const std::string mismatch = identity_mismatch(result, identity_of(cell, spec.digest)); !mismatch.empty())
    throw CorruptCellFile(fmt::format("{}: {}{}", cell_json_path(out_dir, id).string(), mismatch, fly_again_hint(out_dir, id)));
  if (spec.store_traces) (void)read_cell_trace(out_dir, result);
  return result;
}

plant::FlightResult read_cell_trace(const fs::path& out_dir, const CellResult& result) {
  const fs::path file = cell_trace_path(out_dir, result.id);
  const bool exists = cell_file_exists(file, out_dir, result.id);
  std::ifstream in(file, std::ios::binary);
  if (!exists || !in) throw CorruptCellFile(fmt::format("{}: missing or unreadable{}", file.string(), fly_again_hint(out_dir, result.id)));
  plant::FlightResult flight;
  try {
    flight = plant::read_trace_csv(in, file.string());
  } catch (const plant::TraceCsvError& e) {
    throw CorruptCellFile(e.what() + fly_again_hint(out_dir, result.id));
  }
  const int samples = static_cast<int>(flight.trace.size());
  const double last_t_s = flight.trace.empty() ? 0.0 : flight.trace.back().t_s;
  if (samples != result.metrics.sample_count || last_t_s != result.metrics.end_time_s)
    throw CorruptCellFile(fmt::format("{}:{}: value '{} samples, the last at t_s = {}': the cell file {} records {} samples, "
                                      "the last at t_s = {} (a truncated file?){}",
                                      file.string(), samples + 2, samples, last_t_s, cell_json_path(out_dir, result.id).string(),
                                      result.metrics.sample_count, result.metrics.end_time_s,
                                      fly_again_hint(out_dir, result.id)));
  flight.outcome = flight_outcome(result.outcome);
  flight.message = result.message;
  return flight;
}

namespace {

/// The pid of a temporary file's name ("<file>.tmp-<pid>-<n>", reports::temporary_path_for: two runs
/// of digits after ".tmp-"): nullopt for another name, 0 for digits beyond any pid.
std::optional<pid_t> temporary_file_pid(std::string_view name) {
  const auto at = name.rfind(".tmp-");
  if (at == std::string_view::npos) return std::nullopt;
  const std::string_view tail = name.substr(at + 5);
  const auto dash = tail.find('-');
  const auto digits = [](std::string_view t) {
    return !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (dash == std::string_view::npos || !digits(tail.substr(0, dash)) || !digits(tail.substr(dash + 1)))
    return std::nullopt;
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(tail.data(), tail.data() + dash, pid);
  return ec == std::errc() ? pid : 0;
}

/// Whether another process with this pid runs (one of another user counts: kill says EPERM). Not
/// this one: before this run writes, a file under its own pid is an earlier process's.
bool other_process_runs(pid_t pid) {
  return pid > 0 && pid != ::getpid() && (::kill(pid, 0) == 0 || errno == EPERM);
}

}  // namespace

bool is_temporary_file_name(std::string_view name) { return temporary_file_pid(name).has_value(); }

void remove_temporary_files(const fs::path& out_dir) {
  std::error_code ec;
  std::vector<fs::path> found;
  constexpr auto options = fs::directory_options::skip_permission_denied;  // folders it does not write
  for (auto it = fs::recursive_directory_iterator(out_dir, options, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    std::error_code type_ec;
    if (it->is_directory(type_ec)) {
      // Another run's output folder (nested in this one) has its own lock and its own temporaries.
      if (fs::exists(it->path() / kOutputLockName, type_ec)) it.disable_recursion_pending();
      continue;
    }
    const std::optional<pid_t> pid = temporary_file_pid(it->path().filename().string());
    if (pid && !other_process_runs(*pid)) found.push_back(it->path());  // a live writer's file is its own
  }
  if (ec) throw std::runtime_error("cannot list " + out_dir.string() + ": " + ec.message());
  for (const auto& file : found) fs::remove(file);
}

namespace {

/// A cell counts as finished when its JSON (written last) is current and its trace is there (a
/// missing trace: the cell flies again); a finished cell's files must then read (CorruptCellFile).
bool finished(const MatrixSpec& spec, const fs::path& out_dir, const Cell& cell) {
  if (!current_cell_json(spec, out_dir, cell.id)) return false;
  if (spec.store_traces && !cell_file_exists(cell_trace_path(out_dir, cell.id), out_dir, cell.id)) return false;
  return read_finished_cell(spec, out_dir, cell).has_value();
}

void write_cell(const MatrixSpec& spec, const fs::path& out_dir, const CellRun& run) {
  if (spec.store_traces) {
    std::ostringstream csv;
    plant::write_trace_csv(csv, run.flight);
    reports::write_file_atomically(cell_trace_path(out_dir, run.result.id), csv.str());
  }
  reports::write_file_atomically(cell_json_path(out_dir, run.result.id), to_json(run.result).dump(2) + "\n");
}

void write_manifest(const MatrixSpec& spec, const fs::path& out_dir, const Shard& shard,
                    const std::vector<const Cell*>& selected) {
  nlohmann::ordered_json doc;
  doc["matrix"] = spec.name;
  doc["plant"] = plant::to_string(spec.plant);
  doc["digest"] = spec.digest;
  doc["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  auto ids = nlohmann::ordered_json::array();
  for (const Cell* c : selected) ids.push_back(c->id);
  doc["cells"] = std::move(ids);
  reports::write_file_atomically(out_dir / shard_manifest_name(shard), doc.dump(2) + "\n");
}

}  // namespace

RunCounts run_cells(const MatrixSpec& spec, const std::vector<Cell>& cells, const RunOptions& options) {
  const std::vector<const Cell*> selected = select_shard(cells, options.shard);
  std::vector<const Cell*> pending;
  RunCounts counts;
  counts.total = selected.size();
  for (const Cell* c : selected) {
    if (options.resume && finished(spec, options.out_dir, *c)) ++counts.skipped;
    else pending.push_back(c);
  }
  // Longest flights first, so that no worker is left alone with a long cell at the end (the outputs
  // do not depend on the order in which cells are flown).
  std::stable_sort(pending.begin(), pending.end(),
                   [](const Cell* a, const Cell* b) { return a->flown.duration_s > b->flown.duration_s; });
  if (options.shard)
    if (const auto reason = reports::why_unwritable(options.out_dir / shard_manifest_name(*options.shard)))
      throw OutputUnusable(fmt::format("the shard's manifest: {}", *reason));
  create_cells_dir(options.out_dir);
  remove_temporary_files(options.out_dir);
  Progress progress(pending.size(), options.progress_bar);
  std::exception_ptr error;
  try {
    reports::parallel_for(pending.size(), options.threads, [&](std::size_t i) {
      write_cell(spec, options.out_dir, run_cell(*pending[i], spec.digest));
      progress.cell_done();
    });
  } catch (...) {
    error = std::current_exception();
  }
  progress.finish();
  if (error) std::rethrow_exception(error);
  counts.flown = pending.size();
  if (options.shard) write_manifest(spec, options.out_dir, *options.shard, selected);
  return counts;
}

}  // namespace quadfault::matrix
