#include "series.hpp"

#include <algorithm>
#include <cmath>

namespace quadfault::reports::detail {

std::size_t first_at_or_after(std::span<const double> t, double t0) noexcept {
  return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), t0) - t.begin());
}

std::optional<double> settle_instant(std::span<const double> t, std::span<const double> e,
                                     std::size_t from, std::size_t to, double band) noexcept {
  to = std::min(to, t.size());
  if (from >= to || std::abs(e[to - 1]) > band) return std::nullopt;
  std::size_t k = to - 1;
  while (k > from && std::abs(e[k - 1]) <= band) --k;
  if (k == from) return t[from];
  // e[k-1] is outside, e[k] inside: the edge crossed is the one on e[k-1]'s side.
  const std::size_t j = k - 1;
  const double edge = std::copysign(band, e[j]);
  const double fraction = (edge - e[j]) / (e[k] - e[j]);
  return t[j] + fraction * (t[k] - t[j]);
}

std::optional<double> first_reaching(std::span<const double> t, std::span<const double> p,
                                     std::size_t from, std::size_t to, double level) noexcept {
  for (std::size_t k = from; k < to && k < t.size(); ++k) {
    if (p[k] < level) continue;
    if (k == from) return t[k];
    const double fraction = (level - p[k - 1]) / (p[k] - p[k - 1]);
    return t[k - 1] + fraction * (t[k] - t[k - 1]);
  }
  return std::nullopt;
}

std::optional<double> time_average(std::span<const double> t, std::span<const double> f,
                                   double t0) noexcept {
  const std::size_t n = t.size();
  if (n == 0 || !(t[n - 1] > t0)) return std::nullopt;
  std::size_t k = first_at_or_after(t, t0);
  double t_prev = t[k];
  double f_prev = f[k];
  if (k > 0 && t[k] > t0) {
    const double fraction = (t0 - t[k - 1]) / (t[k] - t[k - 1]);
    t_prev = t0;
    f_prev = f[k - 1] + fraction * (f[k] - f[k - 1]);
  } else {
    ++k;
  }
  double integral = 0.0;
  const double t_start = t_prev;
  for (; k < n; ++k) {
    integral += 0.5 * (f_prev + f[k]) * (t[k] - t_prev);
    t_prev = t[k];
    f_prev = f[k];
  }
  const double length = t_prev - t_start;
  if (!(length > 0.0)) return std::nullopt;
  return integral / length;
}

}  // namespace quadfault::reports::detail
