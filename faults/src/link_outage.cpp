#include "quadfault/faults/link_outage.hpp"

#include <limits>

namespace quadfault::faults {

LinkOutage::LinkOutage(const LinkOutageParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

}  // namespace quadfault::faults
