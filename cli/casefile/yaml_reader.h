#pragma once
// Typed reading of a YAML case tree with errors instead of exceptions: each reader checks the
// type and range, reports what was expected at the value's line, and leaves the default in place
// so that reading goes on and every error of a file is found in one pass.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "case_diagnostics.h"
#include "case_enums.h"
#include "suggest.h"

namespace rotorwake::cli {

// The accepted interval of a real value; the default accepts every finite number.
struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static NumberRange Positive() { return {0.0, kInf, true, false}; }
  static NumberRange NonNegative() { return {0.0, kInf, false, false}; }
  static NumberRange AtLeast(double low) { return {low, kInf, false, false}; }
  static NumberRange Closed(double low, double high) { return {low, high, false, false}; }
  // (low, high]
  static NumberRange AboveUpTo(double low, double high) { return {low, high, true, false}; }
  // [low, high)
  static NumberRange FromBelow(double low, double high) { return {low, high, false, true}; }
  static NumberRange Open(double low, double high) { return {low, high, true, true}; }

  bool Contains(double value) const;
  std::string Describe() const;  // "a number > 0", "a number in [0, 1)", …

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

struct IntRange {
  int min = std::numeric_limits<int>::min();
  int max = std::numeric_limits<int>::max();
  std::string Describe() const;  // "an integer in [1, 12]", "an integer >= 1"
};

// How a value was written, for "got …" in messages: `abc`, a mapping, a list, nothing.
std::string DescribeNode(const YAML::Node& node);

// Value readers: on success return the value; otherwise report at `key` and return nullopt.
std::optional<double> ReadNumber(const YAML::Node& node, const std::string& key,
                                 const NumberRange& range, CaseDiagnostics* diagnostics);
std::optional<int> ReadInteger(const YAML::Node& node, const std::string& key,
                               const IntRange& range, CaseDiagnostics* diagnostics);
std::optional<bool> ReadBool(const YAML::Node& node, const std::string& key,
                             CaseDiagnostics* diagnostics);
std::optional<std::string> ReadString(const YAML::Node& node, const std::string& key,
                                      CaseDiagnostics* diagnostics);
std::optional<Eigen::Vector3d> ReadVector3(const YAML::Node& node, const std::string& key,
                                           CaseDiagnostics* diagnostics);
// One of `allowed`; a wrong value gets the allowed list and the nearest one.
std::optional<std::size_t> ReadChoice(const YAML::Node& node, const std::string& key,
                                      std::span<const std::string_view> allowed,
                                      CaseDiagnostics* diagnostics);

template <class E>
std::optional<E> ReadEnum(const YAML::Node& node, const std::string& key,
                          CaseDiagnostics* diagnostics) {
  const std::optional<std::size_t> index = ReadChoice(node, key, EnumNameList<E>(), diagnostics);
  if (!index) return std::nullopt;
  return static_cast<E>(*index);
}

// Dotted path of a list item: "<list>.<name>" when the item is a mapping with a plain `name`
// (rotors and probes are addressed by name), else "<list>[<index>]".
std::string ItemPath(const std::string& list_path, const YAML::Node& item, std::size_t index);

// Reads one mapping of the case. Every key asked for is known; Finish() reports the keys that
// were never asked for as unknown, with the nearest known key, and any duplicated key. An absent
// or null node reads as an empty mapping (all defaults).
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, CaseDiagnostics* diagnostics);

  bool is_map() const { return is_map_; }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  CaseDiagnostics* diagnostics() const { return diagnostics_; }
  std::string KeyPath(std::string_view key) const;

  // Declares `key` known and returns its value, undefined when absent.
  YAML::Node Find(std::string_view key);
  bool Has(std::string_view key) { return Find(key).IsDefined(); }
  // Has(key); if not, reports "missing required key" at the mapping's line.
  bool Require(std::string_view key);
  void Error(std::string_view key, std::string message);  // at the key's value

  // Typed reads of an optional key: absent leaves *out as it is; returns whether *out was set.
  bool Read(std::string_view key, double* out, const NumberRange& range = {});
  bool Read(std::string_view key, int* out, const IntRange& range = {});
  bool Read(std::string_view key, bool* out);
  bool Read(std::string_view key, std::string* out);
  bool Read(std::string_view key, Eigen::Vector3d* out);
  template <class E>
  bool ReadEnumKey(std::string_view key, E* out) {
    const YAML::Node value = Find(key);
    if (!value.IsDefined()) return false;
    const std::optional<E> parsed = ReadEnum<E>(value, KeyPath(key), diagnostics_);
    if (parsed) *out = *parsed;
    return parsed.has_value();
  }

  void Finish();

 private:
  YAML::Node node_;
  std::string path_;
  CaseDiagnostics* diagnostics_;
  bool is_map_ = false;
  std::vector<std::string> known_;
};

}  // namespace rotorwake::cli
