#include "quadfault/matrix/matrix_parser.hpp"

#include "quadfault/core/names.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/plugin_loader.hpp"
#include "quadfault/matrix/build_info.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <system_error>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "quadfault/core/detail/shown_text.hpp"
#include "quadfault/core/validation.hpp"
#include "quadfault/faults/catalog.hpp"
#include "quadfault/faults/detail/input_file.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/scenario_parameters.hpp"
#include "quadfault/faults/scenario_parser.hpp"
#include "quadfault/faults/detail/yaml_reader.hpp"
#include "quadfault/reports/atomic_file.hpp"
#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/tracking_metrics.hpp"

namespace quadfault::matrix {

namespace fs = std::filesystem;
using faults::Need;
using faults::yaml::Context;
using faults::yaml::MapReader;

namespace {

/// The longest suffix of a cell's files: its trace, while written under its temporary name.
const std::string kLongestCellSuffix = ".trace.csv" + std::string(reports::kLongestTemporarySuffix);

std::string read_text(const fs::path& path) { return faults::read_input_file(path); }

/// FNV-1a 64 over the texts: the digest that tells a resumed run whether a cell file is current.
std::string digest_of(const std::vector<std::string>& texts) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& text : texts) {
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    h = (h ^ 0xffu) * 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

/// A name that reaches junit.xml and the terminal (the matrix's, a gate's): not empty (MapReader::text
/// has refused a control character).
void require_printable_name(Context& ctx, MapReader& map, std::string_view key, const std::string& text) {
  if (text.empty()) ctx.fail(*map.get(key, Need::required), map.path(key), "an empty name");
}

YAML::Node sequence(Context& ctx, MapReader& map, std::string_view key, Need need) {
  const auto node = map.get(key, need);
  if (!node) return YAML::Node(YAML::NodeType::Sequence);
  if (!node->IsSequence())
    ctx.fail(*node, map.path(key), fmt::format("expected a sequence, got {}", faults::yaml::kind_of(*node)));
  return *node;
}

/// A list of names that narrows what something applies to (a sweep's scenarios, a gate's scope):
/// left out, it applies to every one; an empty list is more likely a slip than "every one".
std::vector<std::string> names(Context& ctx, MapReader& map, std::string_view key) {
  std::vector<std::string> out;
  const YAML::Node list = sequence(ctx, map, key, Need::optional);
  if (map.get(key, Need::optional) && list.size() == 0)
    ctx.fail(list, map.path(key), fmt::format("an empty list; leave {} out to mean every one", key));
  for (std::size_t i = 0; i < list.size(); ++i)
    out.push_back(ctx.scalar(list[i], fmt::format("{}[{}]", map.path(key), i), "a name"));
  return out;
}

/// The catalog's files; a missing or unreadable catalog is an error at the matrix's catalog key
/// (or at `scenarios: all` when the catalog is the default one).
std::vector<fs::path> catalog_files(Context& ctx, const YAML::Node& at, const fs::path& catalog) {
  try {
    return faults::list_catalog(catalog);
  } catch (const faults::ScenarioError& e) {
    ctx.fail(at.Mark(), "catalog", catalog.string(), fmt::format("{}: {}", e.file(), e.reason()));
  }
}

void read_scenarios(Context& ctx, MapReader& top, const fs::path& base_dir, const fs::path& catalog,
                    const std::optional<YAML::Node>& catalog_node, MatrixSpec& spec, std::vector<std::string>& texts) {
  const auto node = top.get("scenarios", Need::required);
  std::vector<std::pair<fs::path, YAML::Node>> files;
  if (node->IsScalar() && node->Scalar() == "all") {
    for (const auto& f : catalog_files(ctx, catalog_node ? *catalog_node : *node, catalog))
      files.emplace_back(f, *node);
  } else {
    const YAML::Node list = sequence(ctx, top, "scenarios", Need::required);
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = fmt::format("scenarios[{}]", i);
      const std::string entry = ctx.scalar(list[i], key, "a catalog name or a .yaml path");
      const fs::path file = entry.ends_with(".yaml") ? base_dir / entry : catalog / (entry + ".yaml");
      std::error_code ec;
      if (!fs::exists(file, ec)) ctx.fail(list[i], key, "no scenario file " + file.string());
      if (fs::is_directory(file, ec)) ctx.fail(list[i], key, file.string() + " is a folder, not a scenario file");
      files.emplace_back(file, list[i]);
    }
  }
  if (files.empty()) ctx.fail(*node, "scenarios", "the matrix names no scenario");
  std::map<std::string, fs::path> file_of;
  for (const auto& [file, at] : files) {
    spec.scenarios.push_back(faults::parse_scenario_file(file));
    texts.push_back(read_text(file));
    const std::string& name = spec.scenarios.back().name;
    if (const auto [it, fresh] = file_of.emplace(name, file); !fresh)
      ctx.fail(at, "scenarios", fmt::format("scenario '{}' named twice: by {} and {}", name, it->second.string(), file.string()));
  }
}

ControllerVariant read_controller(Context& ctx, const YAML::Node& node, const std::string& key) {
  ControllerVariant v;
  const auto registered = core::controller_names();
  std::optional<YAML::Node> gains;
  if (node.IsScalar()) {
    v.name = v.base = node.Scalar();
  } else {
    MapReader map(ctx, node, key);
    map.check_keys({"name", "base", "gains"});
    map.text("name", v.name, Need::required);
    v.base = v.name;
    map.text("base", v.base, Need::optional);
    gains = map.get("gains", Need::optional);
  }
  if (const auto problem = core::name_problem(v.name))
    ctx.fail(node.IsMap() ? node["name"] : node, node.IsMap() ? key + ".name" : key, *problem);
  if (std::find(registered.begin(), registered.end(), v.base) == registered.end())
    ctx.fail(node, key, fmt::format("unknown controller '{}' (known: {})", v.base, fmt::join(registered, ", ")));
  // The rows, rankings and gates name a cell's controller: a variant must not pass for another law
  // or for its base's defaults.
  const bool is_registered = std::find(registered.begin(), registered.end(), v.name) != registered.end();
  if (is_registered && (v.base != v.name || (gains && gains->size() > 0)))
    ctx.fail(node["name"], key + ".name",
             fmt::format("'{}' is a registered controller; a variant {} needs a name of its own", v.name,
                         v.base != v.name ? "of '" + v.base + "'" : "with its own gains"));
  core::GainSet& resolved = v.resolved.emplace(core::default_gains(v.base));
  if (gains) {
    MapReader map(ctx, *gains, key + ".gains");
    map.check_keys(resolved.names());
    for (auto it = gains->begin(); it != gains->end(); ++it) {
      const std::string gain = it->first.Scalar();
      const double value = ctx.number(it->second, map.path(gain));
      v.gains.emplace_back(gain, value);
      resolved.set(gain, value);
    }
  }
  // Validated once every gain is set (map order carries no meaning), at the gain the rule names
  // when the file sets it, else at the gains map (a plugin's gains may throw a plain
  // invalid_argument, naming no field).
  try {
    resolved.validate();
  } catch (const std::invalid_argument& e) {
    if (!gains) ctx.fail(node, key, e.what());
    const YAML::Node& map = *gains;
    if (const auto* invalid = dynamic_cast<const core::InvalidParameter*>(&e))
      if (const YAML::Node at = map[invalid->field()]; at.IsDefined())
        ctx.fail(at, key + ".gains." + invalid->field(), e.what());
    ctx.fail(map, key + ".gains", e.what());
  }
  // A factory may refuse gains its rule let through (std::invalid_argument, controller_registry.hpp):
  // built once here, as the plugin loader builds the defaults, that is bad input, not an error cell.
  if (const auto problem = core::build_problem(v.base, resolved, core::VehicleParams{}))
    ctx.fail(gains ? *gains : node, gains ? key + ".gains" : key,
             fmt::format("controller '{}' refuses these gains: {}", v.base, *problem));
  return v;
}

void read_controllers(Context& ctx, MapReader& top, MatrixSpec& spec) {
  const YAML::Node list = sequence(ctx, top, "controllers", Need::required);
  if (list.size() == 0) ctx.fail(list, "controllers", "the matrix names no controller");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = fmt::format("controllers[{}]", i);
    spec.controllers.push_back(read_controller(ctx, list[i], key));
    if (!seen.insert(spec.controllers.back().name).second)
      ctx.fail(list[i], key, "controller name '" + spec.controllers.back().name + "' used twice");
  }
}

