#pragma once
// Payload step (Fig 7a, Fig 10): a point mass attached to the vehicle at onset_s and, when end_s is
// given, removed then. The plant folds the attached masses into the body's mass, inertia and centre
// of mass (VehicleCondition::attached); this fault only says what is on board and when.
#include <string_view>

#include "quadfault/core/types.hpp"
#include "quadfault/faults/schedule.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class PayloadStep;

struct PayloadStepParams {
  static constexpr std::string_view kType = "payload_step";
  static constexpr std::string_view kSummary = "a point mass attached to the vehicle (mass, inertia and centre of mass change)";
  static constexpr std::string_view kExample = "{type: payload_step, onset_s: 3, end_s: 14, mass_kg: 0.2, offset_B_m: [0, 0, -0.05]}";
  using Perturbation = PayloadStep;  ///< what a flight makes of these parameters
  Schedule schedule;
  double mass_kg = 0.0;                         ///< payload mass, (0, 5] kg; the paper: 0.05, 0.1, 0.2
  core::Vec3 offset_B_m = core::Vec3::Zero();   ///< its centre of mass relative to the vehicle's, body frame, |.| <= 1 m

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.number("mass_kg", mass_kg, Need::required, {"kg", Range::left_open(0.0, 5.0), "payload mass"});
    v.vector("offset_B_m", offset_B_m, Need::optional, {"m", Range::closed(-1.0, 1.0), "payload centre of mass from the vehicle's, body frame (its length at most 1)"});
  }
};

class PayloadStep final : public plant::VehiclePerturbation {
 public:
  /// Throws InvalidParameter for invalid parameters.
  explicit PayloadStep(const PayloadStepParams& params);
  void apply(const plant::PerturbationContext& ctx, std::mt19937_64& rng,
             plant::VehicleCondition& condition) noexcept override;

 private:
  PayloadStepParams params_;
};

}  // namespace quadfault::faults
