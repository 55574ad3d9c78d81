#pragma once
// Full link outage (the radio loses its connection): every packet sent from onset_s until end_s is
// lost, so the vehicle keeps executing the last command it received (the attitude loop holds it;
// packets already in the air at onset still land after their transport delay).
#include <string_view>

#include "quadfault/faults/schedule.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class LinkOutage;

struct LinkOutageParams {
  static constexpr std::string_view kType = "link_outage";
  static constexpr std::string_view kSummary = "every command packet sent in the window is lost; the vehicle keeps its last command";
  static constexpr std::string_view kExample = "{type: link_outage, onset_s: 2, end_s: 2.5}";
  using Perturbation = LinkOutage;  ///< what a flight makes of these parameters
  Schedule schedule;                ///< the window in which nothing gets through

  void validate(double duration_s) const { schedule.validate(duration_s); }
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
  }
};

class LinkOutage final : public plant::LinkPerturbation {
 public:
  explicit LinkOutage(const LinkOutageParams& params);
  double extra_delay_s(double /*send_time_s*/, std::mt19937_64& /*rng*/) noexcept override { return 0.0; }
  bool lost(double send_time_s, std::mt19937_64& /*rng*/) noexcept override { return params_.schedule.active(send_time_s); }

 private:
  LinkOutageParams params_;
};

}  // namespace quadfault::faults