std::vector<double> sweep_values(Context& ctx, MapReader& map) {
  std::vector<double> values;
  const auto list = map.get("values", Need::optional);
  const auto range = map.get("range", Need::optional);
  if (list.has_value() == range.has_value())
    ctx.fail(list ? *list : *map.get("parameter", Need::required), map.path("values"), "give exactly one of values or range");
  if (list) {
    if (!list->IsSequence() || list->size() == 0) ctx.fail(*list, map.path("values"), "expected a non-empty sequence of numbers");
    for (std::size_t i = 0; i < list->size(); ++i) {
      const std::string key = fmt::format("{}[{}]", map.path("values"), i);
      values.push_back(ctx.number((*list)[i], key));
      if (std::count(values.begin(), values.end(), values.back()) > 1) ctx.fail((*list)[i], key, "value listed twice");
    }
    return values;
  }
  MapReader r(ctx, *range, map.path("range"));
  r.check_keys({"from", "to", "step"});
  double from = 0, to = 0, step = 0;
  r.number("from", from, Need::required);
  r.number("to", to, Need::required);
  r.number("step", step, Need::required);
  if (!(step > 0.0) || to < from) ctx.fail(*range, map.path("range"), "need step > 0 and to >= from");
  // The count in floating point first, checked before any conversion to an integer: a huge count
  // (or an infinite quotient) is rejected, never converted.
  constexpr double kMaxValues = 10000.0;
  const double intervals = std::floor((to - from) / step + 1e-9);
  if (!(intervals + 1.0 <= kMaxValues))
    ctx.fail(*range, map.path("range"),
             fmt::format("gives {} values, more than the limit of {}", faults::number_text(intervals + 1.0), kMaxValues));
  const auto n = static_cast<int>(intervals);
  for (int k = 0; k <= n; ++k) {
    const double exact = from + static_cast<double>(k) * step;
    // 12 significant digits: 0.1 * 3 is 0.3, not 0.30000000000000004, in ids and tables.
    const std::string rounded = fmt::format("{:.12g}", exact);
    double value = exact;
    const auto [end, ec] = std::from_chars(rounded.data(), rounded.data() + rounded.size(), value);
    if (ec != std::errc{} || end != rounded.data() + rounded.size()) value = exact;  // subnormal: keep it exact
    if (std::find(values.begin(), values.end(), value) == values.end()) values.push_back(value);
  }
  return values;
}

