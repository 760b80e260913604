#pragma once
// Text form of doubles for every output file: the shortest string that parses back to the same
// double (std::to_chars), so CSV/XML outputs round-trip exactly and stay deterministic.
#include <string>
#include <string_view>

namespace rotorwake::cli {

// Appends e.g. "0.1", "-2.5e-07", "nan", "inf" (std::to_chars shortest round-trip form).
void AppendShortestDouble(double value, std::string* out);
std::string FormatShortestDouble(double value);

// Parses a whole field as a double (std::from_chars, so "nan"/"inf" too); surrounding blanks and
// one leading '+' are accepted. Returns false if anything else is left over or nothing parses.
bool ParseDouble(std::string_view text, double* value);

}  // namespace rotorwake::cli
