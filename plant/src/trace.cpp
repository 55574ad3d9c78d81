#include "quadfault/plant/trace.hpp"

namespace quadfault::plant {

std::string_view to_string(FlightOutcome outcome) noexcept {
  switch (outcome) {
    case FlightOutcome::completed: return "completed";
    case FlightOutcome::diverged: return "diverged";
    case FlightOutcome::controller_failed: return "controller_failed";
    case FlightOutcome::crashed: return "crashed";
    case FlightOutcome::error: return "error";
  }
  return "unknown";
}

}  // namespace quadfault::plant