void read_sweeps(Context& ctx, MapReader& top, MatrixSpec& spec) {
  const YAML::Node list = sequence(ctx, top, "sweeps", Need::optional);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = fmt::format("sweeps[{}]", i);
    MapReader map(ctx, list[i], key);
    map.check_keys({"parameter", "values", "range", "scenarios"});
    Sweep sweep;
    map.text("parameter", sweep.parameter, Need::required);
    sweep.values = sweep_values(ctx, map);
    sweep.scenarios = names(ctx, map, "scenarios");
    // Every value must give a valid scenario where the sweep applies; at least one must apply.
    int applies = 0;
    for (const faults::Scenario& s : spec.scenarios) {
      const auto params = faults::parameter_names(s);
      const bool listed = std::find(sweep.scenarios.begin(), sweep.scenarios.end(), s.name) != sweep.scenarios.end();
      const bool has = std::find(params.begin(), params.end(), sweep.parameter) != params.end();
      if (!(sweep.scenarios.empty() ? has : listed)) continue;
      ++applies;
      for (double v : sweep.values) {
        faults::Scenario copy = s;
        try {
          faults::set_parameter(copy, sweep.parameter, v);
        } catch (const faults::ScenarioError& e) {
          // The scenario's key whose rule the value breaks, when it is another one (a fault's onset_s
          // beyond a swept duration_s).
          const std::string broken =
              e.key().empty() || e.key() == sweep.parameter ? "" : fmt::format("{} = {}: ", e.key(), core::shown(e.value()));
          ctx.fail(list[i], key,
                   fmt::format("{} = {} in scenario {}: {}{}", sweep.parameter, faults::number_text(v), s.name, broken, e.reason()));
        }
      }
    }
    for (const auto& name : sweep.scenarios)
      if (std::none_of(spec.scenarios.begin(), spec.scenarios.end(), [&](const auto& s) { return s.name == name; }))
        ctx.fail(list[i], key + ".scenarios", "scenario '" + name + "' is not in the matrix");
    if (applies == 0)
      ctx.fail(*map.get("parameter", Need::required), key + ".parameter", "no scenario of the matrix has parameter " + sweep.parameter);
    spec.sweeps.push_back(std::move(sweep));
  }
}

