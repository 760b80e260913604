#include "case_overrides.h"

#include <charconv>
#include <optional>
#include <string_view>
#include <utility>

#include "suggest.h"
#include "yaml_reader.h"

namespace rotorwake::cli {
namespace {

struct Segment {
  std::string name;                  // a key or an item name
  std::optional<std::size_t> index;  // or a list index
};

std::optional<std::size_t> ParseIndex(std::string_view text) {
  std::size_t index = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), index);
  if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size()) {
    return std::nullopt;
  }
  return index;
}

// "a.b[2].c" → a, b, [2], c; an all-digit piece ("maneuver.0") is an index too.
std::optional<std::vector<Segment>> SplitPath(std::string_view path) {
  std::vector<Segment> segments;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t dot = std::min(path.find('.', start), path.size());
    std::string_view piece = path.substr(start, dot - start);
    const std::size_t bracket = piece.find('[');
    const std::string_view head = piece.substr(0, bracket);
    if (!head.empty()) {
      if (const auto index = ParseIndex(head)) {
        segments.push_back({std::string(head), index});
      } else {
        segments.push_back({std::string(head), std::nullopt});
      }
    } else if (bracket == std::string_view::npos || bracket != 0 || segments.empty()) {
      return std::nullopt;  // empty piece, or a path that starts with [i]
    }
    std::string_view rest = bracket == std::string_view::npos ? "" : piece.substr(bracket);
    while (!rest.empty()) {
      const std::size_t close = rest.find(']');
      if (rest.front() != '[' || close == std::string_view::npos) return std::nullopt;
      const auto index = ParseIndex(rest.substr(1, close - 1));
      if (!index) return std::nullopt;
      segments.push_back({std::string(rest.substr(0, close + 1)), index});
      rest.remove_prefix(close + 1);
    }
    start = dot + 1;
  }
  if (segments.empty()) return std::nullopt;
  return segments;
}

std::string Describe(const YAML::Node& node) {
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  return "a value";
}

// Puts `value` at `path` under `root`; returns the canonical path (list items by name) of what
// the override brought in — the outermost mapping it had to create, else the path itself — or
// reports and returns nullopt.
std::optional<std::string> Apply(const std::string& path, const YAML::Node& value, YAML::Node* root,
                                 CaseDiagnostics* diagnostics) {
  const auto fail = [&](std::string message) -> std::optional<std::string> {
    diagnostics->ErrorAtLine(0, path, std::move(message));
    return std::nullopt;
  };
  const std::optional<std::vector<Segment>> segments = SplitPath(path);
  if (!segments)
    return fail("not a dotted key path (e.g. numerics.dpsi_deg or rotors.main.blades)");
  if (!root->IsDefined() || root->IsNull()) *root = YAML::Node(YAML::NodeType::Map);
  if (!root->IsMap()) return fail("the case is not a mapping of keys");
  YAML::Node current;
  current.reset(*root);
  std::string canonical;
  std::optional<std::string> created;  // outermost mapping this override created
  for (std::size_t s = 0; s < segments->size(); ++s) {
    const Segment& segment = (*segments)[s];
    const bool last = s + 1 == segments->size();
    if (current.IsMap()) {
      if (segment.index && segment.name.front() == '[') {
        return fail("`" + canonical + "` is a mapping, not a list; it has no item " + segment.name);
      }
      canonical += (canonical.empty() ? "" : ".") + segment.name;
      if (last) {
        current[segment.name] = value;
        return created.value_or(canonical);
      }
      const YAML::Node existing = std::as_const(current)[segment.name];
      if (!existing.IsDefined() || existing.IsNull()) {
        current[segment.name] = YAML::Node(YAML::NodeType::Map);
        if (!created) created = canonical;
      }
      YAML::Node next = current[segment.name];
      current.reset(next);
      continue;
    }
    if (current.IsSequence()) {
      std::size_t item = current.size();
      if (segment.index) {
        if (*segment.index >= current.size()) {
          return fail("`" + canonical + "` has " + std::to_string(current.size()) +
                      " items; there is no item " + std::to_string(*segment.index));
        }
        item = *segment.index;
      } else {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < current.size(); ++i) {
          const YAML::Node entry = std::as_const(current)[i];
          if (!entry.IsMap()) continue;  // a plain value has no name (and no subscript)
          const YAML::Node name = entry["name"];
          if (!name.IsDefined() || !name.IsScalar()) continue;
          names.push_back(name.Scalar());
          if (name.Scalar() == segment.name) item = i;
        }
        if (item == current.size()) {
          std::string message = "no item named `" + segment.name + "` in `" + canonical + "`";
          if (const auto nearest = NearestName(segment.name, names)) {
            message += " (did you mean `" + *nearest + "`?)";
          } else if (!names.empty()) {
            message += " (items: " + JoinNames(names) + ")";
          }
          return fail(std::move(message));
        }
      }
      canonical = ItemPath(canonical, std::as_const(current)[item], item);
      if (last) {
        current[item] = value;
        return created.value_or(canonical);
      }
      YAML::Node next = current[item];
      current.reset(next);
      continue;
    }
    return fail("`" + canonical + "` is " + Describe(current) + ", so it has no `" + segment.name +
                "`");
  }
  return created.value_or(canonical);
}

}  // namespace

void ApplySetOverrides(const std::vector<std::string>& arguments, YAML::Node* root,
                       CaseDiagnostics* diagnostics) {
  for (const std::string& argument : arguments) {
    const std::string source = "--set " + argument;
    const std::size_t equals = argument.find('=');
    const std::string path = argument.substr(0, equals);
    diagnostics->AttributePath(path, source);
    if (equals == std::string::npos || path.empty()) {
      diagnostics->ErrorAtLine(0, path, "expected key=value, e.g. numerics.dpsi_deg=2.5");
      continue;
    }
    const std::string text = argument.substr(equals + 1);
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      diagnostics->ErrorAtLine(0, path, "cannot read `" + text + "` as a YAML value: " + e.msg);
      continue;
    }
    if (const auto canonical = Apply(path, value, root, diagnostics)) {
      diagnostics->AttributePath(*canonical, source);
    }
  }
}

}  // namespace rotorwake::cli
