#pragma once
// Base64 (RFC 4648 §4, standard alphabet, '=' padding) for the inline binary arrays of VTK XML
// files. The decoder exists so tests (and tools) can read those arrays back.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rotorwake::cli {

// Appends the encoding of `bytes` to `out`.
void AppendBase64(std::span<const std::uint8_t> bytes, std::string* out);
std::string Base64Encode(std::span<const std::uint8_t> bytes);

// Decodes `text` (length a multiple of 4, padding only at the end). Returns false on any
// character outside the alphabet or misplaced padding; `bytes` is then unspecified.
bool Base64Decode(std::string_view text, std::vector<std::uint8_t>* bytes);

}  // namespace rotorwake::cli
