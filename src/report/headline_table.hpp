// The first table of a report, under its title: one row a headline figure, each cell a number
// that names the file and key it comes from (report/number_cell.hpp) or words. A row is only
// added when its figure exists, and a column is only shown when some row fills it, so that a
// figure the run does not have (no study, no shaking) leaves no empty row or column behind.
// Drawn by the partial headline_table.mustache.
#pragma once

#include <mstch/mstch.hpp>
#include <string>
#include <utility>
#include <vector>

#include "report/number_cell.hpp"

namespace sphwall::report {

class HeadlineTable {
 public:
  // The columns in order, {name (data-column), header}; the first holds each row's label.
  explicit HeadlineTable(std::vector<std::pair<std::string, std::string>> columns);

  // A new row, its label in the first column (a link when `href` is given); the cells set
  // next are this row's.
  void add_row(const std::string& label, const std::string& href = {});
  // The current row's cell in `column`: a number shown × scale, or words (`css`, e.g.
  // "verdict pass", is added to the cell's class "text").
  void number(const std::string& column, double value, const NumberSource& source,
              double scale = 1.0, int digits = 4);
  void text(const std::string& column, const std::string& words, const std::string& css = {});

  bool empty() const { return rows_.empty(); }
  // {columns, rows}: the context of headline_table.mustache; false when it has no row.
  mstch::node context() const;

 private:
  struct Row {
    std::string label, href;
    std::vector<std::pair<std::string, mstch::map>> cells;  // by column
  };
  std::vector<std::pair<std::string, std::string>> columns_;
  std::vector<Row> rows_;
};

}  // namespace sphwall::report
