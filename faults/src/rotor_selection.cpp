#include "quadfault/faults/detail/rotor_selection.hpp"

#include <string>

#include "quadfault/faults/fields.hpp"

namespace quadfault::faults {

void validate_rotor_index(const std::optional<int>& rotor_index) {
  if (rotor_index && (*rotor_index < 0 || *rotor_index > 3))
    throw InvalidParameter("rotor_index", std::to_string(*rotor_index),
                       "must be 0..3 (rotor order of eq 1); omit it for all four");
}

}  // namespace quadfault::faults
