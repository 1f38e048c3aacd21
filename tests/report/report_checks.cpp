#include "report_checks.hpp"

#include "config/parameters.hpp"
#include "model/scene_parameters.hpp"

#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <cctype>
#include <regex>
#include <sstream>
#include <variant>

namespace sphwall::testing {

using sphwall::ParamSpec;
using sphwall::ParameterTable;
namespace fs = std::filesystem;

namespace {

std::string decode_entities(std::string s) {
  const std::vector<std::pair<std::string, std::string>> entities{
      {"&quot;", "\""}, {"&#39;", "'"}, {"&#x27;", "'"}, {"&#x2F;", "/"}, {"&#47;", "/"},
      {"&lt;", "<"},    {"&gt;", ">"},  {"&amp;", "&"}};
  for (const auto& [from, to] : entities) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) {
      s.replace(at, from.size(), to);
    }
  }
  return s;
}

std::string attribute(const std::string& tag, const std::string& name) {
  const std::regex pattern(name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, pattern) ? decode_entities(m[1].str()) : std::string();
}

// A JSON node by dotted path; digits index arrays. Written independently of the report's own.
const nlohmann::json* json_at(const nlohmann::json& root, const std::string& path) {
  const nlohmann::json* node = &root;
  std::stringstream segments(path);
  std::string segment;
  while (std::getline(segments, segment, '.')) {
    if (node->is_array()) {
      const std::size_t i = std::stoul(segment);
      if (i >= node->size()) return nullptr;
      node = &(*node)[i];
    } else if (node->is_object() && node->contains(segment)) {
      node = &(*node)[segment];
    } else {
      return nullptr;
    }
  }
  return node;
}

// A TOML value as a flat list of its leaves (numbers as doubles), to compare independently of
// how the value is written.
using Leaf = std::variant<double, std::string, bool>;
void flatten(const toml::node& n, std::vector<Leaf>& out) {
  if (const auto* a = n.as_array()) {
    for (const auto& item : *a) flatten(item, out);
  } else if (auto d = n.value<double>(); d && (n.is_floating_point() || n.is_integer())) {
    out.emplace_back(*d);
  } else if (auto b = n.value<bool>(); b && n.is_boolean()) {
    out.emplace_back(*b);
  } else if (auto s = n.value<std::string>()) {
    out.emplace_back(*s);
  }
}

// 0.05 for "12.3", 0.5 for "16232", 0.0005e5 for "3.102e+05".
double half_unit_of_last_digit(const std::string& text) {
  const std::size_t e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  const std::size_t dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::stoi(text.substr(e + 1));
  return 0.5 * std::pow(10.0, exponent - decimals);
}

// The leaves of a TOML value written as text ("[0.0, 1.5]"), or none when it is not TOML.
std::optional<std::vector<Leaf>> leaves_of(const std::string& text) {
  try {
    std::vector<Leaf> out;
    flatten(*toml::parse("v = " + text).get("v"), out);
    return out;
  } catch (const toml::parse_error&) {
    return std::nullopt;
  }
}

// Compares a shown TOML value with the expected leaves; counts it or reports how it differs.
void compare_value(const ReportCell& c, const std::string& what, const std::vector<Leaf>& expected,
                   std::vector<std::string>& problems, int& values_checked) {
  const auto shown = leaves_of(c.text);
  if (!shown) {
    problems.push_back(c.key + ": " + what + " \"" + c.text + "\" is not TOML");
  } else if (*shown != expected) {
    problems.push_back(c.key + ": " + what + " \"" + c.text + "\" differs");
  } else {
    ++values_checked;
  }
}

}  // namespace

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

namespace {

struct Element {
  std::string attributes, inner;
};

// Every <name ...>inner</name> of `html` in order (an element not nested in one of its kind).
// Found by string search: std::regex recurses once a character on a lazy [\s\S]*? and
// overflows the stack on a table of a few hundred rows.
std::vector<Element> elements(const std::string& html, const std::string& name) {
  std::vector<Element> out;
  const std::string open = "<" + name, close = "</" + name + ">";
  std::size_t at = 0;
  while ((at = html.find(open, at)) != std::string::npos) {
    const std::size_t after = at + open.size();
    if (after >= html.size() || (html[after] != '>' && !std::isspace(static_cast<unsigned char>(html[after])))) {
      at = after;
      continue;
    }
    const std::size_t tag_end = html.find('>', after);
    if (tag_end == std::string::npos) break;
    const std::size_t end = html.find(close, tag_end);
    if (end == std::string::npos) break;
    out.push_back({html.substr(after, tag_end - after), html.substr(tag_end + 1, end - tag_end - 1)});
    at = end + close.size();
  }
  return out;
}

}  // namespace

std::vector<ReportCell> report_cells(const std::string& html) {
  std::vector<ReportCell> cells;
  for (const Element& td : elements(html, "td")) {
    cells.push_back({attribute(td.attributes, "class"), attribute(td.attributes, "data-source"),
                     attribute(td.attributes, "data-key"), attribute(td.attributes, "data-scale"),
                     decode_entities(td.inner)});
  }
  return cells;
}

