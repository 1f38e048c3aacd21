// The cells of a table row as the value_cells partial draws them: numbers that name their key
// in summary.json, or words, each standing in its table column (data-column).
#pragma once

#include <mstch/mstch.hpp>
#include <nlohmann/json.hpp>
#include <string>

namespace sphwall::report {

// A number cell of summary.json's `key`, shown × scale.
mstch::map number_entry(double value, const std::string& key, const std::string& column,
                        double scale = 1.0);
// A cell of words.
mstch::map text_entry(const std::string& text, const std::string& column);
// A factor or pressure cell: the number, "∞" for the summary's "inf", "—" when absent.
mstch::map value_entry(const nlohmann::json& summary, const std::string& key,
                       const std::string& column, double scale = 1.0);

}  // namespace sphwall::report
