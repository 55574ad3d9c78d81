#pragma once
// Readers of the tables the suite writes, independent of the writers' code: RFC 4180 CSV and
// Markdown pipe tables. For tests that check a written file (or the README) cell by cell.
#include <gtest/gtest.h>

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace quadfault::testing {

using Rows = std::vector<std::map<std::string, std::string>>;

/// RFC 4180 reader (quoted cells, "" inside quotes), independent of the writer's code.
inline Rows parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> lines(1);
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      lines.back().push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      lines.back().push_back(cell);
      cell.clear();
      lines.emplace_back();
    } else {
      cell += c;
    }
  }
  lines.pop_back();  // after the final newline
  Rows rows;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    EXPECT_EQ(lines[r].size(), lines[0].size()) << "CSV line " << r;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < lines[0].size() && c < lines[r].size(); ++c) row[lines[0][c]] = lines[r][c];
    rows.push_back(row);
  }
  return rows;
}

/// The cells of the first Markdown table in `text`, line by line: the header first, the separator
/// (`| --- |` or `|---:|`) left out; one space of padding stripped on each side of a cell, `\|` read as `|`.
inline std::vector<std::vector<std::string>> markdown_table_lines(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind('|', 0) != 0) {
      if (!lines.empty()) break;
      continue;
    }
    if (line.find_first_not_of("|-: ") == std::string::npos) continue;  // the --- separator
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '|') {
        cell += '|';
        ++i;
      } else if (line[i] == '|') {
        cells.push_back(cell.substr(1, cell.size() - 2));  // strip the padding spaces
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    lines.push_back(cells);
  }
  return lines;
}

}  // namespace quadfault::testing
