#pragma once
// A string as one single-quoted POSIX shell word, for tests that run the executable through
// std::system.
#include <string>

namespace rotorwake::testing {

inline std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

}  // namespace rotorwake::testing
