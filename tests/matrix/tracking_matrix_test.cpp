// The tracking matrix (issue 14): paired cells carry tracking metrics and the fault's own effect,
// round-trip through their cell files, and the seed aggregates follow their definitions.
#include <gtest/gtest.h>

#include "quadfault/matrix/cell_runner.hpp"
#include "quadfault/matrix/cells.hpp"
#include "quadfault/matrix/matrix_parser.hpp"
#include "quadfault/matrix/detail/tracking_outputs.hpp"

namespace fs = std::filesystem;
namespace qm = quadfault::matrix;

namespace {

const fs::path kMatrix = fs::path(QUADFAULT_SOURCE_DIR) / "reports" / "matrices" / "tracking.yaml";

const qm::Cell& cell_named(const std::vector<qm::Cell>& cells, const std::string& id) {
  for (const auto& c : cells)
    if (c.id == id) return c;
  throw std::runtime_error("no cell " + id);
}

}  // namespace

TEST(TrackingMatrix, PairedCellsCarryTheFaultsOwnEffect) {
  const qm::MatrixSpec spec = qm::parse_matrix_file(kMatrix, fs::path(QUADFAULT_SOURCE_DIR) / "faults" / "tracking");
  const std::vector<qm::Cell> cells = qm::expand(spec);
  ASSERT_EQ(cells.size(), 5u * 6u * 3u);  // studies x controllers (dob, bs, bs-hi, pid, se3, indi) x seeds
  const qm::CellRun run = qm::run_cell(cell_named(cells, "figure8-payload~bs~s1"), spec.digest);
  ASSERT_EQ(run.result.outcome, "completed") << run.result.message;
  ASSERT_TRUE(run.result.tracking.has_value());
  const auto& t = *run.result.tracking;
  // The 200 g payload sinks plain backstepping (about w / (c1p c2) = 1.8 / 10 m before the slow
  // integral catches up): it must move the flight off its fault-free path by centimetres at least.
  EXPECT_GT(*t.fault_peak_deviation_m.value(), 0.05);
  EXPECT_GT(*t.fault_delta_rmse_3d_m.value(), 0.0);
  EXPECT_GT(*t.rmse_after_fault_3d_m.value(), *t.rmse_3d_m.value());
  // A trajectory has no step: the step metrics are not applicable, not zero.
  EXPECT_EQ(run.result.metrics.sse_abs_pct.status(), quadfault::reports::MetricStatus::not_applicable);
  // The cell file round-trips the tracking metrics exactly.
  const qm::CellResult back = qm::cell_result_from_json(nlohmann::json::parse(qm::to_json(run.result).dump()));
  ASSERT_TRUE(back.tracking.has_value());
  for (const auto& column : quadfault::reports::kTrackingColumns) {
    EXPECT_EQ(((*back.tracking).*column.member).status(), (t.*column.member).status()) << column.key;
    EXPECT_EQ(((*back.tracking).*column.member).value(), (t.*column.member).value()) << column.key;
  }
  // Without a fault the paired flight is the same flight (deterministic): every delta is exactly 0.
  const qm::CellRun fast = qm::run_cell(cell_named(cells, "figure8-fast~dob~s2"), spec.digest);
  ASSERT_TRUE(fast.result.tracking.has_value());
  EXPECT_EQ(*fast.result.tracking->fault_delta_rmse_3d_m.value(), 0.0);
  EXPECT_EQ(*fast.result.tracking->fault_peak_deviation_m.value(), 0.0);
}

TEST(TrackingMatrix, SeedAggregatesFollowTheirDefinitions) {
  // {1, 2, 3, 4}: mean 2.5, population variance (2.25 + 0.25 + 0.25 + 2.25) / 4 = 1.25, worst 4,
  // CVaR 0.5 = mean of the worst 2 = 3.5. {1, 2, 3}: the worst ceil(3/2) = 2, (3 + 2) / 2 = 2.5.
  const qm::SeedAggregate a = qm::aggregate_seeds({2, 4, 1, 3});
  EXPECT_EQ(a.count, 4);
  EXPECT_DOUBLE_EQ(a.mean, 2.5);
  EXPECT_DOUBLE_EQ(a.std_dev, std::sqrt(1.25));
  EXPECT_EQ(a.worst, 4.0);
  EXPECT_DOUBLE_EQ(a.cvar_50, 3.5);
  EXPECT_DOUBLE_EQ(qm::aggregate_seeds({3, 1, 2}).cvar_50, 2.5);
  EXPECT_EQ(qm::aggregate_seeds({}).count, 0);
}
