#pragma once
// Scripted controllers for tests of the loop itself (rates, link, outcomes), not of control.
#include <array>
#include <cmath>
#include <limits>

#include "quadfault/core/controller.hpp"

namespace quadfault::plant::testing {

/// Sends a level command of thrust_N whose roll_rad carries the send time + 1 (a tag the fake
/// attitude controller ignores), so the vehicle side can tell which packet it holds.
/// Fails from fail_at_s on.
class ClockPositionController final : public core::PositionController {
 public:
  explicit ClockPositionController(double thrust_N, double fail_at_s = std::numeric_limits<double>::infinity())
      : thrust_N_(thrust_N), fail_at_s_(fail_at_s) {}
  std::string_view name() const noexcept override { return "clock"; }
  void reset(const core::PositionMeasurement&) noexcept override { t_s_ = 0.0; }
  bool step(const core::PositionMeasurement&, const core::Reference&, double dt_s,
            core::AttitudeCommand& cmd) noexcept override {
    if (t_s_ >= fail_at_s_ - 1e-9) return false;
    cmd = core::AttitudeCommand::from_euler(core::Vec3(t_s_ + 1.0, 0.0, 0.0), thrust_N_);
    t_s_ += dt_s;
    return true;
  }
  core::Vec3 disturbance_estimate_W_mps2() const noexcept override { return core::Vec3::Zero(); }

 private:
  double thrust_N_, fail_at_s_;
  double t_s_ = 0.0;
};

/// Holds fixed rotor speeds and records the tag (roll_rad) of the command it received at each call.
class RecordingAttitudeController final : public core::AttitudeController {
 public:
  static constexpr int kMaxCalls = 4096;
  explicit RecordingAttitudeController(const core::Vec4& speed_rpm) : speed_rpm_(speed_rpm) {}
  std::string_view name() const noexcept override { return "recording"; }
  void reset() noexcept override { calls_ = 0; }
  bool step(const core::AttitudeMeasurement&, const core::AttitudeCommand& cmd, double,
            core::RotorSpeedCommand& out) noexcept override {
    if (calls_ < kMaxCalls) tags_[static_cast<std::size_t>(calls_)] = cmd.euler_rad().x();
    ++calls_;
    out.speed_rpm = speed_rpm_;
    return true;
  }
  int calls() const { return calls_; }
  double tag(int call) const { return tags_[static_cast<std::size_t>(call)]; }

 private:
  core::Vec4 speed_rpm_;
  std::array<double, kMaxCalls> tags_{};
  int calls_ = 0;
};

/// Commands fixed rotor speeds and keeps every measurement it is given (at most kMax).
class MeasurementRecorder final : public core::AttitudeController {
 public:
  static constexpr int kMax = 2048;
  explicit MeasurementRecorder(const core::Vec4& speed_rpm) : speed_rpm_(speed_rpm) {}
  std::string_view name() const noexcept override { return "measurement-recorder"; }
  void reset() noexcept override { count_ = 0; }
  bool step(const core::AttitudeMeasurement& meas, const core::AttitudeCommand&, double,
            core::RotorSpeedCommand& out) noexcept override {
    if (count_ < kMax) seen_[static_cast<std::size_t>(count_++)] = meas;
    out.speed_rpm = speed_rpm_;
    return true;
  }
  int count() const { return count_; }
  const core::AttitudeMeasurement& at(int i) const { return seen_[static_cast<std::size_t>(i)]; }

 private:
  core::Vec4 speed_rpm_;
  std::array<core::AttitudeMeasurement, kMax> seen_{};
  int count_ = 0;
};

class IdlePosition final : public core::PositionController {
 public:
  std::string_view name() const noexcept override { return "idle"; }
  void reset(const core::PositionMeasurement&) noexcept override {}
  bool step(const core::PositionMeasurement&, const core::Reference&, double, core::AttitudeCommand&) noexcept override {
    return true;
  }
  core::Vec3 disturbance_estimate_W_mps2() const noexcept override { return core::Vec3::Zero(); }
};

}  // namespace quadfault::plant::testing