std::vector<std::string> misplaced_cells(const std::string& html) {
  std::vector<std::string> problems;
  const std::regex cell("<(td|th)((?:\\s[^>]*)?)>");
  int t = 0;
  for (const Element& table : elements(html, "table")) {
    const std::string name = "table " + std::to_string(t++) + " (" + attribute(table.attributes, "class") + ")";
    const std::string& body = table.inner;
    const auto head_end = body.find("</thead>");
    if (head_end == std::string::npos) {
      problems.push_back(name + ": no header row");
      continue;
    }
    std::vector<std::string> columns;
    const std::string head = body.substr(0, head_end);
    for (auto c = std::sregex_iterator(head.begin(), head.end(), cell); c != std::sregex_iterator(); ++c) {
      const std::string column = attribute((*c)[2].str(), "data-column");
      if (column.empty()) problems.push_back(name + ": a header cell names no column");
      columns.push_back(column);
    }
    const std::string rows = body.substr(head_end);
    int r = 0;
    for (const Element& row : elements(rows, "tr")) {
      const std::string& inner = row.inner;
      std::size_t k = 0;
      for (auto c = std::sregex_iterator(inner.begin(), inner.end(), cell);
           c != std::sregex_iterator(); ++c, ++k) {
        if (k >= columns.size()) continue;
        const std::string tag = (*c)[2].str();
        const std::string column = attribute(tag, "data-column");
        const std::string key = attribute(tag, "data-key");
        const std::string& expected = columns[k];
        const bool keyed = column.empty() && !key.empty() && key.size() >= expected.size() &&
                           key.compare(key.size() - expected.size(), expected.size(), expected) == 0;
        if (column != expected && !keyed) {
          problems.push_back(name + ", row " + std::to_string(r) + ", cell " + std::to_string(k) +
                             ": " + (column.empty() ? "key '" + key + "'" : "column '" + column + "'") +
                             " under column '" + expected + "'");
        }
      }
      if (k != columns.size()) {
        problems.push_back(name + ", row " + std::to_string(r) + ": " + std::to_string(k) +
                           " cells under " + std::to_string(columns.size()) + " headers");
      }
      ++r;
    }
  }
  return problems;
}

std::vector<std::string> relative_references(const std::string& html) {
  std::vector<std::string> refs;
  const std::regex ref("(?:src|href)=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator();
       ++it) {
    const std::string target = decode_entities((*it)[1].str());
    if (target.empty() || target[0] == '#' || target.find("://") != std::string::npos) continue;
    refs.push_back(target);
  }
  return refs;
}

std::vector<std::string> mismatched_cells(const fs::path& folder,
                                          const std::vector<ReportCell>& cells,
                                          int& numbers_checked, int& values_checked) {
  std::vector<std::string> problems;
  std::map<std::string, nlohmann::json> json_files;
  std::map<std::string, toml::table> toml_files;
  numbers_checked = values_checked = 0;
  const ParameterTable params = scene_parameter_table();
  for (const auto& c : cells) {
    if (c.css_class == "num") {
      if (!json_files.count(c.source)) {
        std::ifstream in(folder / c.source);
        json_files[c.source] = in ? nlohmann::json::parse(in) : nlohmann::json();
      }
      const nlohmann::json* node = json_at(json_files[c.source], c.key);
      if (node == nullptr || !node->is_number()) {
        problems.push_back(c.source + ": no number at " + c.key);
        continue;
      }
      const double expected = node->get<double>() * std::stod(c.scale);
      char* end = nullptr;
      const double shown = std::strtod(c.text.c_str(), &end);
      if (end == c.text.c_str()) {
        problems.push_back(c.key + ": shown text \"" + c.text + "\" is not a number");
        continue;
      }
      // Equal to the precision shown: within half a unit of the last digit shown.
      if (std::abs(shown - expected) > half_unit_of_last_digit(c.text) * 1.0001) {
        problems.push_back(c.source + ":" + c.key + " shows " + c.text + ", the file has " +
                           std::to_string(expected));
      }
      ++numbers_checked;
    } else if (c.css_class == "toml") {
      if (!toml_files.count(c.source)) toml_files[c.source] = toml::parse_file((folder / c.source).string());
      const toml::node* node = toml_files[c.source].at_path(c.key).node();
      if (node == nullptr) {
        problems.push_back(c.source + ": no value at " + c.key);
        continue;
      }
      std::vector<Leaf> expected;
      flatten(*node, expected);
      compare_value(c, "shown value", expected, problems, values_checked);
    } else if (c.css_class == "default") {
      // A parameter's default as declared in the parameter table.
      const ParamSpec* spec = params.find(c.key);
      if (spec == nullptr) {
        problems.push_back(c.key + ": not a declared parameter");
      } else if (!spec->default_toml) {
        if (c.text != "(required)") problems.push_back(c.key + ": has no default, shows " + c.text);
      } else {
        compare_value(c, "default", leaves_of(*spec->default_toml).value(), problems,
                      values_checked);
      }
    } else if (c.css_class.rfind("text", 0) == 0) {
      // Words only: a number must not hide in a text cell, unchecked.
      if (std::regex_match(c.text, std::regex("\\s*[-+]?[0-9][0-9.eE+-]*\\s*"))) {
        problems.push_back("the number \"" + c.text + "\" is shown in a text cell");
      }
    } else {
      problems.push_back("a cell of class \"" + c.css_class + "\" (\"" + c.text +
                         "\") names no source: use class num, toml or text");
    }
  }
  return problems;
}

}  // namespace sphwall::testing
