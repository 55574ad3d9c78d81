#pragma once
// Every fault type, as the parameters a scenario names (the "type:" key picks the alternative).
#include <string>
#include <variant>
#include <vector>

#include "quadfault/faults/fault_types.hpp"
#include "quadfault/plant/flight.hpp"

namespace quadfault::faults {

/// One fault of a scenario: the parameters of one registered type (the "type:" key picks the
/// alternative). A fault type registers with one line in faults/CMakeLists.txt
/// (QUADFAULT_FAULT_TYPES), which generates fault_types.hpp; the type itself is a parameter struct
/// with its YAML name (kType), a one-line summary of its physics (kSummary), a one-line YAML
/// example (kExample), its fields (visit), validate() and the perturbation a flight makes of it
/// (Perturbation, constructed from the struct).
using FaultSpec = FaultTypes;

/// The kType names of the alternatives of a variant, in order.
template <class Variant>
[[nodiscard]] std::vector<std::string> type_names() {
  return []<std::size_t... I>(std::index_sequence<I...>) {
    return std::vector<std::string>{std::string(std::variant_alternative_t<I, Variant>::kType)...};
  }(std::make_index_sequence<std::variant_size_v<Variant>>{});
}

/// Sets v to the default-constructed alternative whose kType is type; false if there is none.
template <class Variant>
[[nodiscard]] bool emplace_type(Variant& v, std::string_view type) {
  return []<std::size_t... I>(Variant& out, std::string_view t, std::index_sequence<I...>) {
    return ((std::variant_alternative_t<I, Variant>::kType == t
                 ? (out.template emplace<I>(), true)
                 : false) || ...);
  }(v, type, std::make_index_sequence<std::variant_size_v<Variant>>{});
}

/// The kType of the alternative v holds.
template <class Variant>
[[nodiscard]] std::string_view type_of(const Variant& v) {
  return std::visit([](const auto& alt) { return std::decay_t<decltype(alt)>::kType; }, v);
}

/// Adds spec's perturbation factory to the matching list of model.
void install(const FaultSpec& spec, plant::FlightModel& model);

}  // namespace quadfault::faults
