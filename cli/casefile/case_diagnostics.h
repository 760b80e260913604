#pragma once
// Errors found in a case file or in its --set overrides, each naming where it is (file and
// 1-based line, or the --set argument), the dotted key and what was expected (docs/design.md §8
// "errors
// that say where"). The loader collects them all instead of stopping at the first.
#include <string>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}

namespace rotorwake::cli {

struct CaseError {
  std::string source;  // the case file's path, or the "--set key=value" argument
  int line = 0;        // 1-based; 0 when there is no line (a --set value, a file that won't open)
  std::string key;     // dotted path, e.g. "rotors.main.radius_m"; empty for the whole file
  std::string message;
};

// "FILE:LINE: key: message", leaving out the line when it is 0 and the key when it is empty.
std::string FormatCaseError(const CaseError& error);

class CaseDiagnostics {
 public:
  explicit CaseDiagnostics(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  // Errors at `path` or below it were put there by an override: they name `source`, not the file.
  // The latest attribution that covers a key wins, as the latest --set does.
  void AttributePath(std::string path, std::string source);

  // An error located at `where` (its line; none if the node has no mark).
  void Error(const YAML::Node& where, std::string key, std::string message);
  void ErrorAtLine(int line, std::string key, std::string message);

  bool has_errors() const { return !errors_.empty(); }
  const std::vector<CaseError>& errors() const { return errors_; }
  std::vector<CaseError> TakeErrors() { return std::move(errors_); }

  // What is valid but probably not meant (a supersonic tip): located like an error, not one.
  void Warning(const YAML::Node& where, std::string key, std::string message);
  std::vector<CaseError> TakeWarnings() { return std::move(warnings_); }

 private:
  CaseError Locate(int line, std::string key, std::string message) const;
  std::string file_;
  std::vector<std::pair<std::string, std::string>> attributions_;  // (path, source)
  std::vector<CaseError> errors_;
  std::vector<CaseError> warnings_;
};

// 1-based line of a node, 0 when it is undefined or has no mark.
int LineOf(const YAML::Node& node);

}  // namespace rotorwake::cli
