#pragma once
// Which rotors a rotor failure acts on: one (rotor_index 0..3, eq 1's order) or, when omitted, all four.
// Internal (detail/): the rotor faults.
#include <cstddef>
#include <optional>

namespace quadfault::faults {

[[nodiscard]] inline bool selects_rotor(const std::optional<int>& rotor_index, std::size_t i) noexcept {
  return !rotor_index || static_cast<std::size_t>(*rotor_index) == i;
}

/// Throws InvalidParameter("rotor_index", ...) unless it is absent or 0..3.
void validate_rotor_index(const std::optional<int>& rotor_index);

}  // namespace quadfault::faults
