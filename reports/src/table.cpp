#include "quadfault/reports/table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace quadfault::reports {
namespace {

bool looks_numeric(const std::string& cell) {
  return !cell.empty() && cell.find_first_not_of("+-0123456789.eE") == std::string::npos &&
         cell.find_first_of("0123456789") != std::string::npos;
}

/// A column is right-aligned when every non-empty cell in it is a number.
bool numeric_column(const Table& table, std::size_t column) {
  bool any = false;
  for (const auto& row : table.rows) {
    const std::string& cell = row[column];
    if (cell.empty()) continue;
    if (!looks_numeric(cell)) return false;
    any = true;
  }
  return any;
}

std::string markdown_cell(const std::string& cell) {
  std::string out;
  out.reserve(cell.size());
  for (const char c : cell) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n' || c == '\r') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string markdown_line(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& cell : cells) {
    line += ' ';
    line += markdown_cell(cell);
    line += " |";
  }
  line += '\n';
  return line;
}

std::string csv_cell(const std::string& cell) {
  if (cell.find_first_of(",\"\n\r") == std::string::npos) return cell;
  std::string out = "\"";
  for (const char c : cell) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void Table::add_row(std::vector<std::string> row) {
  if (row.size() != header.size())
    throw std::invalid_argument(fmt::format("Table row has {} cells, the header has {}", row.size(), header.size()));
  rows.push_back(std::move(row));
}

std::string to_markdown_or(const Table& table, std::string_view no_rows) {
  return table.rows.empty() ? std::string(no_rows) + "\n" : to_markdown(table);
}

std::string to_markdown(const Table& table) {
  std::string out = markdown_line(table.header);
  out += "|";
  for (std::size_t c = 0; c < table.header.size(); ++c) out += numeric_column(table, c) ? " ---: |" : " --- |";
  out += "\n";
  for (const auto& row : table.rows) out += markdown_line(row);
  return out;
}

std::string to_csv(const Table& table) {
  std::string out;
  const auto line = [&out](const std::vector<std::string>& cells) {
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c > 0) out += ',';
      out += csv_cell(cells[c]);
    }
    out += '\n';
  };
  line(table.header);
  std::for_each(table.rows.begin(), table.rows.end(), line);
  return out;
}

}  // namespace quadfault::reports
