#pragma once
// A table of pre-formatted cells, rendered as Markdown (people) or CSV (machines). Every report
// table goes through these two writers, so a matrix runner can add its own key columns (severity,
// seed, ...) in front of the metric columns of metric_columns.hpp and render them the same way.
#include <string>
#include <string_view>
#include <vector>

namespace quadfault::reports {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each row has header.size() cells
  /// Appends a row; throws std::invalid_argument if its size differs from the header's.
  void add_row(std::vector<std::string> row);
};

/// GitHub-flavoured Markdown: a header row, a separator row ("---" per column, numeric-looking
/// columns right-aligned "---:") and one line per row, "| a | b |", '|' in cells escaped as "\|",
/// newlines replaced by spaces. Ends with a newline.
[[nodiscard]] std::string to_markdown(const Table& table);
/// to_markdown, or `no_rows` and a newline when the table has no rows: a header alone reads as a
/// table someone forgot to fill, the sentence says why it is empty.
[[nodiscard]] std::string to_markdown_or(const Table& table, std::string_view no_rows);

/// RFC 4180 CSV: comma separated, "\n" line ends, a cell quoted (with "" for ") when it holds a
/// comma, a quote or a line break. Ends with a newline.
[[nodiscard]] std::string to_csv(const Table& table);

}  // namespace quadfault::reports