/// "tracking.<key>" of reports::kTrackingColumns.
bool is_tracking_gate_metric(const std::string& metric) {
  constexpr std::string_view prefix = "tracking.";
  return metric.rfind(prefix, 0) == 0 && reports::tracking_column(std::string_view(metric).substr(prefix.size()));
}

/// The keys a gate of each kind reads (index: GateKind); a compare gate's controllers are its
/// better and worse (gates.cpp).
const std::vector<std::string>& gate_kind_keys(GateKind kind) {
  static const std::vector<std::string> kKeys[] = {
      {"name", "kind", "metric", "max", "min", "controllers", "scenarios", "paper_only", "nominal_only"},
      {"name", "kind", "metric", "better", "worse", "scenarios", "paper_only", "nominal_only"},
      {"name", "kind", "controllers", "scenarios", "paper_only", "nominal_only"},
      {"name", "kind", "controllers", "scenarios", "paper_only", "nominal_only"}};
  return kKeys[static_cast<int>(kind)];
}

/// The names of a gate's scope list `key`, each one `known` to the matrix (error at the entry).
template <class Known>
std::vector<std::string> scope_names(Context& ctx, MapReader& map, std::string_view key, std::string_view noun, Known known) {
  std::vector<std::string> out = names(ctx, map, key);
  const YAML::Node list = sequence(ctx, map, key, Need::optional);
  for (std::size_t j = 0; j < out.size(); ++j)
    if (!known(out[j]))
      ctx.fail(list[j], fmt::format("{}[{}]", map.path(key), j), fmt::format("{} '{}' is not in the matrix", noun, out[j]));
  return out;
}

/// Every key a gate of some kind reads, in the order of gate_kind_keys.
const std::vector<std::string>& gate_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> all;
    for (const GateKind kind : {GateKind::threshold, GateKind::compare, GateKind::no_divergence, GateKind::no_crash})
      for (const std::string& k : gate_kind_keys(kind))
        if (std::find(all.begin(), all.end(), k) == all.end()) all.push_back(k);
    return all;
  }();
  return keys;
}

