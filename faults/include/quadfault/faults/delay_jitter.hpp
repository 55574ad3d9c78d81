#pragma once
// Jittered radio-link delay (section 5.1.2: the command-to-response delay is about 0.06 s and "not
// fixed", Fig 6b). Each packet sent while scheduled gets an extra transport delay on top of the
// nominal LoopRates::link_delay_s, drawn from a bounded distribution on [0, max_extra_s] with mean
// mean_extra_s: extra = max_extra_s B, B ~ Beta(2 p, 2 (1 - p)), p = mean_extra_s / max_extra_s
// (uniform when the mean is the midpoint). Optionally a packet is lost with loss_probability.
// Order is the plant's job: a packet that would overtake a newer one's arrival is held back to
// arrive with it (arrival = max(send + delay, previous arrival)), so the vehicle never sees an older
// command after a newer one.
#include <string_view>

#include "quadfault/faults/schedule.hpp"
#include "quadfault/plant/perturbation.hpp"

namespace quadfault::faults {

class DelayJitter;

struct DelayJitterParams {
  static constexpr std::string_view kType = "delay_jitter";
  static constexpr std::string_view kSummary = "extra random delay (and loss) of the radio link packets on top of the nominal delay";
  static constexpr std::string_view kExample = "{type: delay_jitter, onset_s: 0, mean_extra_s: 0.01, max_extra_s: 0.02, loss_probability: 0.05}";
  using Perturbation = DelayJitter;  ///< what a flight makes of these parameters
  Schedule schedule;
  double mean_extra_s = 0.0;        ///< mean extra delay, in (0, max_extra_s)
  double max_extra_s = 0.0;         ///< bound of the extra delay, (0, 1] s
  double loss_probability = 0.0;    ///< probability a packet is lost, [0, 1)

  void validate(double duration_s) const;
  template <class V>
  void visit(V& v) {
    schedule.visit(v);
    v.number("mean_extra_s", mean_extra_s, Need::required, {"s", Range::any(), "mean extra delay of a packet, in (0, max_extra_s)"});
    v.number("max_extra_s", max_extra_s, Need::required, {"s", Range::any(), "bound of the extra delay, in (0, 1]"});
    v.number("loss_probability", loss_probability, Need::optional, {"-", Range::right_open(0, 1), "probability that a packet is lost"});
  }
};

class DelayJitter final : public plant::LinkPerturbation {
 public:
  explicit DelayJitter(const DelayJitterParams& params);
  double extra_delay_s(double send_time_s, std::mt19937_64& rng) noexcept override;
  [[nodiscard]] double max_extra_delay_s() const noexcept override { return params_.max_extra_s; }
  bool lost(double send_time_s, std::mt19937_64& rng) noexcept override;

 private:
  DelayJitterParams params_;
  double alpha_, beta_;   ///< Beta shape parameters
};

}  // namespace quadfault::faults
