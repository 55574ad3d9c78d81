#pragma once
// Variants whose alternatives carry their YAML name as kType (faults, references): the names, the
// alternative of a name, the name of a value.
// Internal (detail/): fault_spec.hpp and the readers.
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace quadfault::faults {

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

}  // namespace quadfault::faults
