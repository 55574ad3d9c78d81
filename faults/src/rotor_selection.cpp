#include "quadfault/faults/rotor_selection.hpp"

#include <string>

#include "quadfault/faults/invalid_field.hpp"

namespace quadfault::faults {

void validate_rotor_index(const std::optional<int>& rotor_index) {
  if (rotor_index && (*rotor_index < 0 || *rotor_index > 3))
    throw InvalidField("rotor_index", std::to_string(*rotor_index),
                       "must be 0..3 (rotor order of eq 1); omit it for all four");
}

}  // namespace quadfault::faults
