// The catalog under faults/catalog/: every paper study present, every file parses and states its
// choices, and each gives a valid flight model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <utility>
#include <variant>
#include <vector>

#include "paper_catalog.hpp"
#include "quadfault/faults/catalog.hpp"
#include "quadfault/faults/field_listing.hpp"
#include "quadfault/faults/scenario_flight.hpp"

namespace quadfault::faults {
namespace {

TEST(Catalog, HasOneFilePerPaperStudyAndEveryFileParses) {
  const std::vector<Scenario> catalog = load_catalog(QUADFAULT_CATALOG_DIR);
  ASSERT_EQ(catalog.size(), testing::kPaperStudies);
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
  const std::vector<std::filesystem::path> files = list_catalog(QUADFAULT_CATALOG_DIR);
  ASSERT_EQ(files.size(), testing::kPaperStudies);
  for (const auto& file : files) {
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("# Paper", 0), 0u) << file;
  }
}

TEST(Catalog, EachScenarioGivesAValidFlightWithOnePerturbationPerFault) {
  const std::vector<Scenario> catalog = load_catalog(QUADFAULT_CATALOG_DIR);
  ASSERT_EQ(catalog.size(), testing::kPaperStudies);
  for (const Scenario& s : catalog) {
    SCOPED_TRACE(s.name);
    const plant::FlightModel model = make_flight_model(s);
    EXPECT_NO_THROW(model.validate());
    EXPECT_EQ(model.duration_s, s.duration_s);
    EXPECT_EQ(model.seed, s.seed);
    // Each fault lands in the factory list of the plant interface it acts through.
    std::size_t link = 0, sensor = 0;
    for (const FaultSpec& f : s.faults) {
      link += std::holds_alternative<DelayJitterParams>(f);
      sensor += std::holds_alternative<SensorNoiseParams>(f);
    }
    EXPECT_EQ(model.link_faults.size(), link);
    EXPECT_EQ(model.sensor_faults.size(), sensor);
    EXPECT_EQ(model.vehicle_faults.size(), s.faults.size() - link - sensor);
  }
}

/// Every registered fault type (kType) with the fields it reads, in registration order.
std::vector<std::pair<std::string, std::vector<ListedField>>> every_fault_type() {
  std::vector<std::pair<std::string, std::vector<ListedField>>> types;
  [&]<std::size_t... I>(std::index_sequence<I...>) {
    (types.emplace_back(std::string(std::variant_alternative_t<I, FaultSpec>::kType),
                        listed_fields<std::variant_alternative_t<I, FaultSpec>>()),
     ...);
  }(std::make_index_sequence<std::variant_size_v<FaultSpec>>{});
  return types;
}

/// A field's YAML key without the sections above it ("turbulence.intensity_mps" -> "intensity_mps").
std::string leaf_key(const ListedField& f) { return f.key.substr(f.key.rfind('.') + 1); }

std::string source_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The text of a fault's entry in the catalog README's format: from "{type: TYPE," to its closing
/// brace (entries span lines and nest a {...}); empty when there is none.
std::string format_entry(const std::string& readme, const std::string& type) {
  const std::size_t begin = readme.find("{type: " + type + ",");
  if (begin == std::string::npos) return "";
  int depth = 0;
  for (std::size_t i = begin; i < readme.size(); ++i) {
    depth += readme[i] == '{' ? 1 : readme[i] == '}' ? -1 : 0;
    if (depth == 0) return readme.substr(begin, i + 1 - begin);
  }
  return "";
}

TEST(Catalog, TheFormatDocumentsEveryRegisteredFaultTypeAndField) {
  // README.md beside the catalog documents the format: each registered type has its entry there,
  // naming every field the type reads (end_s, which every fault has, is said once above them).
  const std::string readme = source_text(std::string(QUADFAULT_CATALOG_DIR) + "/README.md");
  ASSERT_FALSE(readme.empty());
  for (const auto& [type, fields] : every_fault_type()) {
    const std::string entry = format_entry(readme, type);
    EXPECT_FALSE(entry.empty()) << type << " is not in faults/catalog/README.md";
    for (const ListedField& f : fields) {
      if (leaf_key(f) == "end_s") continue;
      EXPECT_NE(entry.find(leaf_key(f)), std::string::npos) << type << "." << f.key << " is not in its entry: " << entry;
    }
  }
}

TEST(Catalog, TheFuzzDictionaryHoldsEveryFaultTypeAndKey) {
  // The scenario fuzz target (tests/fuzz) mutates with these words: a type or key missing from
  // its dictionary is reached only by chance.
  const std::string dict = source_text(std::string(QUADFAULT_SOURCE_DIR) + "/tests/fuzz/scenario.dict");
  ASSERT_FALSE(dict.empty());
  for (const auto& [type, fields] : every_fault_type()) {
    EXPECT_NE(dict.find("\n\"" + type + "\"\n"), std::string::npos) << type << " is not in tests/fuzz/scenario.dict";
    for (const ListedField& f : fields)
      EXPECT_NE(dict.find("\n\"" + leaf_key(f) + ":\"\n"), std::string::npos)
          << type << "." << f.key << ": \"" << leaf_key(f) << ":\" is not in tests/fuzz/scenario.dict";
  }
}

// `quadfault list faults TYPE` shows each field's unit and meaning: every registered type gives
// both for every field (a dimensionless one says "-"). Only numbers and vectors have their range
// checked by the readers, so only they may state one (another kind's would be listed, unchecked).
TEST(Catalog, EveryFaultFieldHasAUnitAndAMeaning) {
  for (const auto& [type, fields] : every_fault_type())
    for (const ListedField& f : fields) {
      EXPECT_FALSE(f.doc.unit.empty()) << type << "." << f.key << " has no unit";
      EXPECT_FALSE(f.doc.meaning.empty()) << type << "." << f.key << " has no meaning";
      const bool range_checked = f.kind.rfind("number", 0) == 0 || f.kind.rfind("vector", 0) == 0;
      if (range_checked) continue;
      EXPECT_EQ(f.doc.range.rule(), "") << type << "." << f.key << " (" << f.kind << ") states a range nothing checks";
    }
}

TEST(Catalog, AMissingDirectoryIsAnError) {
  EXPECT_THROW((void)list_catalog("/nonexistent/catalog"), ScenarioError);
}

}  // namespace
}  // namespace quadfault::faults
