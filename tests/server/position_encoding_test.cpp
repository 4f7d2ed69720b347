#include "server/protocol/position_encoding.hpp"

#include <gtest/gtest.h>

namespace mgf::lsp {
namespace {

constexpr auto U16 = PositionEncoding::Utf16;
constexpr auto U8 = PositionEncoding::Utf8;

TEST(PositionEncoding, Negotiation) {
  EXPECT_EQ(negotiate_position_encoding(Json::object()), U16);
  EXPECT_EQ(
      negotiate_position_encoding(Json::parse(R"({"general":{"positionEncodings":["utf-16"]}})")),
      U16);
  EXPECT_EQ(negotiate_position_encoding(
                Json::parse(R"({"general":{"positionEncodings":["utf-32","utf-8","utf-16"]}})")),
            U8);
  EXPECT_EQ(
      negotiate_position_encoding(Json::parse(R"({"general":{"positionEncodings":"utf-8"}})")), U16)
      << "a malformed offer is no offer";
  EXPECT_EQ(encoding_name(U8), "utf-8");
  EXPECT_EQ(encoding_name(U16), "utf-16");
}

// "aé😀b": a (1 byte), é (2 bytes, 1 unit), 😀 (4 bytes, 2 units), b.
const std::string_view kLine =
    "a\xc3\xa9\xf0\x9f\x98\x80"
    "b";

TEST(PositionEncoding, Utf16Columns) {
  EXPECT_EQ(to_client_column(kLine, 0, U16), 0u);
  EXPECT_EQ(to_client_column(kLine, 1, U16), 1u);
  EXPECT_EQ(to_client_column(kLine, 3, U16), 2u);
  EXPECT_EQ(to_client_column(kLine, 7, U16), 4u);
  EXPECT_EQ(to_client_column(kLine, 8, U16), 5u);
  EXPECT_EQ(to_client_column(kLine, 100, U16), 5u) << "past the end: the end";
  EXPECT_EQ(to_client_column(kLine, 2, U16), 1u) << "inside é: its start";
  EXPECT_EQ(to_client_column(kLine, 5, U16), 2u) << "inside the emoji: its start";

  EXPECT_EQ(to_byte_column(kLine, 0, U16), 0u);
  EXPECT_EQ(to_byte_column(kLine, 2, U16), 3u);
  EXPECT_EQ(to_byte_column(kLine, 3, U16), 3u) << "between the surrogates: the character's start";
  EXPECT_EQ(to_byte_column(kLine, 4, U16), 7u);
  EXPECT_EQ(to_byte_column(kLine, 5, U16), 8u);
  EXPECT_EQ(to_byte_column(kLine, 99, U16), 8u) << "past the end: the line's length";
}

TEST(PositionEncoding, Utf8ColumnsAreBytesSnappedToCharacters) {
  EXPECT_EQ(to_client_column(kLine, 3, U8), 3u);
  EXPECT_EQ(to_client_column(kLine, 2, U8), 1u);
  EXPECT_EQ(to_byte_column(kLine, 7, U8), 7u);
  EXPECT_EQ(to_byte_column(kLine, 5, U8), 3u);
  EXPECT_EQ(to_byte_column(kLine, 50, U8), 8u);
}

TEST(PositionEncoding, InvalidBytesCountOneUnitEach) {
  // A stray continuation byte, a truncated sequence, an overlong form and a surrogate encoding.
  const std::string_view bad = "\x80x\xe2\x82y\xc0\xafz\xed\xa0\x80";
  EXPECT_EQ(to_client_column(bad, static_cast<std::uint32_t>(bad.size()), U16), bad.size());
  for (std::uint32_t i = 0; i <= bad.size(); ++i) {
    EXPECT_EQ(to_client_column(bad, i, U16), i);
    EXPECT_EQ(to_byte_column(bad, i, U16), i);
  }
}

TEST(PositionEncoding, RoundTripOnEveryCharacterBoundary) {
  const std::string line = "p \xe4\xb8\xad 1 \xf0\x90\x80\x80 \xc3\xbc\xff end";
  for (auto enc : {U8, U16})
    for (std::uint32_t b = 0; b <= line.size(); ++b) {
      const std::uint32_t c = to_client_column(line, b, enc);
      const std::uint32_t back = to_byte_column(line, c, enc);
      EXPECT_LE(back, b);
      EXPECT_EQ(to_client_column(line, back, enc), c);
    }
}

}  // namespace
}  // namespace mgf::lsp
