#pragma once
// Piecewise-linear time series helpers behind metrics.cpp (internal to quadfault_reports).
// A series is sampled at increasing times t[k]; between samples it is linear in time.
#include <cstddef>
#include <optional>
#include <span>

namespace quadfault::reports::detail {

/// Index of the first sample with t[k] >= t0 (t.size() if none).
[[nodiscard]] std::size_t first_at_or_after(std::span<const double> t, double t0) noexcept;

/// Time after which |e| stays <= band up to sample to-1, searching samples [from, to): with j the
/// last sample there with |e[j]| > band, the interpolated crossing of the band edge in
/// (t[j], t[j+1]]; t[from] when no sample is outside. nullopt when sample to-1 is outside (or the
/// range is empty).
[[nodiscard]] std::optional<double> settle_instant(std::span<const double> t, std::span<const double> e,
                                                   std::size_t from, std::size_t to, double band) noexcept;

/// First time the series p reaches `level` (p >= level) in samples [from, to): linearly
/// interpolated from the previous sample when k > from, t[from] when p[from] already is there.
[[nodiscard]] std::optional<double> first_reaching(std::span<const double> t, std::span<const double> p,
                                                   std::size_t from, std::size_t to, double level) noexcept;

/// Time average of the piecewise-linear series f over [t0, t.back()] (trapezoid rule; the value at
/// t0 is interpolated). nullopt when the interval is empty or has zero length.
[[nodiscard]] std::optional<double> time_average(std::span<const double> t, std::span<const double> f,
                                                 double t0) noexcept;

}  // namespace quadfault::reports::detail
