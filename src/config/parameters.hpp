// Every scene parameter is declared once here: key, unit, default, valid range and meaning.
// The declarations drive validation, --set overrides, scene.resolved.toml and report tables.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sphwall {

enum class ParamType {
  Real,        // floating-point number (integers accepted)
  Integer,     // integer
  Boolean,     // true / false
  String,      // free text or a reference to a named table
  Choice,      // one of `choices`
  ChoiceList,  // array of names, each one of `choices`
  Point,       // [x, y]
  PointList,   // [[x, y], ...] with at least `min_items` points
  Schedule,    // [[t, value], ...] with strictly increasing t
};

struct ParamSpec {
  std::string key;      // dotted key; a "*" segment stands for a name the scene chooses
  ParamType type;
  std::string unit;     // SI unit, "-" when dimensionless
  std::optional<std::string> default_toml;  // default as a TOML value; none = required
  std::string meaning;  // one line
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // for Choice and ChoiceList
  std::size_t min_items = 0;         // for PointList and Schedule
  std::vector<std::string> models;   // materials.*: models that use this key (empty = all)
  std::string component;             // the component that declares it ("scene": the core keys)

  bool has_range() const {
    return min != -std::numeric_limits<double>::infinity() ||
           max != std::numeric_limits<double>::infinity();
  }
  std::string range_text() const;  // e.g. "(0, 0.5]"
  std::string type_text() const;   // e.g. "number", "array of [x, y] points"
};

// The valid range of a number: [min, max], each end open when asked.
struct Bounds {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;
};

// Collects declarations, each key below `prefix` ("" for the top level). A default is a TOML
// value as text ("0.1", "\"free\""); none makes the key required.
class Declarations {
 public:
  explicit Declarations(std::vector<ParamSpec>& out, std::string prefix = "")
      : out_(out), prefix_(std::move(prefix)) {}
  ParamSpec& add(std::string key, ParamType type, std::string unit,
                 std::optional<std::string> def, std::string meaning);
  // A number in `unit` within `bounds`.
  ParamSpec& real(std::string key, std::string unit, std::optional<std::string> def,
                  Bounds bounds, std::string meaning);
  ParamSpec& flag(std::string key, bool def, std::string meaning);

 private:
  std::vector<ParamSpec>& out_;
  std::string prefix_;
};

// Sets the valid range [lo, hi] (each end open when asked) and returns the spec.
ParamSpec& range(ParamSpec& s, double lo, double hi, bool lo_open = false, bool hi_open = false);

// The parameters a scene may hold, as declared by the components.
class ParameterTable {
 public:
  explicit ParameterTable(std::vector<ParamSpec> specs) : specs_(std::move(specs)) {}
  const std::vector<ParamSpec>& all() const { return specs_; }
  // The spec whose key pattern matches the concrete dotted key, or nullptr.
  const ParamSpec* find(const std::string& concrete_key) const;
  // Names valid beside `concrete_key` in its table, sub-tables as "[name]" (for hints).
  std::vector<std::string> siblings(const std::string& concrete_key) const;

 private:
  std::vector<ParamSpec> specs_;
};

// Splits "a.b.c" into {"a","b","c"}.
std::vector<std::string> split_key(const std::string& key);
bool key_matches(const std::string& pattern, const std::string& concrete_key);

}  // namespace sphwall
