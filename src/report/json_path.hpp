// Values of a JSON document by dotted path ("wall.final_tilt_deg", "effects.3.seconds").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace sphwall::report {

// The node at `path`, or nullptr; a segment made of digits indexes an array.
const nlohmann::json* find_path(const nlohmann::json& root, const std::string& path);

// The number at `path`, or none when absent or not a number.
std::optional<double> number_at(const nlohmann::json& root, const std::string& path);

// The text at `path`, or `fallback`.
std::string text_at(const nlohmann::json& root, const std::string& path,
                    const std::string& fallback = "");

// Reads a JSON file; throws std::runtime_error naming the file when it is missing or malformed.
nlohmann::json read_json_file(const std::string& path);

}  // namespace sphwall::report
