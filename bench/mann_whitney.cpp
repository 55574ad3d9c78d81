#include "mann_whitney.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace quadfault::bench {

double median(std::vector<double> x) {
  std::sort(x.begin(), x.end());
  const std::size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

// By the recurrence c(n1, n2, u) = c(n1 - 1, n2, u - n2) + c(n1, n2 - 1, u): the largest of the
// pooled values is either one of x's (it then exceeds all n2 of y's) or one of y's.
std::vector<double> exact_u_counts(int n1, int n2) {
  // table[a][b] is the distribution for sizes (a, b); built up in b for each a.
  std::vector<std::vector<std::vector<double>>> t(static_cast<std::size_t>(n1 + 1),
                                                  std::vector<std::vector<double>>(static_cast<std::size_t>(n2 + 1)));
  for (int a = 0; a <= n1; ++a)
    for (int b = 0; b <= n2; ++b) {
      auto& d = t[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
      d.assign(static_cast<std::size_t>(a * b + 1), 0.0);
      if (a == 0 || b == 0) { d[0] = 1.0; continue; }
      const auto& left = t[static_cast<std::size_t>(a - 1)][static_cast<std::size_t>(b)];
      const auto& down = t[static_cast<std::size_t>(a)][static_cast<std::size_t>(b - 1)];
      for (std::size_t u = 0; u < d.size(); ++u) {
        if (u >= static_cast<std::size_t>(b) && u - static_cast<std::size_t>(b) < left.size()) d[u] += left[u - static_cast<std::size_t>(b)];
        if (u < down.size()) d[u] += down[u];
      }
    }
  return t[static_cast<std::size_t>(n1)][static_cast<std::size_t>(n2)];
}

double smallest_p(int n1, int n2) {
  // C(n1 + n2, n1) as the product of (n2 + i) / i for i = 1 .. n1 (exact in double while it is below
  // 2^53; far beyond that p is 0 to any alpha); inf for very large samples gives 0.
  double orders = 1.0;
  for (int i = 1; i <= n1; ++i) orders = orders * (n2 + i) / i;
  return std::min(1.0, 2.0 / orders);
}

double mann_whitney_p(const std::vector<double>& x, const std::vector<double>& y) {
  const int n1 = static_cast<int>(x.size()), n2 = static_cast<int>(y.size());
  std::vector<std::pair<double, int>> all;
  for (double v : x) all.push_back({v, 0});
  for (double v : y) all.push_back({v, 1});
  std::sort(all.begin(), all.end());
  // Mid-ranks; tie term sum (t^3 - t).
  double rank_sum_x = 0.0, ties = 0.0;
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].first == all[i].first) ++j;
    const double mid = 0.5 * static_cast<double>(i + j + 1);
    for (std::size_t k = i; k < j; ++k) rank_sum_x += all[k].second == 0 ? mid : 0.0;
    const double t = static_cast<double>(j - i);
    ties += t * t * t - t;
    i = j;
  }
  const double U = rank_sum_x - n1 * (n1 + 1) / 2.0;
  const double mean = n1 * n2 / 2.0;
  // scipy's choice (_mwu_choose_method, the default compare.py gets): exact when a sample has at most
  // 8 values and nothing is tied, else the normal approximation; and the normal approximation beyond
  // n1 n2 = 2500 (8 against more than 312), where exact_u_counts' table would grow large.
  if (ties == 0.0 && (n1 <= 8 || n2 <= 8) && n1 * n2 <= 2500) {
    const std::vector<double> counts = exact_u_counts(n1, n2);
    double total = 0.0, tail = 0.0;
    const double u_low = std::min(U, n1 * n2 - U);
    for (std::size_t u = 0; u < counts.size(); ++u) {
      total += counts[u];
      if (static_cast<double>(u) <= u_low) tail += counts[u];
    }
    return std::min(1.0, 2.0 * tail / total);
  }
  const double n = n1 + n2;
  const double var = n1 * n2 / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
  if (var <= 0.0) return 1.0;
  const double z = (std::abs(U - mean) - 0.5) / std::sqrt(var);
  return std::erfc(std::max(z, 0.0) / std::sqrt(2.0));
}

}  // namespace quadfault::bench
