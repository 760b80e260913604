#include "yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <unordered_set>
#include <utility>

#include "number_format.h"

namespace rotorwake::cli {
namespace {

bool IsPlainScalar(const YAML::Node& node) { return node.IsDefined() && node.IsScalar(); }

}  // namespace

bool NumberRange::Contains(double value) const {
  if (!std::isfinite(value)) return false;
  const bool above = min_open ? value > min : value >= min;
  const bool below = max_open ? value < max : value <= max;
  return above && below;
}

std::string NumberRange::Describe() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    return "a number in " + std::string(min_open ? "(" : "[") + FormatShortestDouble(min) + ", " +
           FormatShortestDouble(max) + (max_open ? ")" : "]");
  }
  if (has_min)
    return std::string("a number ") + (min_open ? "> " : ">= ") + FormatShortestDouble(min);
  if (has_max)
    return std::string("a number ") + (max_open ? "< " : "<= ") + FormatShortestDouble(max);
  return "a number";
}

std::string IntRange::Describe() const {
  constexpr int kLowest = std::numeric_limits<int>::min();
  constexpr int kHighest = std::numeric_limits<int>::max();
  if (min != kLowest && max != kHighest) {
    return "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  }
  if (min != kLowest) return "an integer >= " + std::to_string(min);
  if (max != kHighest) return "an integer <= " + std::to_string(max);
  return "an integer";
}

std::string DescribeNode(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  return Quote(node.Scalar());
}

std::optional<double> ReadNumber(const YAML::Node& node, const std::string& key,
                                 const NumberRange& range, CaseDiagnostics* diagnostics) {
  double value = 0.0;
  // ParseDouble also takes "nan"/"inf"; Contains() then rejects them as out of range.
  if (!IsPlainScalar(node) || !ParseDouble(node.Scalar(), &value)) {
    diagnostics->Error(node, key, "expected " + range.Describe() + ", got " + DescribeNode(node));
    return std::nullopt;
  }
  if (!range.Contains(value)) {
    diagnostics->Error(node, key, "expected " + range.Describe() + ", got " + node.Scalar());
    return std::nullopt;
  }
  return value;
}

std::optional<int> ReadInteger(const YAML::Node& node, const std::string& key,
                               const IntRange& range, CaseDiagnostics* diagnostics) {
  int value = 0;
  bool parsed = false;
  if (IsPlainScalar(node)) {
    std::string_view text = node.Scalar();
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    parsed = result.ec == std::errc() && result.ptr == text.data() + text.size() && !text.empty();
  }
  if (!parsed || value < range.min || value > range.max) {
    diagnostics->Error(node, key, "expected " + range.Describe() + ", got " + DescribeNode(node));
    return std::nullopt;
  }
  return value;
}

std::optional<bool> ReadBool(const YAML::Node& node, const std::string& key,
                             CaseDiagnostics* diagnostics) {
  if (IsPlainScalar(node)) {
    const std::string& text = node.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
  }
  diagnostics->Error(node, key, "expected true or false, got " + DescribeNode(node));
  return std::nullopt;
}

std::optional<std::string> ReadString(const YAML::Node& node, const std::string& key,
                                      CaseDiagnostics* diagnostics) {
  if (IsPlainScalar(node) && !node.Scalar().empty()) return node.Scalar();
  diagnostics->Error(node, key, "expected a text value, got " + DescribeNode(node));
  return std::nullopt;
}

std::optional<Eigen::Vector3d> ReadVector3(const YAML::Node& node, const std::string& key,
                                           CaseDiagnostics* diagnostics) {
  if (!node.IsDefined() || !node.IsSequence() || node.size() != 3) {
    const std::string got = node.IsDefined() && node.IsSequence()
                                ? "a list of " + std::to_string(node.size())
                                : DescribeNode(node);
    diagnostics->Error(node, key, "expected a list of 3 numbers [x, y, z], got " + got);
    return std::nullopt;
  }
  Eigen::Vector3d vector;
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::optional<double> component =
        ReadNumber(node[i], key + "[" + std::to_string(i) + "]", NumberRange{}, diagnostics);
    ok = ok && component.has_value();
    if (component) vector[static_cast<Eigen::Index>(i)] = *component;
  }
  if (!ok) return std::nullopt;
  return vector;
}

std::optional<std::size_t> ReadChoice(const YAML::Node& node, const std::string& key,
                                      std::span<const std::string_view> allowed,
                                      CaseDiagnostics* diagnostics) {
  const std::vector<std::string> names(allowed.begin(), allowed.end());
  if (IsPlainScalar(node)) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == node.Scalar()) return i;
    }
  }
  std::string message = "expected one of " + JoinNames(names) + ", got " + DescribeNode(node);
  if (IsPlainScalar(node)) {
    if (const auto nearest = NearestName(node.Scalar(), names)) {
      message += " (did you mean " + Quote(*nearest) + "?)";
    }
  }
  diagnostics->Error(node, key, std::move(message));
  return std::nullopt;
}

