#pragma once
// A metric's number in the metric tests.
#include <gtest/gtest.h>

#include <limits>

#include "quadfault/reports/metrics.hpp"

namespace quadfault::reports::testing {

/// The metric's value; a metric that is not ok fails the test (naming its status) and gives NaN.
inline double value(const Metric& m) {
  EXPECT_TRUE(m.ok()) << "status " << to_string(m.status());
  return m.value().value_or(std::numeric_limits<double>::quiet_NaN());
}

}  // namespace quadfault::reports::testing