void read_gates(Context& ctx, MapReader& top, MatrixSpec& spec) {
  static constexpr std::string_view kKinds[] = {"threshold", "compare", "no_divergence", "no_crash"};
  const std::vector<std::string>& all_keys = gate_keys();
  const YAML::Node list = sequence(ctx, top, "gates", Need::optional);
  std::set<std::string> seen;
  auto known_controller = [&](const std::string& n) {
    return std::any_of(spec.controllers.begin(), spec.controllers.end(), [&](const auto& c) { return c.name == n; });
  };
  auto known_scenario = [&](const std::string& n) {
    return std::any_of(spec.scenarios.begin(), spec.scenarios.end(), [&](const auto& s) { return s.name == n; });
  };
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = fmt::format("gates[{}]", i);
    MapReader map(ctx, list[i], key);
    map.check_keys(all_keys);
    Gate g;
    map.text("name", g.name, Need::required);
    require_printable_name(ctx, map, "name", g.name);
    if (!seen.insert(g.name).second) ctx.fail(list[i], key + ".name", "gate name used twice");
    int kind = 0;
    map.choice("kind", kind, kKinds, Need::required);
    g.kind = static_cast<GateKind>(kind);
    const std::vector<std::string>& applies = gate_kind_keys(g.kind);
    for (const std::string& k : all_keys)
      if (const auto n = map.get(k, Need::optional); n && std::find(applies.begin(), applies.end(), k) == applies.end())
        ctx.fail(*n, map.path(k), fmt::format("does not apply to a {} gate (its keys: {})", kKinds[kind],
                                              faults::yaml::joined(applies)));
    if (g.kind == GateKind::threshold || g.kind == GateKind::compare) {
      map.text("metric", g.metric, Need::required);
      try {
        if (!is_tracking_gate_metric(g.metric)) (void)reports::metric_column(g.metric);
      } catch (const std::invalid_argument&) {
        ctx.fail(*map.get("metric", Need::required), key + ".metric",
                 fmt::format("unknown metric (known: {}, and tracking.<key> of the tracking metrics)",
                             fmt::join(reports::all_metric_keys(), ", ")));
      }
    }
    map.optional_number("max", g.max);
    map.optional_number("min", g.min);
    if (g.kind == GateKind::threshold && !g.max && !g.min) ctx.fail(list[i], key, "a threshold gate needs max or min");
    if (g.min && g.max && *g.min > *g.max)
      ctx.fail(*map.get("min", Need::required), key + ".min",
               fmt::format("is above max ({}): no value is within [min, max]", faults::number_text(*g.max)));
    if (g.kind == GateKind::compare) {
      map.text("better", g.better, Need::required);
      map.text("worse", g.worse, Need::required);
      for (const auto* name : {&g.better, &g.worse})
        if (!known_controller(*name)) ctx.fail(list[i], key, "controller '" + *name + "' is not in the matrix");
      if (g.better == g.worse)
        ctx.fail(*map.get("worse", Need::required), key + ".worse",
                 "is also better: the gate would compare a controller with itself");
    }
    g.scope.controllers = scope_names(ctx, map, "controllers", "controller", known_controller);
    g.scope.scenarios = scope_names(ctx, map, "scenarios", "scenario", known_scenario);
    map.flag("paper_only", g.scope.paper_only, Need::optional);
    map.flag("nominal_only", g.scope.nominal_only, Need::optional);
    spec.gates.push_back(std::move(g));
  }
}

/// `plugins:` paths, relative to the matrix file, loaded before the controllers are read.
void read_plugins(Context& ctx, MapReader& top, const fs::path& base_dir) {
  const YAML::Node list = sequence(ctx, top, "plugins", Need::optional);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = fmt::format("plugins[{}]", i);
    const std::string entry = ctx.scalar(list[i], key, "a shared library path");
    try {
      (void)load_plugin(base_dir / entry);
    } catch (const PluginError& e) {
      ctx.fail(list[i], key, e.what());
    }
  }
}

}  // namespace

