#include "report/value_cells.hpp"

#include "report/json_path.hpp"
#include "report/number_cell.hpp"
#include "report/summary_rows.hpp"

namespace sphwall::report {

mstch::map number_entry(double value, const std::string& key, const std::string& column,
                        double scale) {
  return mstch::map{{"cell", in_column(number_cell(value, summary_key(key), scale), column)}};
}

mstch::map text_entry(const std::string& text, const std::string& column) {
  return mstch::map{{"cell", false}, {"text", text}, {"column", column}};
}

mstch::map value_entry(const nlohmann::json& summary, const std::string& key,
                       const std::string& column, double scale) {
  if (const auto v = number_at(summary, key)) return number_entry(*v, key, column, scale);
  return text_entry(text_at(summary, key) == "inf" ? "∞" : "—", column);
}

}  // namespace sphwall::report
