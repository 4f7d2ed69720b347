#include "server/protocol/message_parser.hpp"

#include <gtest/gtest.h>

#include <random>

namespace mgf::lsp {
namespace {

// The fast path must give exactly what nlohmann gives, for valid and invalid bodies alike.
void expect_same(const std::string& body) {
  const Json reference = Json::parse(body, nullptr, false);
  const Json fast = parse_message(body);
  ASSERT_EQ(fast.is_discarded(), reference.is_discarded()) << body.substr(0, 120);
  if (!reference.is_discarded()) {
    EXPECT_EQ(fast, reference) << body.substr(0, 120);
  }
}

std::string long_text(std::size_t n, const std::string& unit) {
  std::string s;
  while (s.size() < n) s += unit;
  return s;
}

TEST(MessageParser, LongStringsWithEveryEscape) {
  const std::string text = long_text(
      9000,
      "v a =\\n\\tp 0 0 0\\r\\n# \\\"q\\\" \\\\ \\/ \\b\\f \\u00e9 \\ud83d\\ude00 caf\xc3\xa9 ");
  const std::string body =
      R"({"jsonrpc":"2.0","method":"textDocument/didOpen","params":{"textDocument":)"
      R"({"uri":"file:///a.mgf","languageId":"mgf","version":1,"text":")" +
      text + R"("}}})";
  expect_same(body);
  const std::size_t before = parse_message_fast_paths();
  const Json j = parse_message(body);
  EXPECT_EQ(parse_message_fast_paths(), before + 1) << "the fast path was taken";
  const std::string& decoded = j["params"]["textDocument"]["text"].get_ref<const std::string&>();
  EXPECT_EQ(decoded.substr(0, 16), "v a =\n\tp 0 0 0\r\n");
  EXPECT_NE(decoded.find("\xf0\x9f\x98\x80"), std::string::npos)
      << "the surrogate pair became one emoji";
}

TEST(MessageParser, SeveralLongStringsInArraysAndObjects) {
  const std::string a = long_text(5000, "abc "), b = long_text(7000, "x\\ny ");
  const std::size_t before = parse_message_fast_paths();
  expect_same(R"({"contentChanges":[{"text":")" + a + R"("},{"range":null,"text":")" + b +
              R"("}],"short":"s"})");
  EXPECT_EQ(parse_message_fast_paths(), before + 1);
  expect_same(R"([")" + a + R"(",")" + a + R"(",1,2.5,-3,true,null])");
}

TEST(MessageParser, InvalidBodiesFailExactlyAsNlohmannFails) {
  const std::string a = long_text(5000, "abc ");
  for (const std::string& bad : {
           R"({"text":")" + a + "\x01" + R"("})",          // raw control character
           R"({"text":")" + a + "\xc3" + R"("})",          // truncated UTF-8
           R"({"text":")" + a + "\xed\xa0\x80" + R"("})",  // encoded surrogate
           R"({"text":")" + a + R"(\ud800"})",             // lone high surrogate
           R"({"text":")" + a + R"(\udc00 "})",            // lone low surrogate
           R"({"text":")" + a + R"(\x"})",                 // unknown escape
           R"({"text":")" + a + R"(\u12g4"})",             // bad hex
           R"({"text":")" + a,                             // unterminated
           R"({"text":")" + a + R"(" "x":1})",             // structure error after a long string
           R"({"text":")" + a + R"("}})",
       })
    expect_same(bad);
}

TEST(MessageParser, LongKeysAndPlaceholderLookalikesTakeTheSlowPath) {
  const std::string a = long_text(5000, "k");
  expect_same(R"({")" + a + R"(":")" + a + R"("})");
  expect_same(R"({"a":")" + a + R"(","b":"\u0000mgfls-long-string-0"})");
  expect_same(R"({"a":")" + a + R"(","b":"\u0000\u006dgfls-long-string-0"})");
  expect_same(R"({"a":")" + a + R"(","b":"\u0000mgfls-long-string-x"})");
  // A long key and a lookalike value together: as many lookalikes as long values.
  expect_same(R"({")" + a + R"(":1,"b":"\u0000\u006dgfls-long-string-0","c":")" + a + R"("})");
  expect_same(R"({"c":")" + a + R"(",")" + a + R"(":"\u0000\u006dgfls-long-string-1"})");
}

TEST(MessageParser, TheFirstLongStringIsDecodedInPlace) {
  // Long strings with escapes first, last and in the middle of the body, several per body.
  const std::string a = long_text(6000, "p 1 2 3\\n\\t"), b = long_text(4500, "\\u00e9\\\\ ");
  for (const std::string& body : {
           R"({"text":")" + a + R"("})",
           R"([")" + a + R"(",")" + b + R"(",")" + a + R"("])",
           R"({"x":{"y":[1,")" + b + R"("]},"z":")" + a + R"(","w":"short"})",
       }) {
    const std::size_t before = parse_message_fast_paths();
    expect_same(body);
    EXPECT_EQ(parse_message_fast_paths(), before + 1) << body.substr(0, 40);
  }
}

