#include "report/headline_table.hpp"

#include <algorithm>
#include <stdexcept>

namespace sphwall::report {

HeadlineTable::HeadlineTable(std::vector<std::pair<std::string, std::string>> columns)
    : columns_(std::move(columns)) {
  if (columns_.empty()) throw std::logic_error("HeadlineTable: no columns");
}

void HeadlineTable::add_row(const std::string& label, const std::string& href) {
  rows_.push_back({label, href, {}});
}

void HeadlineTable::number(const std::string& column, double value, const NumberSource& source,
                           double scale, int digits) {
  if (rows_.empty()) throw std::logic_error("HeadlineTable: a cell before any row");
  rows_.back().cells.emplace_back(
      column, mstch::map{{"cell", in_column(number_cell(value, source, scale, digits), column)}});
}

void HeadlineTable::text(const std::string& column, const std::string& words,
                         const std::string& css) {
  if (rows_.empty()) throw std::logic_error("HeadlineTable: a cell before any row");
  rows_.back().cells.emplace_back(
      column, mstch::map{{"cell", false},
                         {"column", column},
                         {"text", words},
                         {"extra", css.empty() ? std::string() : " " + css}});
}

mstch::node HeadlineTable::context() const {
  if (rows_.empty()) return false;
  // Only the columns some row fills.
  std::vector<std::pair<std::string, std::string>> shown;
  for (std::size_t c = 1; c < columns_.size(); ++c) {
    const bool filled = std::any_of(rows_.begin(), rows_.end(), [&](const Row& row) {
      return std::any_of(row.cells.begin(), row.cells.end(),
                         [&](const auto& cell) { return cell.first == columns_[c].first; });
    });
    if (filled) shown.push_back(columns_[c]);
  }
  mstch::array columns{
      mstch::map{{"column", columns_.front().first}, {"header", columns_.front().second}}};
  for (const auto& [column, header] : shown) {
    columns.push_back(mstch::map{{"column", column}, {"header", header}});
  }
  mstch::array rows;
  for (const Row& row : rows_) {
    mstch::array cells;
    for (const auto& [column, header] : shown) {
      const auto it = std::find_if(row.cells.begin(), row.cells.end(),
                                   [&](const auto& cell) { return cell.first == column; });
      cells.push_back(it != row.cells.end()
                          ? it->second
                          : mstch::map{{"cell", false},
                                       {"column", column},
                                       {"text", std::string()},
                                       {"extra", std::string()}});
    }
    mstch::map r{{"label", row.label},
                 {"label_column", columns_.front().first},
                 {"cells", cells},
                 {"link", row.href.empty() ? mstch::node(false)
                                           : mstch::node(mstch::map{{"href", row.href}})}};
    rows.push_back(std::move(r));
  }
  return mstch::map{{"columns", columns}, {"rows", rows}};
}

}  // namespace sphwall::report
