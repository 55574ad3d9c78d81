#include "quadfault/core/hover_reference.hpp"

namespace quadfault::core {

Reference HoverReference::at(double /*t_s*/) const noexcept {
  Reference r;
  r.pos_W_m = position_W_m_;
  r.yaw_rad = yaw_rad_;
  return r;
}

}  // namespace quadfault::core
