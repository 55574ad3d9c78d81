// The paper matrix and the robustness sweeps against outputs recorded from main at fb696d5 (before
// the open controller API and the refactors of issues 10 and 12), which promise not to move the
// paper's numbers. Runs the installed CLI end to end (`quadfault matrix run`) and compares, for
// every recorded cell: outcome, end time, sample count, every metric's status and exact value, and
// every recorded trace column (FNV-1a 64 of its text; a column is compared under its recorded name,
// and only a recorded name the new trace no longer has may be found by its hash, on a new column no
// other recorded name takes: a renamed or added column does not count as a change, any changed
// number does). Cells added since (new controllers) are not compared.
// Re-recording (tests/golden/record_golden.py) is only for a change an issue asks for, explained in
// the commit that does it.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string fnv1a64_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char b : text) h = (h ^ b) * 0x100000001b3ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(line);
  while (std::getline(in, part, sep)) parts.push_back(part);
  return parts;
}

/// Trace column name -> FNV-1a 64 of its cells joined by '\n' (as record_golden.py computes it).
std::map<std::string, std::string> column_hashes(const fs::path& trace) {
  std::istringstream in(read_file(trace));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line, ',');
  std::vector<std::string> joined(header.size());
  bool first = true;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line, ',');
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) joined[i] += (first ? "" : "\n") + cells[i];
    first = false;
  }
  std::map<std::string, std::string> hashes;
  for (std::size_t i = 0; i < header.size(); ++i) hashes[header[i]] = fnv1a64_hex(joined[i]);
  return hashes;
}

/// The number a metric's JSON value or a golden text field holds, "-" for none.
std::string number_text(const nlohmann::json& value) {
  if (value.is_null()) return "-";
  std::ostringstream s;
  s.precision(17);
  s << value.get<double>();
  return s.str();
}

std::string number_text(const std::string& golden) {
  if (golden == "-") return golden;
  return number_text(nlohmann::json(std::strtod(golden.c_str(), nullptr)));
}

void expect_matches_golden(const std::string& matrix) {
  // The process id keeps concurrent runs (other build trees) out of each other's files.
  const fs::path out = fs::temp_directory_path() / ("quadfault-golden-" + matrix + "-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command = std::string("\"") + QUADFAULT_CLI + "\" matrix run \"" + QUADFAULT_SOURCE_DIR +
                              "/reports/matrices/" + matrix + ".yaml\" --out \"" + out.string() +
                              "\" --no-resume -j 2 > \"" + out.string() + ".log\" 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command << "\n" << read_file(out.string() + ".log");

  const std::vector<std::string> golden =
      split(read_file(fs::path(QUADFAULT_TEST_DATA_DIR) / "golden" / (matrix + ".golden")), '\n');
  // Per cell, the column names the golden file records: a new column under one of these names is
  // that column, never another recorded column's rename.
  std::map<std::string, std::set<std::string>> recorded_columns;
  for (const std::string& line : golden)
    if (const std::vector<std::string> f = split(line, ' '); f.size() == 4 && f[1] == "column")
      recorded_columns[f[0]].insert(f[2]);

  std::string loaded_id;
  nlohmann::json cell;
  std::map<std::string, std::string> columns;
  std::set<std::string> renamed_to;  ///< new columns already taken by a renamed recorded column
  int facts = 0;
  for (const std::string& line : golden) {
    const std::vector<std::string> f = split(line, ' ');
    ASSERT_GE(f.size(), 3u) << line;
    const std::string& id = f[0];
    if (id != loaded_id) {
      const fs::path json_path = out / "cells" / (id + ".json");
      ASSERT_TRUE(fs::exists(json_path)) << "recorded cell " << id << " is missing";
      cell = nlohmann::json::parse(read_file(json_path));
      const fs::path trace = out / "cells" / (id + ".trace.csv");
      columns = fs::exists(trace) ? column_hashes(trace) : std::map<std::string, std::string>{};
      renamed_to.clear();
      loaded_id = id;
    }
    ++facts;
    if (f[1] == "outcome") {
      EXPECT_EQ(cell.at("outcome").get<std::string>(), f[2]) << id;
    } else if (f[1] == "end_time_s") {
      EXPECT_EQ(number_text(cell.at("end_time_s")), number_text(f[2])) << id;
    } else if (f[1] == "sample_count") {
      EXPECT_EQ(std::to_string(cell.at("sample_count").get<long long>()), f[2]) << id;
    } else if (f[1] == "metric") {
      ASSERT_EQ(f.size(), 5u) << line;
      const nlohmann::json& m = cell.at("metrics").at(f[2]);
      EXPECT_EQ(m.at("status").get<std::string>(), f[3]) << id << " " << f[2];
      EXPECT_EQ(m.contains("value") ? number_text(m.at("value")) : "-", number_text(f[4])) << id << " " << f[2];
    } else if (f[1] == "column") {
      ASSERT_EQ(f.size(), 4u) << line;
      if (columns.contains(f[2])) {
        EXPECT_EQ(columns.at(f[2]), f[3]) << id << ": trace column " << f[2] << " changed";
      } else {
        // Renamed: a new column with the recorded text, not recorded itself, not taken by another.
        const std::set<std::string>& recorded = recorded_columns.at(id);
        bool found = false;
        for (const auto& [name, hash] : columns) {
          if (found || hash != f[3] || recorded.contains(name) || renamed_to.contains(name)) continue;
          renamed_to.insert(name);
          found = true;
        }
        EXPECT_TRUE(found) << id << ": trace column " << f[2] << " is gone or changed";
      }
    } else {
      FAIL() << "unknown golden fact: " << line;
    }
  }
  EXPECT_GT(facts, 1000) << "the golden file is truncated";
  fs::remove_all(out);
}

TEST(GoldenMatrix, PaperMatrixMatchesRecordedOutputs) { expect_matches_golden("paper"); }
TEST(GoldenMatrix, RobustnessSweepsMatchRecordedOutputs) { expect_matches_golden("robustness"); }

}  // namespace
