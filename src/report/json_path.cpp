#include "report/json_path.hpp"

#include <fstream>
#include <stdexcept>

namespace sphwall::report {

const nlohmann::json* find_path(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* node = &root;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = path.find('.', start);
    const std::string segment =
        path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (node->is_object()) {
      const auto it = node->find(segment);
      if (it == node->end()) return nullptr;
      node = &*it;
    } else if (node->is_array() && !segment.empty() &&
               segment.find_first_not_of("0123456789") == std::string::npos) {
      const std::size_t index = std::stoul(segment);
      if (index >= node->size()) return nullptr;
      node = &(*node)[index];
    } else {
      return nullptr;
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

std::optional<double> number_at(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* node = find_path(root, path);
  if (node == nullptr || !node->is_number()) return std::nullopt;
  return node->get<double>();
}

std::string text_at(const nlohmann::json& root, const std::string& path,
                    const std::string& fallback) {
  const nlohmann::json* node = find_path(root, path);
  return node != nullptr && node->is_string() ? node->get<std::string>() : fallback;
}

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(path + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace sphwall::report
