#include "quadfault/faults/schedule.hpp"

#include <fmt/format.h>

#include "quadfault/faults/fields.hpp"

namespace quadfault::faults {

void Schedule::validate(double duration_s) const {
  require_non_negative("onset_s", onset_s);
  if (onset_s >= duration_s)
    throw InvalidParameter("onset_s", number_text(onset_s),
                       fmt::format("is not before the end of the flight (duration_s {}): the fault would never act",
                                   number_text(duration_s)));
  if (end_s) {
    require_finite("end_s", *end_s);
    if (!(*end_s > onset_s))
      throw InvalidParameter("end_s", number_text(*end_s),
                         fmt::format("must be after onset_s ({})", number_text(onset_s)));
  }
}

}  // namespace quadfault::faults
