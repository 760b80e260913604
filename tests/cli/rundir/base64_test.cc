// Base64: RFC 4648 §10 test vectors (exact), and decode(encode(x)) == x for every length and
// byte value so the VTK arrays decode to the bytes written.
#include "base64.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rotorwake::cli {
namespace {

std::vector<std::uint8_t> Bytes(const std::string& text) {
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

TEST(Base64, MatchesRfc4648TestVectors) {
  const std::vector<std::pair<std::string, std::string>> vectors = {{"", ""},
                                                                    {"f", "Zg=="},
                                                                    {"fo", "Zm8="},
                                                                    {"foo", "Zm9v"},
                                                                    {"foob", "Zm9vYg=="},
                                                                    {"fooba", "Zm9vYmE="},
                                                                    {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(Base64Encode(Bytes(plain)), encoded) << plain;
    std::vector<std::uint8_t> decoded;
    ASSERT_TRUE(Base64Decode(encoded, &decoded)) << encoded;
    EXPECT_EQ(decoded, Bytes(plain)) << encoded;
  }
}

TEST(Base64, RoundTripsEveryByteValueAtEveryPaddingLength) {
  for (std::size_t length = 0; length <= 260; ++length) {
    std::vector<std::uint8_t> bytes(length);
    for (std::size_t i = 0; i < length; ++i) bytes[i] = static_cast<std::uint8_t>(255 - i % 256);
    const std::string encoded = Base64Encode(bytes);
    EXPECT_EQ(encoded.size(), (length + 2) / 3 * 4);
    std::vector<std::uint8_t> decoded;
    ASSERT_TRUE(Base64Decode(encoded, &decoded));
    EXPECT_EQ(decoded, bytes) << "length " << length;
  }
}

TEST(Base64, RejectsMalformedText) {
  std::vector<std::uint8_t> decoded;
  EXPECT_FALSE(Base64Decode("Zg=", &decoded));       // length not a multiple of 4
  EXPECT_FALSE(Base64Decode("Zg==Zm9v", &decoded));  // padding before the end
  EXPECT_FALSE(Base64Decode("Z===", &decoded));      // too much padding
  EXPECT_FALSE(Base64Decode("Zm=v", &decoded));      // '=' then a digit
  EXPECT_FALSE(Base64Decode("Zm9*", &decoded));      // outside the alphabet
}

}  // namespace
}  // namespace rotorwake::cli
