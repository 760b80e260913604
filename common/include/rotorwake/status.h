#pragma once
// The outcome of an operation in any module: ok, or a code and a message that says what failed
// and where (the file, the key, the step, the filament). Returned as data, never thrown and never
// printed by the library; [[nodiscard]] so that no caller drops a failure. Iterative solvers
// return a Summary instead (trim, identification; Ceres' style), which says how they ended.
#include <string>
#include <string_view>
#include <utility>

namespace rotorwake {

class [[nodiscard]] Status {
 public:
  enum class Code {
    kOk,
    kInvalidInput,      // the caller's data or options (a case, a series, initial filaments)
    kNumericalFailure,  // the computation diverged: a blow-up, a value that is not finite
    kUnavailable,       // a missing facility (no GL device, no ffmpeg): callers may skip
    kInterrupted,       // refused by a stop request; the state is unchanged
    kFailed,            // any other failure: a file that cannot be written, a GL error
  };

  Status() = default;  // ok
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return {Code::kFailed, std::move(message)}; }
  static Status InvalidInput(std::string message) {
    return {Code::kInvalidInput, std::move(message)};
  }
  static Status NumericalFailure(std::string message) {
    return {Code::kNumericalFailure, std::move(message)};
  }
  static Status Unavailable(std::string message) {
    return {Code::kUnavailable, std::move(message)};
  }
  static Status Interrupted(std::string message) {
    return {Code::kInterrupted, std::move(message)};
  }

  bool ok() const { return code_ == Code::kOk; }
  Code code() const { return code_; }
  // Empty when ok; otherwise what failed and where.
  const std::string& message() const { return message_; }
  // The same failure with "<context>: " before its message (ok stays ok).
  Status WithContext(std::string_view context) const {
    if (ok()) return *this;
    std::string text(context);
    text.append(": ").append(message_);
    return {code_, std::move(text)};
  }

 private:
  Status(Code code, std::string message) : code_(code), message_(std::move(message)) {}

  Code code_ = Code::kOk;
  std::string message_;
};

}  // namespace rotorwake
