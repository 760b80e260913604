#pragma once
// "Did you mean …?" for misspelt case keys, enum values, rotor and channel names: the candidate
// nearest by edit distance, when it is near enough to be a plausible typo.
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace rotorwake::cli {

// Optimal-string-alignment distance: insertions, deletions, substitutions and transpositions of
// adjacent characters each cost 1 ("raduis" → "radius" is 1).
int EditDistance(std::string_view a, std::string_view b);

// The candidate nearest to `word` if its distance is at most max(2, |word| / 3) and smaller than
// |word| (so short nonsense is not "corrected"); ties go to the first candidate.
std::optional<std::string> NearestName(std::string_view word,
                                       std::span<const std::string> candidates);

// `text` in backticks, as messages quote keys and values.
std::string Quote(std::string_view text);

// "a, b, c" for messages that list the allowed values.
std::string JoinNames(std::span<const std::string> names);

}  // namespace rotorwake::cli
