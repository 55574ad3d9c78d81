// `quadfault list`: the registered controllers, their gains, the registered fault types (and one
// type's fields) and the catalog's scenarios, all generated from the registries and the catalog.
#include <iostream>
#include <memory>
#include <utility>
#include <variant>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "quadfault/core/controller_registry.hpp"
#include "quadfault/faults/catalog.hpp"
#include "quadfault/faults/fault_spec.hpp"
#include "quadfault/faults/field_listing.hpp"

namespace quadfault::cli {

namespace {

void list_controllers() {
  for (const auto& name : core::controller_names()) {
    const core::ControllerInfo& info = core::controller_info(name);
    std::cout << fmt::format("{}\t{}\t{}\n", info.name, info.summary, info.citation);
  }
}

/// name, default, unit, meaning (and the valid range), one gain a line.
void list_gains(const std::string& controller) {
  const core::GainSet gains = core::default_gains(controller);
  std::cout << "# " << controller << ": gain, default, unit, meaning (rule)\n";
  for (const core::GainField& f : gains.fields()) {
    const std::string rule = f.doc.range.rule();
    std::cout << fmt::format("{}\t{}\t{}\t{}{}\n", f.name, core::number_text(f.default_value),
                             f.doc.unit.empty() ? "-" : f.doc.unit, f.doc.meaning, rule.empty() ? "" : " (" + rule + ")");
  }
}

/// type, summary, example: one registered fault type a line, in registration order.
void list_faults() {
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    ((std::cout << fmt::format("{}\t{}\t{}\n", std::variant_alternative_t<I, faults::FaultSpec>::kType,
                               std::variant_alternative_t<I, faults::FaultSpec>::kSummary,
                               std::variant_alternative_t<I, faults::FaultSpec>::kExample)),
     ...);
  }(std::make_index_sequence<std::variant_size_v<faults::FaultSpec>>{});
}

/// One fault type's fields: key, kind, default (or "required"), unit, meaning (rule), a line each.
template <class Params>
void list_fault_fields() {
  std::cout << fmt::format("# {}: {}\n# field, kind, default, unit, meaning (rule)\n", Params::kType, Params::kSummary);
  for (const faults::ListedField& f : faults::listed_fields<Params>()) {
    const std::string rule = f.doc.range.rule();
    std::cout << fmt::format("{}\t{}\t{}\t{}\t{}{}\n", f.key, f.kind,
                             f.required ? "required" : (f.default_text.empty() ? "-" : f.default_text),
                             f.doc.unit.empty() ? "-" : f.doc.unit, f.doc.meaning.empty() ? "-" : f.doc.meaning,
                             rule.empty() ? "" : " (" + rule + ")");
  }
  std::cout << fmt::format("# example: {}\n", Params::kExample);
}

/// list_fault_fields of the type named `type`; false when no registered type has that name.
bool list_fault_fields(std::string_view type) {
  faults::FaultSpec spec;
  if (!faults::emplace_type(spec, type)) return false;
  std::visit([](const auto& params) { list_fault_fields<std::decay_t<decltype(params)>>(); }, spec);
  return true;
}

}  // namespace

Action add_list_command(CLI::App& app) {
  auto what = std::make_shared<std::string>("controllers");
  auto name = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("list", "List controllers, a controller's gains, fault types or catalog scenarios");
  cmd->add_option("what", *what, "controllers | gains | faults | scenarios")
      ->check(CLI::IsMember({"controllers", "gains", "faults", "scenarios"}))
      ->capture_default_str();
  // Checked in the action, after `what`: with gains a controller, with faults a fault type.
  const CLI::Option* name_given =
      cmd->add_option("name", *name,
                      "With gains: the controller (default: every registered one); with faults: a fault type, whose fields are listed");
  return [what, name, name_given] {
    // An empty name is refused, not read as "none given" (which lists everything).
    if (name_given->count() > 0 && name->empty())
      throw UsageError(fmt::format("list {} '': an empty name; leave it out to list every one", *what));
    if (*what == "faults" && !name->empty()) {
      if (!list_fault_fields(*name))
        throw UsageError(fmt::format("unknown fault type '{}' (known: {})", core::shown(*name),
                                     fmt::join(faults::type_names<faults::FaultSpec>(), ", ")));
      return kExitOk;
    }
    if (*what != "gains" && !name->empty()) throw UsageError("list " + *what + " takes no name");
    if (!name->empty())
      if (const std::string unknown = registered_controller()(*name); !unknown.empty()) throw UsageError(unknown);
    if (*what == "controllers") {
      list_controllers();
    } else if (*what == "gains") {
      if (!name->empty())
        list_gains(*name);
      else
        for (const auto& controller : core::controller_names()) list_gains(controller);
    } else if (*what == "faults") {
      list_faults();
    } else {
      for (const auto& s : faults::load_catalog(default_catalog_dir())) std::cout << s.name << "\t" << s.description << "\n";
    }
    return kExitOk;
  };
}

}  // namespace quadfault::cli
