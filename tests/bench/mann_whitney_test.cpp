// The Mann-Whitney U test of bench_compare (bench/mann_whitney.hpp) against values derived by hand
// below and checked with scipy 1.10.1 (Debian's python3-scipy): scipy.stats.mannwhitneyu(x, y,
// alternative='two-sided', method='exact' or 'asymptotic', use_continuity=True), the function
// Google Benchmark's compare.py calls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "mann_whitney.hpp"

namespace quadfault::bench {
namespace {

TEST(MannWhitney, ExactDistributionsCountEveryOrderOnce) {
  // Sizes (2, 2): the C(4, 2) = 6 orders of x x y y give U = 0 (xxyy), 1 (xyxy), 2 (xyyx, yxxy),
  // 3 (yxyx), 4 (yyxx).
  EXPECT_EQ(exact_u_counts(2, 2), (std::vector<double>{1, 1, 2, 1, 1}));
  // (1, 3): the one x below 0..3 of the y's, once each.
  EXPECT_EQ(exact_u_counts(1, 3), (std::vector<double>{1, 1, 1, 1}));
  // (3, 3) and (3, 4), by enumerating the C(6, 3) = 20 and C(7, 3) = 35 orders.
  EXPECT_EQ(exact_u_counts(3, 3), (std::vector<double>{1, 1, 2, 3, 3, 3, 3, 2, 1, 1}));
  EXPECT_EQ(exact_u_counts(3, 4), (std::vector<double>{1, 1, 2, 3, 4, 4, 5, 4, 4, 3, 2, 1, 1}));
  // (5, 5): C(10, 5) = 252 orders, symmetric about U = 12.5.
  const std::vector<double> c = exact_u_counts(5, 5);
  ASSERT_EQ(c.size(), 26u);
  EXPECT_EQ(std::accumulate(c.begin(), c.end(), 0.0), 252.0);
  for (std::size_t u = 0; u < c.size(); ++u) EXPECT_EQ(c[u], c[c.size() - 1 - u]) << "U = " << u;
}

TEST(MannWhitney, SmallestPIsTheExactTestsMostExtremeOrder) {
  // From the exact distribution itself: the two most extreme orders (U = 0 and U = n1 n2, one each)
  // out of all, and the p of two samples entirely apart, for every size up to 8.
  for (int n1 = 1; n1 <= 8; ++n1)
    for (int n2 = 1; n2 <= 8; ++n2) {
      const std::vector<double> c = exact_u_counts(n1, n2);
      const double orders = std::accumulate(c.begin(), c.end(), 0.0);
      EXPECT_DOUBLE_EQ(smallest_p(n1, n2), std::min(1.0, 2.0 * c.front() / orders)) << n1 << " vs " << n2;
      std::vector<double> x(static_cast<std::size_t>(n1)), y(static_cast<std::size_t>(n2));
      std::iota(x.begin(), x.end(), 0.0);
      std::iota(y.begin(), y.end(), static_cast<double>(n1));
      EXPECT_DOUBLE_EQ(smallest_p(n1, n2), mann_whitney_p(x, y)) << n1 << " vs " << n2;
    }
  // By hand, 2 / C(n1 + n2, n1): C(4, 2) = 6, C(5, 2) = 10, C(6, 3) = 20, C(7, 3) = 35, C(8, 4) = 70;
  // 1 vs 1 has two orders, p = 1. At alpha = 0.05, 3 vs 4 cannot tell (0.057) and 4 vs 4 can (0.029).
  EXPECT_DOUBLE_EQ(smallest_p(2, 2), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(smallest_p(2, 3), 0.2);
  EXPECT_DOUBLE_EQ(smallest_p(3, 3), 0.1);
  EXPECT_DOUBLE_EQ(smallest_p(3, 4), 2.0 / 35.0);
  EXPECT_DOUBLE_EQ(smallest_p(4, 4), 2.0 / 70.0);
  EXPECT_DOUBLE_EQ(smallest_p(1, 1), 1.0);
  // Sizes the normal approximation serves: C(2000, 1000), about 2e600, overflows a double; p is 0.
  EXPECT_EQ(smallest_p(1000, 1000), 0.0);
}

TEST(MannWhitney, ExactPValuesOfSmallSamples) {
  // 5 against 5 entirely below: U = 0, one order of 252 as extreme on each side, p = 2 / 252
  // (the 0.0079 of a benchmark that moved in every repetition).
  EXPECT_DOUBLE_EQ(mann_whitney_p({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10}), 2.0 / 252.0);
  // One pair swapped: U = 1, orders with U <= 1: 2, p = 4 / 252 (scipy 0.015873).
  EXPECT_DOUBLE_EQ(mann_whitney_p({1, 2, 3, 4, 6}, {5, 7, 8, 9, 10}), 4.0 / 252.0);
  // Interleaved: U = 10, P(U <= 10) = 1+1+2+3+5+7+9+11+14+16+18 = 87 of 252, p = 174 / 252
  // (scipy 0.690476).
  EXPECT_DOUBLE_EQ(mann_whitney_p({1, 3, 5, 7, 9}, {2, 4, 6, 8, 10}), 174.0 / 252.0);
  // Sizes 3 and 4: U = 2 ({5} above {3, 4}); P(U <= 2) = 1+1+2 = 4 of 35, p = 8 / 35 (scipy 0.228571).
  EXPECT_DOUBLE_EQ(mann_whitney_p({1, 2, 5}, {3, 4, 6, 7}), 8.0 / 35.0);
  // U at its mean n1 n2 / 2: p = 1.
  EXPECT_DOUBLE_EQ(mann_whitney_p({0.5, 2.5, 4.5}, {1, 2, 3, 4}), 1.0);
  // Two-sided: the order of the samples does not matter.
  EXPECT_DOUBLE_EQ(mann_whitney_p({6, 7, 8, 9, 10}, {1, 2, 3, 4, 5}), 2.0 / 252.0);
}

TEST(MannWhitney, NormalApproximationWithTies) {
  // x = {1, 2, 2, 3}, y = {2, 3, 3, 4}. Mid-ranks: 1 -> 1; the three 2s -> 3; the three 3s -> 6; 4 -> 8.
  // Rank sum of x 1 + 3 + 3 + 6 = 13, U = 13 - 4 * 5 / 2 = 3, mean 8. Ties: 2 (3^3 - 3) = 48,
  // var = 16 / 12 (9 - 48 / 56) = 10.857143; z = (|3 - 8| - 0.5) / sqrt(var) = 1.365700;
  // p = erfc(z / sqrt 2) = 0.172034 (scipy asymptotic 0.1720337089).
  const double var = 16.0 / 12.0 * (9.0 - 48.0 / 56.0);
  const double p = std::erfc(4.5 / std::sqrt(var) / std::sqrt(2.0));
  EXPECT_NEAR(p, 0.1720337089218229, 1e-15);  // the hand formula is scipy's
  EXPECT_DOUBLE_EQ(mann_whitney_p({1, 2, 2, 3}, {2, 3, 3, 4}), p);
  // scipy asymptotic for {10, 10, 11, 12, 12} against {12, 13, 13, 14, 15}: 0.019243565799074828.
  EXPECT_NEAR(mann_whitney_p({10, 10, 11, 12, 12}, {12, 13, 13, 14, 15}), 0.019243565799074828, 1e-15);
}

TEST(MannWhitney, ExactOnlyWhileASampleHasAtMostEightValues) {
  // scipy's default method (compare.py's): 9 against 9, no ties, x = 0..8, y = x + 3.5: U = 15
  // (each x above the y's at least 3.5 below it: 5 + 4 + ... + 1), asymptotic p = 0.0272753837615853
  // (exact would be 0.024434389140271493).
  std::vector<double> x9, y9;
  for (int i = 0; i < 9; ++i) {
    x9.push_back(i);
    y9.push_back(i + 3.5);
  }
  EXPECT_NEAR(mann_whitney_p(x9, y9), 0.0272753837615853, 1e-15);
  // 5 against 20, no ties, x = 0..4, y = 1.5 + 0..19: U = 6 (2, 3, 4 above 1, 2, 3 of the y's);
  // exact, p = 0.0010916619612271786 (asymptotic
  // would be 0.003124228096371357).
  std::vector<double> x5, y20;
  for (int i = 0; i < 5; ++i) x5.push_back(i);
  for (int i = 0; i < 20; ++i) y20.push_back(i + 1.5);
  EXPECT_NEAR(mann_whitney_p(x5, y20), 0.0010916619612271786, 1e-17);
}

TEST(MannWhitney, LargeSamplesUseTheNormalApproximation) {
  // 60 against 60 (n1 n2 = 3600 > 2500): x = 0..59, y = x + 20.5, no ties; U = 780. scipy:
  // asymptotic 8.747567722893498e-08 (exact would be 2.8357974783560163e-08).
  std::vector<double> x, y;
  for (int i = 0; i < 60; ++i) {
    x.push_back(i);
    y.push_back(i + 20.5);
  }
  EXPECT_NEAR(mann_whitney_p(x, y) / 8.747567722893498e-08, 1.0, 1e-12);
}

TEST(MannWhitney, AllValuesEqualGiveOne) {
  // Every pooled value tied: the variance is 0 (9 - (8^3 - 8) / 56 = 0 for 4 + 4); no evidence of a move.
  EXPECT_EQ(mann_whitney_p({5, 5, 5, 5}, {5, 5, 5, 5}), 1.0);
}

TEST(MannWhitney, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median({3, 1, 2}), 2.0);
  EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(median({7}), 7.0);
}

}  // namespace
}  // namespace quadfault::bench