std::string ItemPath(const std::string& list_path, const YAML::Node& item, std::size_t index) {
  if (item.IsMap()) {
    const YAML::Node name = item["name"];
    if (IsPlainScalar(name) && !name.Scalar().empty()) return list_path + "." + name.Scalar();
  }
  return list_path + "[" + std::to_string(index) + "]";
}

MapReader::MapReader(const YAML::Node& node, std::string path, CaseDiagnostics* diagnostics)
    : node_(node), path_(std::move(path)), diagnostics_(diagnostics) {
  if (!node_.IsDefined() || node_.IsNull()) {
    node_.reset();  // an empty mapping: every key takes its default
    is_map_ = true;
    return;
  }
  is_map_ = node_.IsMap();
  if (!is_map_) {
    diagnostics_->Error(node_, path_, "expected a mapping of keys, got " + DescribeNode(node_));
  }
}

std::string MapReader::KeyPath(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

YAML::Node MapReader::Find(std::string_view key) {
  known_.emplace_back(key);
  if (!is_map_ || !node_.IsDefined() || !node_.IsMap())
    return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

bool MapReader::Require(std::string_view key) {
  if (Has(key)) return true;
  if (is_map_) {
    diagnostics_->Error(node_, KeyPath(key), "missing required key " + Quote(key));
  }
  return false;
}

void MapReader::Error(std::string_view key, std::string message) {
  diagnostics_->Error(Find(key), KeyPath(key), std::move(message));
}

bool MapReader::Read(std::string_view key, double* out, const NumberRange& range) {
  const YAML::Node value = Find(key);
  if (!value.IsDefined()) return false;
  const std::optional<double> parsed = ReadNumber(value, KeyPath(key), range, diagnostics_);
  if (parsed) *out = *parsed;
  return parsed.has_value();
}

bool MapReader::Read(std::string_view key, int* out, const IntRange& range) {
  const YAML::Node value = Find(key);
  if (!value.IsDefined()) return false;
  const std::optional<int> parsed = ReadInteger(value, KeyPath(key), range, diagnostics_);
  if (parsed) *out = *parsed;
  return parsed.has_value();
}

bool MapReader::Read(std::string_view key, bool* out) {
  const YAML::Node value = Find(key);
  if (!value.IsDefined()) return false;
  const std::optional<bool> parsed = ReadBool(value, KeyPath(key), diagnostics_);
  if (parsed) *out = *parsed;
  return parsed.has_value();
}

bool MapReader::Read(std::string_view key, std::string* out) {
  const YAML::Node value = Find(key);
  if (!value.IsDefined()) return false;
  const std::optional<std::string> parsed = ReadString(value, KeyPath(key), diagnostics_);
  if (parsed) *out = *parsed;
  return parsed.has_value();
}

bool MapReader::Read(std::string_view key, Eigen::Vector3d* out) {
  const YAML::Node value = Find(key);
  if (!value.IsDefined()) return false;
  const std::optional<Eigen::Vector3d> parsed = ReadVector3(value, KeyPath(key), diagnostics_);
  if (parsed) *out = *parsed;
  return parsed.has_value();
}

void MapReader::Finish() {
  if (!is_map_ || !node_.IsDefined() || !node_.IsMap()) return;
  // Sets, so that a mapping with very many keys is checked in linear time.
  std::unordered_set<std::string> seen;
  const std::unordered_set<std::string> known(known_.begin(), known_.end());
  // Unique known keys in the order they were asked for, for a stable suggestion.
  std::vector<std::string> candidates;
  for (const std::string& k : known_) {
    if (std::find(candidates.begin(), candidates.end(), k) == candidates.end()) {
      candidates.push_back(k);
    }
  }
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    // Copies: the iterator's key/value pair is a temporary, references to it would dangle.
    const YAML::Node key_node = it->first;
    if (!key_node.IsScalar()) {
      diagnostics_->Error(key_node, path_,
                          "keys must be plain names, got " + DescribeNode(key_node));
      continue;
    }
    const std::string key = key_node.Scalar();
    if (!seen.insert(key).second) {
      diagnostics_->Error(key_node, KeyPath(key), "duplicate key " + Quote(key));
      continue;
    }
    if (known.contains(key)) continue;
    std::string message = "unknown key " + Quote(key);
    if (const auto nearest = NearestName(key, candidates)) {
      message += " (did you mean " + Quote(*nearest) + "?)";
    } else {
      message += " (valid keys: " + JoinNames(candidates) + ")";
    }
    diagnostics_->Error(key_node, KeyPath(key), std::move(message));
  }
}

}  // namespace rotorwake::cli
