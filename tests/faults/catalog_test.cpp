// The catalog under faults/catalog/: every paper study present, every file parses and states its
// choices, and each gives a fresh, valid flight configuration.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "quadfault/faults/catalog.hpp"
#include "quadfault/faults/scenario_flight.hpp"

namespace quadfault::faults {
namespace {

TEST(Catalog, HasOneFilePerPaperStudyAndEveryFileParses) {
  const std::vector<Scenario> catalog = load_catalog(QUADFAULT_CATALOG_DIR);
  std::set<std::string> names;
  for (const Scenario& s : catalog) names.insert(s.name);
  const std::set<std::string> expected = {"fig7a", "fig7b", "fig7c", "fig8", "fig10a", "fig10b",
                                          "fig10c", "no-payload", "fig12", "fig14"};
  EXPECT_EQ(names, expected);
  for (const Scenario& s : catalog) {
    SCOPED_TRACE(s.name);
    ASSERT_TRUE(s.paper.has_value());
    EXPECT_TRUE(s.paper->results.count("dob"));
  }
}

TEST(Catalog, EveryFileStartsWithTheChoicesItMade) {
  for (const auto& file : list_catalog(QUADFAULT_CATALOG_DIR)) {
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# Paper", 0), 0u) << file;
  }
}

TEST(Catalog, EachScenarioGivesAValidFlightWithFreshPerturbations) {
  for (const Scenario& s : load_catalog(QUADFAULT_CATALOG_DIR)) {
    SCOPED_TRACE(s.name);
    const plant::FlightConfig a = make_flight_config(s);
    const plant::FlightConfig b = make_flight_config(s);
    EXPECT_NO_THROW(a.validate());
    EXPECT_EQ(a.duration_s, s.duration_s);
    EXPECT_EQ(a.seed, s.seed);
    EXPECT_EQ(a.vehicle_perturbations.size() + a.link_perturbations.size() + a.sensor_perturbations.size(),
              s.faults.size());
    for (std::size_t i = 0; i < a.vehicle_perturbations.size(); ++i)
      EXPECT_NE(a.vehicle_perturbations[i], b.vehicle_perturbations[i]);
    for (std::size_t i = 0; i < a.link_perturbations.size(); ++i)
      EXPECT_NE(a.link_perturbations[i], b.link_perturbations[i]);
  }
}

TEST(Catalog, AMissingDirectoryIsAnError) {
  EXPECT_THROW((void)list_catalog("/nonexistent/catalog"), ScenarioError);
}

}  // namespace
}  // namespace quadfault::faults
