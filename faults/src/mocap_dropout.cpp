#include "quadfault/faults/mocap_dropout.hpp"

#include <limits>

namespace quadfault::faults {

MocapDropout::MocapDropout(const MocapDropoutParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

void MocapDropout::perturb(double /*t_s*/, std::mt19937_64& /*rng*/, core::Vec3& /*pos_W_m*/,
                           core::Vec3& /*euler_rad*/) noexcept {}  // a sample that arrives is untouched

}  // namespace quadfault::faults