MatrixSpec parse_matrix_file(const fs::path& file, const fs::path& default_catalog, const fs::path& given_catalog) {
  const std::string text = read_text(file);
  Context ctx(file.string());
  MatrixSpec spec;
  spec.source_file = file.string();
  std::vector<std::string> texts = {std::string(version()), std::string(source_digest()), text};
  try {
    const YAML::Node root = faults::yaml::load_document(ctx, text);
    MapReader top(ctx, root, "");
    top.check_keys({"name", "description", "catalog", "scenarios", "controllers", "sweeps", "seeds", "store_traces",
                    "plant", "paired", "gates", "plugins"});
    top.text("name", spec.name, Need::required);
    require_printable_name(ctx, top, "name", spec.name);
    std::string description, catalog_text;
    top.text("description", description, Need::optional);
    top.text("catalog", catalog_text, Need::optional);
    const fs::path base_dir = file.parent_path();
    const fs::path catalog = !given_catalog.empty() ? given_catalog
                             : catalog_text.empty() ? default_catalog
                                                    : base_dir / catalog_text;
    spec.catalog_dir = catalog;
    // A catalog problem is the file's `catalog:` key only when that key chose the folder.
    const std::optional<YAML::Node> catalog_node =
        given_catalog.empty() ? top.get("catalog", Need::optional) : std::optional<YAML::Node>{};
    read_scenarios(ctx, top, base_dir, catalog, catalog_node, spec, texts);
    read_plugins(ctx, top, base_dir);
    read_controllers(ctx, top, spec);
    read_sweeps(ctx, top, spec);
    const YAML::Node seeds = sequence(ctx, top, "seeds", Need::optional);
    if (top.get("seeds", Need::optional) && seeds.size() == 0)
      ctx.fail(seeds, "seeds", "an empty list; leave seeds out to fly each scenario with its own seed");
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const std::string key = fmt::format("seeds[{}]", i);
      spec.seeds.push_back(ctx.integer<std::uint64_t>(seeds[i], key));
      if (std::count(spec.seeds.begin(), spec.seeds.end(), spec.seeds.back()) > 1) ctx.fail(seeds[i], key, "seed listed twice");
    }
    top.flag("store_traces", spec.store_traces, Need::optional);
    static constexpr std::string_view kPlants[] = {"bullet", "reference"};
    int plant = 0;
    top.choice("plant", plant, kPlants, Need::optional);
    spec.plant = plant == 0 ? plant::PlantKind::bullet : plant::PlantKind::reference;
    top.flag("paired", spec.paired, Need::optional);
    read_gates(ctx, top, spec);
  } catch (const YAML::Exception& e) {
    throw faults::ScenarioError(file.string(), faults::yaml::position_of(e.mark), "", "", fmt::format("YAML: {}", e.msg));
  }
  // Every plugin whose controller the matrix flies (--plugin or plugins:), by content: cells flown by
  // another build of it are never reused. A plugin loaded but not flown is not in it (it made every
  // cell fly again and kept shards run with other --plugin options from merging). Sorted, so the
  // order of loading does not matter.
  std::vector<std::string> plugin_digests;
  for (const LoadedPlugin& p : loaded_plugins()) {
    const bool flown = std::any_of(spec.controllers.begin(), spec.controllers.end(), [&p](const ControllerVariant& v) {
      return std::find(p.controllers.begin(), p.controllers.end(), v.base) != p.controllers.end();
    });
    if (flown) plugin_digests.push_back("plugin sha256 " + p.sha256);
  }
  std::sort(plugin_digests.begin(), plugin_digests.end());
  texts.insert(texts.end(), plugin_digests.begin(), plugin_digests.end());
  spec.digest = digest_of(texts);
  // The cell count before any cell is made: a matrix over the cap is refused, not run out of memory.
  if (const CellCount n = count_cells(spec); !n.cells || *n.cells > kMaxCells) {
    const std::string cells = n.cells ? std::to_string(*n.cells) : "more than " + std::to_string(std::numeric_limits<std::size_t>::max());
    throw faults::ScenarioError(file.string(), std::nullopt, "cells", cells,
                                fmt::format("{} scenario points (scenarios x their sweep values) x {} seeds x {} controllers "
                                            "= {} cells, more than the limit of {}; split the matrix or sweep fewer values",
                                            n.points, n.seeds, n.controllers, cells, kMaxCells));
  }
  // Two sweeps over one parameter with a common value would give two cells one id (one file); an id
  // must also fit a file name (NAME_MAX 255 bytes) with its longest suffix.
  std::set<std::string> ids;
  const std::optional<faults::SourcePosition> sweeps_at = ctx.locate("sweeps");
  for (const Cell& cell : expand(spec)) {
    if (!ids.insert(cell.id).second)
      throw faults::ScenarioError(file.string(), sweeps_at, "sweeps", cell.id, "two sweeps give the same cell; drop the repeated value");
    if (cell.id.size() + kLongestCellSuffix.size() > reports::kMaxFileNameBytes)
      throw faults::ScenarioError(file.string(), sweeps_at ? sweeps_at : ctx.locate("controllers"), "cell", cell.id,
                                  fmt::format("the cell's file name '{}{}' is longer than the file-system limit of {} bytes; "
                                              "shorten the scenario, controller or parameter names",
                                              cell.id, kLongestCellSuffix, reports::kMaxFileNameBytes));
  }
  return spec;
}

void choose_plant(MatrixSpec& spec, plant::PlantKind kind) {
  if (kind == spec.plant) return;
  spec.plant = kind;
  spec.digest = digest_of({spec.digest, "plant=" + std::string(plant::to_string(kind))});
}

}  // namespace quadfault::matrix
