#pragma once
// The Mann-Whitney U test of two samples of benchmark times, as Google Benchmark's tools/compare.py
// applies it (scipy.stats.mannwhitneyu, two-sided): bench_compare's verdict of whether a benchmark
// moved between two runs. tests/bench/mann_whitney_test.cpp checks it against scipy's values.
#include <vector>

namespace quadfault::bench {

/// The median of x (the mean of the middle two for an even count); x must not be empty.
[[nodiscard]] double median(std::vector<double> x);

/// The exact null distribution of U for samples of n1 and n2 distinct values: element u is the
/// number of the C(n1 + n2, n1) orders of the pooled values in which U = u (u = 0 .. n1 n2).
[[nodiscard]] std::vector<double> exact_u_counts(int n1, int n2);

/// The smallest two-sided p-value the exact test can give samples of n1 and n2 values (>= 1 each):
/// of the C(n1 + n2, n1) equally likely orders of the pooled values only one gives U = 0 (every x
/// below every y; exact_u_counts(n1, n2)[0] = 1), so p >= 2 / C(n1 + n2, n1), capped at 1. Ties
/// only merge orders, so no permutation test of these sizes goes lower: 1/3 for 2 vs 2, 0.2 for 2 vs
/// 3, 0.1 for 3 vs 3, 0.057 for 3 vs 4, 0.029 for 4 vs 4. Closed form, for any sizes.
[[nodiscard]] double smallest_p(int n1, int n2);

/// The two-sided p-value of the Mann-Whitney U test of x against y, as scipy's default method gives
/// it: exact (exact_u_counts) when one sample has at most 8 values and there are no ties, otherwise
/// the normal approximation with the tie correction of the variance and the continuity correction
/// (also, unlike scipy, for 8 against more than 312 values). 1 when the pooled values are all equal.
[[nodiscard]] double mann_whitney_p(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace quadfault::bench
