// Issue 4: a corpus of malformed scenario files (tests/data/scenarios/malformed/), each rejected with
// the right location and key. Each file's first line states what it expects:
//   # expect: LINE:COLUMN KEY
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "quadfault/faults/catalog.hpp"
#include "quadfault/faults/scenario_parser.hpp"

namespace quadfault::faults {
namespace {

struct Expectation {
  int line = 0, column = 0;
  std::string key;
};

Expectation expectation_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string tag = "# expect: ";
  EXPECT_EQ(first.rfind(tag, 0), 0u) << file << " lacks its '# expect:' line";
  Expectation e;
  const std::string rest = first.substr(tag.size());
  const auto colon = rest.find(':'), space = rest.find(' ');
  e.line = std::stoi(rest.substr(0, colon));
  e.column = std::stoi(rest.substr(colon + 1, space - colon - 1));
  e.key = space == std::string::npos ? "" : rest.substr(space + 1);
  return e;
}

/// Parses file and checks the error against its first line.
void expect_rejected_as_stated(const std::filesystem::path& file) {
  SCOPED_TRACE(file.filename().string());
  const Expectation expected = expectation_of(file);
  try {
    (void)parse_scenario_file(file);
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    ASSERT_TRUE(e.position().has_value()) << e.what();
    EXPECT_EQ(e.position()->line, expected.line) << e.what();
    EXPECT_EQ(e.position()->column, expected.column) << e.what();
    EXPECT_EQ(e.key(), expected.key) << e.what();
    // An error of the whole file (no key: empty, broken YAML) is "file:line:column: reason".
    const std::string prefix = file.string() + ":" + std::to_string(expected.line) + ":" + std::to_string(expected.column) +
                               (expected.key.empty() ? ": " : ": key '" + expected.key + "': value '");
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

TEST(MalformedCorpus, EveryFileIsRejectedAtTheStatedLocationAndKey) {
  // From the source dir: tests/CMakeLists.txt's QUADFAULT_TEST_DATA_DIR resolves to the calling
  // folder's data/ (tests/faults/data), not tests/data.
  const std::filesystem::path dir = std::filesystem::path(QUADFAULT_SOURCE_DIR) / "tests" / "data" / "scenarios" / "malformed";
  const std::vector<std::filesystem::path> files = list_catalog(dir);
  EXPECT_GE(files.size(), 28u);
  for (const auto& file : files) expect_rejected_as_stated(file);
}

}  // namespace
}  // namespace quadfault::faults
