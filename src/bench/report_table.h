#pragma once
// One table of the report, written twice from the same rows: a CSV file (full precision, for
// scripts and tests/bench/check_report.cmake) and a Markdown table for REPORT.md (rounded and
// worded for a reader). A column may appear in one of the two only, and a cell may read
// differently in each, so the CSV keeps its machine-readable form while the Markdown stays short.
#include <cstddef>
#include <filesystem>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace mfem::bench::report {

enum class Align { Left, Right };  // Markdown column alignment (numbers go right)

struct Column {
  std::string csv;       // CSV header; empty: the column is in the Markdown table only
  std::string markdown;  // Markdown header; empty: the column is in the CSV file only
  Align align = Align::Left;
  Column(std::string both, Align a = Align::Left) : csv(both), markdown(std::move(both)), align(a) {}
  Column(std::string csvHeader, std::string markdownHeader, Align a = Align::Left)
      : csv(std::move(csvHeader)), markdown(std::move(markdownHeader)), align(a) {}
};

// A cell's CSV text and Markdown text, the same unless given apart. Numbers: num(v, digits) in both;
// integers (bool: "1" / "0") as std::to_string.
struct Cell {
  std::string csv, markdown;
  Cell(std::string both) : csv(both), markdown(std::move(both)) {}
  Cell(const char* both) : Cell(std::string(both)) {}
  Cell(std::string csvText, std::string markdownText) : csv(std::move(csvText)), markdown(std::move(markdownText)) {}
  Cell(double v, int digits = 4);
  template <class Int, std::enable_if_t<std::is_integral_v<Int>, int> = 0>
  Cell(Int v) : Cell(std::to_string(v)) {}
};

// A number rounded more for the reader: num(v, csvDigits) in the CSV, num(v, markdownDigits) in the Markdown.
Cell rounded(double v, int markdownDigits, int csvDigits = 4);
// A flag: "1" / "0" in the CSV, "yes" / "**no**" in the Markdown.
Cell flagCell(bool v);

class Table {
 public:
  explicit Table(std::vector<Column> columns);
  // One row, one cell per column (the unused side of a one-sided column is ignored). Throws
  // std::invalid_argument when the row's width differs from the columns'.
  void add(std::vector<Cell> row);
  std::size_t size() const { return rows_.size(); }
  // Header row of the CSV-side columns, then one line per row; cells are written as given (no quoting).
  // Throws std::runtime_error naming the file when it cannot be written.
  void writeCsv(const std::filesystem::path& file) const;
  // "| header | ... |", the alignment row ("---" / "---:"), one line per row, each ending in '\n'.
  std::string markdown() const;

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<Cell>> rows_;
};

}  // namespace mfem::bench::report