TEST(MessageParser, RandomDocumentsRoundTrip) {
  std::mt19937 rng(7);
  const std::string alphabet =
      std::string("ab \t\n\r\"\\/\x01\x7f") + "\xc3\xa9" + "\xf0\x9f\x98\x80" + "\xe2\x82\xac";
  for (int i = 0; i < 200; ++i) {
    std::string text;
    const std::size_t n = kLongStringBytes + 100 + rng() % 6000;
    while (text.size() < n) {
      const std::size_t k = rng() % 5;
      text += k == 0   ? std::string(1, alphabet[rng() % 11])
              : k == 1 ? "\xc3\xa9"
              : k == 2 ? "\xf0\x9f\x98\x80"
                       : "sph a 1";
    }
    const Json message = {{"jsonrpc", "2.0"}, {"id", i}, {"params", {{"text", text}, {"n", i}}}};
    std::string body =
        message.dump(i % 2 ? -1 : 2, ' ', i % 3 == 0);  // some with \u escapes for all non-ASCII
    expect_same(body);
    const std::size_t before = parse_message_fast_paths();
    EXPECT_EQ(parse_message(body), message);
    EXPECT_EQ(parse_message_fast_paths(), before + 1);
  }
}

// The scan that finds a literal's end also validates it eight bytes at a time: every byte that
// ends a plain run (quote, backslash, control, non-ASCII) and its plain neighbours (0x20, 0x7F)
// at every position within a word, in short literals and in the long one of a long body. A
// valid body must take the fast path (a plain byte taken for a special one would fall back to
// nlohmann, unseen by the comparison alone).
TEST(MessageParser, SpecialBytesAtEveryAlignment) {
  struct Special {
    std::string text;
    bool valid;
  };
  const Special specials[] = {
      {"\\\"", true},     {"\\\\", true},  {"\\n", true},  {"\\u00e9", true},
      {"\xc3\xa9", true}, {" ", true},     {"\x7f", true}, {"~", true},
      {"!", true},        {"\x1f", false}, {"\t", false},  {"\xff", false},
      {"\xc3", false},    {"\\x", false},  {"\"", false},  {"\\ud800", false}};
  const std::string filler = long_text(kLongStringBytes + 10, "abc ");
  for (const Special& special : specials)
    for (std::size_t at = 0; at < 24; ++at) {
      std::string content(kLongStringBytes + 50, 'a');
      content.insert(at, special.text);
      content.insert(content.size() - at, special.text);
      const std::string short_content = std::string(at, 'b') + special.text + std::string(9, 'c');
      for (const std::string& body : {"{\"k\":\"" + content + "\",\"n\":[1,\"b\"]}",
                                      "{\"s\":\"" + short_content + "\",\"t\":\"" + filler + "\"}",
                                      "{\"" + short_content + "\":1,\"t\":\"" + filler + "\"}"}) {
        const std::size_t before = parse_message_fast_paths();
        expect_same(body);
        if (special.valid) {
          EXPECT_EQ(parse_message_fast_paths(), before + 1)
              << "fast path for " << special.text << " at " << at;
        }
      }
    }
}

// The placeholder's text in a message must not be mistaken for one of ours, in a short string,
// a long one, or a key; escaped once more it is ordinary text.
TEST(MessageParser, PlaceholderLookalikes) {
  const std::string filler = long_text(kLongStringBytes + 10, "abc ");
  const std::string lookalike = "\\u0000mgfls-long-string-0";
  for (const std::string& body : {
           "{\"a\":\"" + lookalike + "\",\"t\":\"" + filler + "\"}",
           "{\"t\":\"" + filler + lookalike + "\"}",
           "{\"" + lookalike + "\":\"" + filler + "\"}",
           "{\"a\":\"\\" + lookalike + "\",\"t\":\"" + filler + "\"}",
           "{\"t\":\"" + filler + "\",\"u\":\"" + filler + "\",\"a\":\"" + lookalike + "1\"}",
           // A duplicate key drops one of our placeholders and keeps a lookalike spelled
           // otherwise: the counts would agree, and only the NUL gives it away.
           "{\"a\":\"" + filler + "\",\"a\":\"\\u0000\\u006dgfls-long-string-0\"}",
           "{\"a\":\"" + filler + "\",\"a\":\"\\u0000mgfls-long-string-0\"}",
       }) {
    expect_same(body);
    const Json j = parse_message(body);
    ASSERT_FALSE(j.is_discarded());
  }
}

TEST(MessageParser, ShortBodiesAndGarbage) {
  for (const char* s :
       {"", "{", "{}", "[1,2]", "\"x\"", "nul", R"({"a":"\ud83d\ude00"})", "{\"a\":1}  x"})
    expect_same(s);
  // Long bodies that end inside a literal, or inside an escape.
  const std::string filler = long_text(kLongStringBytes + 10, "abc ");
  for (const std::string& body : {"{\"t\":\"" + filler, "{\"t\":\"" + filler + "\\",
                                  "{\"t\":\"" + filler + "\\u00", "{\"a\":\"x\",\"t\":\"" + filler})
    expect_same(body);
}

}  // namespace
}  // namespace mgf::lsp
