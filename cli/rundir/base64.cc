#include "base64.h"

#include <array>

namespace rotorwake::cli {
namespace {

constexpr std::string_view kAlphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// Inverse of kAlphabet; -1 for characters outside it.
constexpr std::array<int, 256> MakeDecodeTable() {
  std::array<int, 256> table{};
  table.fill(-1);
  for (std::size_t i = 0; i < kAlphabet.size(); ++i) {
    table[static_cast<unsigned char>(kAlphabet[i])] = static_cast<int>(i);
  }
  return table;
}
constexpr std::array<int, 256> kDecodeTable = MakeDecodeTable();

}  // namespace

void AppendBase64(std::span<const std::uint8_t> bytes, std::string* out) {
  out->reserve(out->size() + (bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  // Each 3 input bytes become 4 six-bit digits, most significant first.
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t group = (std::uint32_t{bytes[i]} << 16) |
                                (std::uint32_t{bytes[i + 1]} << 8) | std::uint32_t{bytes[i + 2]};
    out->push_back(kAlphabet[(group >> 18) & 63]);
    out->push_back(kAlphabet[(group >> 12) & 63]);
    out->push_back(kAlphabet[(group >> 6) & 63]);
    out->push_back(kAlphabet[group & 63]);
  }
  const std::size_t rest = bytes.size() - i;
  if (rest == 0) return;
  // 1 byte left → 2 digits + "=="; 2 bytes left → 3 digits + "=".
  std::uint32_t group = std::uint32_t{bytes[i]} << 16;
  if (rest == 2) group |= std::uint32_t{bytes[i + 1]} << 8;
  out->push_back(kAlphabet[(group >> 18) & 63]);
  out->push_back(kAlphabet[(group >> 12) & 63]);
  out->push_back(rest == 2 ? kAlphabet[(group >> 6) & 63] : '=');
  out->push_back('=');
}

std::string Base64Encode(std::span<const std::uint8_t> bytes) {
  std::string text;
  AppendBase64(bytes, &text);
  return text;
}

bool Base64Decode(std::string_view text, std::vector<std::uint8_t>* bytes) {
  bytes->clear();
  if (text.size() % 4 != 0) return false;
  bytes->reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    const int padding = (text[i + 3] == '=') + (text[i + 2] == '=');
    if (padding > 0 && !last) return false;
    if (text[i + 2] == '=' && text[i + 3] != '=') return false;
    std::uint32_t group = 0;
    for (int k = 0; k < 4 - padding; ++k) {
      const int digit = kDecodeTable[static_cast<unsigned char>(text[i + k])];
      if (digit < 0) return false;
      group |= static_cast<std::uint32_t>(digit) << (18 - 6 * k);
    }
    bytes->push_back(static_cast<std::uint8_t>(group >> 16));
    if (padding < 2) bytes->push_back(static_cast<std::uint8_t>(group >> 8));
    if (padding < 1) bytes->push_back(static_cast<std::uint8_t>(group));
  }
  return true;
}

}  // namespace rotorwake::cli
