#include "quadfault/faults/burst_loss.hpp"

#include <fmt/format.h>

#include <limits>

#include "quadfault/faults/detail/field_checks.hpp"

namespace quadfault::faults {

void BurstLossParams::validate(double duration_s) const {
  schedule.validate(duration_s);
  require_documented_fields(*this);
  const double shortest = loss_rate / (1.0 - loss_rate);
  if (mean_burst_packets < shortest)
    throw InvalidParameter("mean_burst_packets", number_text(mean_burst_packets),
                       fmt::format("must be >= loss_rate / (1 - loss_rate) = {:.6g} for loss_rate {} (else P(Good -> Bad) > 1)",
                                   shortest, number_text(loss_rate)));
}

BurstLoss::BurstLoss(const BurstLossParams& params) : params_(params) {
  params_.validate(std::numeric_limits<double>::infinity());
}

bool BurstLoss::lost(double send_time_s, std::mt19937_64& rng) noexcept {
  if (!params_.schedule.active(send_time_s)) return false;
  const double u = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
  bad_ = bad_ ? !(u < params_.p_bad_to_good()) : u < params_.p_good_to_bad();
  return bad_;
}

}  // namespace quadfault::faults
