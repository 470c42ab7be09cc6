#include "bench/report_table.h"

#include "bench/report_common.h"

#include <fstream>
#include <stdexcept>

namespace mfem::bench::report {

Cell::Cell(double v, int digits) : Cell(num(v, digits)) {}

Cell rounded(double v, int markdownDigits, int csvDigits) { return {num(v, csvDigits), num(v, markdownDigits)}; }

Cell flagCell(bool v) { return {v ? "1" : "0", v ? "yes" : "**no**"}; }

Table::Table(std::vector<Column> columns) : columns_(std::move(columns)) {}

void Table::add(std::vector<Cell> row) {
  if (row.size() != columns_.size())
    throw std::invalid_argument("report table: row " + std::to_string(rows_.size() + 1) + " has " +
                                std::to_string(row.size()) + " cells, the table " + std::to_string(columns_.size()) +
                                " columns");
  rows_.push_back(std::move(row));
}

void Table::writeCsv(const std::filesystem::path& file) const {
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot open for writing");
  const auto line = [&](auto text) {
    bool first = true;
    for (std::size_t c = 0; c < columns_.size(); ++c)
      if (!columns_[c].csv.empty()) out << (first ? "" : ",") << text(c), first = false;
    out << '\n';
  };
  line([&](std::size_t c) { return columns_[c].csv; });
  for (const auto& row : rows_) line([&](std::size_t c) { return row[c].csv; });
  if (!out) throw std::runtime_error(file.string() + ": write failed");
}

std::string Table::markdown() const {
  std::string md;
  const auto line = [&](auto text) {
    md += "|";
    for (std::size_t c = 0; c < columns_.size(); ++c)
      if (!columns_[c].markdown.empty()) md += text(c);
    md += "\n";
  };
  line([&](std::size_t c) { return " " + columns_[c].markdown + " |"; });
  line([&](std::size_t c) { return std::string(columns_[c].align == Align::Right ? "---:|" : "---|"); });
  for (const auto& row : rows_) line([&](std::size_t c) { return " " + row[c].markdown + " |"; });
  return md;
}

}  // namespace mfem::bench::report
