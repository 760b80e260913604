#include "case_diagnostics.h"

#include <yaml-cpp/yaml.h>

namespace rotorwake::cli {
namespace {

// `key` is `path` or lies below it ("a.b" covers "a.b", "a.b.c" and "a.b[0]", not "a.bc").
bool Covers(const std::string& path, const std::string& key) {
  if (key.size() < path.size() || key.compare(0, path.size(), path) != 0) return false;
  return key.size() == path.size() || key[path.size()] == '.' || key[path.size()] == '[';
}

}  // namespace

std::string FormatCaseError(const CaseError& error) {
  // append() rather than operator+ chains: g++ 12 reports a false -Wrestrict on the latter.
  std::string text = error.source;
  if (error.line > 0) text.append(":").append(std::to_string(error.line));
  text.append(": ");
  if (!error.key.empty()) text.append(error.key).append(": ");
  text.append(error.message);
  return text;
}

void CaseDiagnostics::AttributePath(std::string path, std::string source) {
  attributions_.emplace_back(std::move(path), std::move(source));
}

void CaseDiagnostics::Error(const YAML::Node& where, std::string key, std::string message) {
  ErrorAtLine(LineOf(where), std::move(key), std::move(message));
}

void CaseDiagnostics::ErrorAtLine(int line, std::string key, std::string message) {
  errors_.push_back(Locate(line, std::move(key), std::move(message)));
}

void CaseDiagnostics::Warning(const YAML::Node& where, std::string key, std::string message) {
  warnings_.push_back(Locate(LineOf(where), std::move(key), std::move(message)));
}

CaseError CaseDiagnostics::Locate(int line, std::string key, std::string message) const {
  CaseError error{file_, line, std::move(key), std::move(message)};
  for (auto it = attributions_.rbegin(); it != attributions_.rend(); ++it) {
    if (Covers(it->first, error.key)) {
      error.source = it->second;
      error.line = 0;
      break;
    }
  }
  return error;
}

int LineOf(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;
  const YAML::Mark mark = node.Mark();
  return mark.line < 0 ? 0 : mark.line + 1;
}

}  // namespace rotorwake::cli
