#include "quadfault/faults/scenario_parser.hpp"

#include <fmt/format.h>


#include "quadfault/faults/detail/input_file.hpp"
#include "quadfault/faults/fields.hpp"
#include "quadfault/faults/detail/yaml_reader.hpp"

namespace quadfault::faults {

namespace {

using yaml::Context;
using yaml::kind_of;
using yaml::MapReader;
using yaml::position_of;
using yaml::value_text;

void read_faults(Context& ctx, MapReader& top, std::vector<FaultSpec>& faults) {
  const auto list = top.get("faults", Need::optional);
  if (!list) return;
  if (!list->IsSequence()) ctx.fail(*list, "faults", fmt::format("expected a sequence of faults, got {}", kind_of(*list)));
  for (std::size_t i = 0; i < list->size(); ++i) {
    FaultSpec fault;
    top.typed((*list)[i], fmt::format("faults[{}]", i), fault);
    faults.push_back(std::move(fault));
  }
}

void read_paper(Context& ctx, MapReader& top, std::optional<PaperFigures>& paper) {
  const auto node = top.get("paper", Need::optional);
  if (!node) return;
  MapReader reader(ctx, *node, "paper");
  reader.check_keys({"figure", "section", "results"});
  PaperFigures figures;
  reader.text("figure", figures.figure, Need::required);
  reader.text("section", figures.section, Need::optional);
  if (const auto results = reader.get("results", Need::optional)) {
    if (!results->IsMap()) ctx.fail(*results, "paper.results", "expected a mapping by controller name");
    for (auto it = results->begin(); it != results->end(); ++it) {
      const std::string controller = ctx.scalar(it->first, "paper.results", "a controller name");
      const std::string path = fmt::format("paper.results.{}", controller);
      if (figures.results.count(controller)) ctx.fail(it->first.Mark(), path, controller, "duplicate key");
      MapReader reader_of_result(ctx, it->second, path);
      ctx.record(path, it->first);  // after the reader's own record: errors about the name point at it
      reader_of_result.read(figures.results[controller]);
    }
  }
  paper = std::move(figures);
}

Scenario read_scenario(Context& ctx, const YAML::Node& root) {
  if (!root.IsMap()) {
    // An empty document has no position of its own: point at its start.
    const YAML::Mark at = root.Mark().is_null() ? YAML::Mark() : root.Mark();
    ctx.fail(at, "", value_text(root), fmt::format("a scenario file must be a mapping of keys, got {}", kind_of(root)));
  }
  MapReader top(ctx, root, "");
  top.check_keys({"name", "description", "duration_s", "seed", "initial", "reference", "rates", "crash", "sensors", "faults",
                  "metric", "tracking", "paper"});
  Scenario s;
  s.source_file = ctx.file();
  top.text("name", s.name, Need::required);
  top.text("description", s.description, Need::optional);
  top.number("duration_s", s.duration_s, Need::required);
  top.count("seed", s.seed, Need::required);
  top.section("initial", s.initial, Need::required);
  top.typed(*top.get("reference", Need::required), "reference", s.reference);
  top.section("rates", s.rates, Need::optional);
  top.optional_section("crash", s.crash);
  top.optional_section("sensors", s.sensors);
  read_faults(ctx, top, s.faults);
  // A trajectory has no step to judge: its tracking: section says how it is judged instead.
  const bool trajectory = is_trajectory(s.reference);
  if (const auto metric = top.get("metric", Need::optional); metric && trajectory)
    ctx.fail(*metric, "metric", "a trajectory reference is judged by its tracking: section, not by metric:");
  if (!trajectory) top.section("metric", s.metric, Need::required);
  if (trajectory) (void)top.get("tracking", Need::required);
  top.optional_section("tracking", s.tracking);
  read_paper(ctx, top, s.paper);
  return s;
}

}  // namespace

Scenario parse_scenario_text(std::string_view yaml_text, std::string_view file_name) {
  Context ctx{std::string(file_name)};
  Scenario scenario;
  try {
    scenario = read_scenario(ctx, yaml::load_document(ctx, std::string(yaml_text)));
  } catch (const YAML::Exception& e) {
    throw ScenarioError(ctx.file(), position_of(e.mark), "", "", fmt::format("YAML: {}", e.msg));
  }
  try {
    validate(scenario);
  } catch (const InvalidParameter& e) {
    throw ScenarioError(ctx.file(), ctx.locate(e.key()), e.key(), e.value(), e.rule());
  }
  return scenario;
}

Scenario parse_scenario_file(const std::filesystem::path& file) {
  return parse_scenario_text(read_input_file(file), file.string());
}

}  // namespace quadfault::faults
