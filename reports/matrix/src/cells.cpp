#include "quadfault/matrix/cells.hpp"

#include <algorithm>
#include <cctype>

#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/scenario_parameters.hpp"

namespace quadfault::matrix {

namespace {

struct Point {
  std::optional<std::string> parameter;
  double value = 0.0;
};

bool applies(const Sweep& sweep, const faults::Scenario& scenario) {
  if (!sweep.scenarios.empty())
    return std::find(sweep.scenarios.begin(), sweep.scenarios.end(), scenario.name) != sweep.scenarios.end();
  const auto names = faults::parameter_names(scenario);
  return std::find(names.begin(), names.end(), sweep.parameter) != names.end();
}

/// How many points points_of gives.
std::size_t point_count(const MatrixSpec& spec, const faults::Scenario& scenario) {
  std::size_t n = 0;
  for (const Sweep& sweep : spec.sweeps)
    if (applies(sweep, scenario)) n += sweep.values.size();
  return n == 0 ? 1 : n;
}

/// The nominal point when no sweep applies, else every value of every applying sweep.
std::vector<Point> points_of(const MatrixSpec& spec, const faults::Scenario& scenario) {
  std::vector<Point> points;
  for (const Sweep& sweep : spec.sweeps)
    if (applies(sweep, scenario))
      for (double v : sweep.values) points.push_back({sweep.parameter, v});
  if (points.empty()) points.push_back({});
  return points;
}

}  // namespace

std::string file_safe(const std::string& text) {
  std::string out = text;
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '.' || c == '_' || c == '=' || c == '-' || c == '~')) c = '_';
  }
  return out;
}

CellCount count_cells(const MatrixSpec& spec) {
  CellCount count;
  bool overflow = false;
  for (const faults::Scenario& scenario : spec.scenarios)
    overflow |= __builtin_add_overflow(count.points, point_count(spec, scenario), &count.points);
  count.seeds = spec.seeds.empty() ? 1 : spec.seeds.size();
  count.controllers = spec.controllers.size();
  std::size_t cells = 0;
  overflow |= __builtin_mul_overflow(count.points, count.seeds, &cells);
  overflow |= __builtin_mul_overflow(cells, count.controllers, &cells);
  if (!overflow) count.cells = cells;
  return count;
}

std::vector<Cell> expand(const MatrixSpec& spec) {
  std::vector<Cell> cells;
  for (const faults::Scenario& scenario : spec.scenarios) {
    for (const Point& point : points_of(spec, scenario)) {
      faults::Scenario swept = scenario;
      if (point.parameter) faults::set_parameter(swept, *point.parameter, point.value);
      const std::vector<std::uint64_t> seeds = spec.seeds.empty() ? std::vector<std::uint64_t>{scenario.seed} : spec.seeds;
      for (std::uint64_t seed : seeds) {
        std::string variant_id = scenario.name;
        if (point.parameter) variant_id += "~" + *point.parameter + "=" + faults::number_text(point.value);
        // The seed is part of the id only when the matrix sweeps seeds.
        if (!spec.seeds.empty()) variant_id += "~s" + std::to_string(seed);
        // The plant only when it is not the default, so that Bullet matrices keep their ids.
        if (spec.plant != plant::PlantKind::bullet) variant_id += "~plant=" + std::string(plant::to_string(spec.plant));
        variant_id = file_safe(variant_id);
        for (const ControllerVariant& controller : spec.controllers) {
          Cell cell;
          cell.index = cells.size();
          cell.scenario = scenario.name;
          cell.controller = controller.name;
          cell.parameter = point.parameter;
          cell.value = point.value;
          cell.seed = seed;
          cell.plant = spec.plant;
          cell.has_paper = scenario.paper.has_value();
          cell.paired = spec.paired;
          cell.variant_id = variant_id;
          cell.id = file_safe(scenario.name + "~" + controller.name) +
                    variant_id.substr(file_safe(scenario.name).size());
          cell.flown = swept;
          cell.flown.seed = seed;
          cell.variant = &controller;
          cells.push_back(std::move(cell));
        }
      }
    }
  }
  return cells;
}

}  // namespace quadfault::matrix
