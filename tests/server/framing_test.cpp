#include "server/transport/framing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace mgf::lsp {
namespace {

// Reads every frame of `input`, handing the reader at most `chunk` bytes per call.
std::vector<Frame> read_all(const std::string& input, std::size_t chunk,
                            std::size_t limit = kDefaultMaxMessageBytes) {
  std::size_t at = 0;
  MessageReader reader(
      [&](char* buffer, std::size_t size) {
        const std::size_t n = std::min({size, chunk, input.size() - at});
        std::copy_n(input.data() + at, n, buffer);
        at += n;
        return n;
      },
      limit);
  std::vector<Frame> frames;
  for (;;) {
    Frame f = reader.next();
    const bool end = f.status == FrameStatus::EndOfInput || f.status == FrameStatus::TruncatedInput;
    frames.push_back(std::move(f));
    if (end) break;
  }
  EXPECT_EQ(reader.next().status, FrameStatus::EndOfInput) << "the reader must stay at the end";
  return frames;
}

TEST(Framing, EveryByteSplitYieldsTheSameMessages) {
  const std::string input = frame_message(R"({"a":1})") + frame_message("") +
                            frame_message(std::string(300, 'x')) +
                            "Content-Type: application/vscode-jsonrpc; charset=utf-8\r\n"
                            "content-length: 2\r\n\r\n{}";
  for (std::size_t chunk = 1; chunk <= input.size(); ++chunk) {
    const auto frames = read_all(input, chunk);
    ASSERT_EQ(frames.size(), 5u) << "chunk " << chunk;
    EXPECT_EQ(frames[0].body, R"({"a":1})");
    EXPECT_EQ(frames[1].body, "");
    EXPECT_EQ(frames[2].body, std::string(300, 'x'));
    EXPECT_EQ(frames[3].body, "{}");
    for (int i = 0; i < 4; ++i) EXPECT_EQ(frames[i].status, FrameStatus::Message);
    EXPECT_EQ(frames[4].status, FrameStatus::EndOfInput);
  }
}

TEST(Framing, AcceptsBareLineFeedsAndBlankLinesBetweenMessages) {
  const auto frames = read_all("\r\n\nContent-Length: 3\n\nabc\r\nContent-Length:  1 \r\n\r\nz", 7);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].body, "abc");
  EXPECT_EQ(frames[1].body, "z");
}

TEST(Framing, BodyBytesAreCountedNotCharacters) {
  const std::string body = "{\"t\":\"\xc3\xa9\xf0\x9f\x98\x80\"}";  // é and an emoji
  const auto frames = read_all(frame_message(body) + frame_message("1"), 3);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].body, body);
  EXPECT_EQ(frames[1].body, "1");
}

TEST(Framing, MalformedHeadersAreReportedAndSkipped) {
  const std::string good = frame_message("ok");
  struct Case {
    std::string header;
    std::string error;
  } cases[] = {
      {"Content-Length: abc\r\n\r\n", "invalid Content-Length 'abc'"},
      {"Content-Length: -5\r\n\r\n", "invalid Content-Length '-5'"},
      {"Content-Length: 12x\r\n\r\n", "invalid Content-Length '12x'"},
      {"Content-Length:\r\n\r\n", "invalid Content-Length ''"},
      {"Content-Type: text/plain\r\n\r\n", "message header without Content-Length"},
      {"garbage\r\n\r\n", "malformed header line 'garbage' (no ':')"},
      {"Content-Length: 1\r\nContent-Length: 2\r\n\r\n", "conflicting Content-Length headers"},
      {"Content-Length: 99999999999999999999999\r\n\r\n",
       "invalid Content-Length '99999999999999999999999'"},
  };
  for (const Case& c : cases) {
    const auto frames = read_all(c.header + good, 5);
    ASSERT_EQ(frames.size(), 3u) << c.header;
    EXPECT_EQ(frames[0].status, FrameStatus::BadHeader) << c.header;
    EXPECT_EQ(frames[0].error, c.error);
    EXPECT_EQ(frames[1].status, FrameStatus::Message) << "resynchronised after " << c.header;
    EXPECT_EQ(frames[1].body, "ok");
  }
}

// A bad header's body, of unknown length, is skipped up to the next message's header (which
// follows it without a line end): the next message is read, at any chunk size, whatever the
// body's size, also when the body spells the header's name.
TEST(Framing, TheBodyOfABadHeaderIsSkippedToTheNextMessage) {
  const std::string good = frame_message("ok");
  const std::string small = R"({"jsonrpc":"2.0","id":1,"method":"initialize"})";
  const std::string large = "{\"text\":\"" + std::string(100000, 'x') + "\"}";
  for (const std::string& header : {std::string("Content-Length: abc\r\n\r\n"),
                                    std::string("Content-Length: 1\r\nContent-Length: 2\r\n\r\n"),
                                    std::string("Content-Type: x\r\n\r\n")})
    for (const std::string* body : {&small, &large})
      for (std::size_t chunk : {1, 7, 4096}) {
        if (chunk == 1 && body == &large) continue;
        const auto frames = read_all(header + *body + good + good, chunk);
        ASSERT_EQ(frames.size(), 4u) << header << " chunk " << chunk;
        EXPECT_EQ(frames[0].status, FrameStatus::BadHeader);
        EXPECT_EQ(frames[1].body, "ok") << header << " chunk " << chunk;
        EXPECT_EQ(frames[2].body, "ok");
        EXPECT_EQ(frames[3].status, FrameStatus::EndOfInput);
      }
  const auto frames = read_all("Content-Length: x\r\n\r\n{\"t\":\"content-length: 5\"}" + good, 3);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[1].body, "ok");
  // A bad header at the end of the input, with a body and no message after it: a clean end.
  const auto last = read_all(good + "Content-Length: x\r\n\r\n{}", 5);
  ASSERT_EQ(last.size(), 3u);
  EXPECT_EQ(last[2].status, FrameStatus::EndOfInput);
}

TEST(Framing, OverlongHeaderIsBadAndBounded) {
  const std::string header = "X-Junk: " + std::string(20000, 'a') + "\r\n\r\n";
  const auto frames = read_all(header + frame_message("ok"), 4096);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].status, FrameStatus::BadHeader);
  EXPECT_EQ(frames[0].error, "message header longer than 8192 bytes");
  EXPECT_EQ(frames[1].body, "ok");
}

TEST(Framing, OversizedBodyIsDiscardedAndTheStreamContinues) {
  const std::string input = frame_message(std::string(1000, 'b')) + frame_message("next");
  const auto frames = read_all(input, 64, /*limit=*/999);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].status, FrameStatus::TooLarge);
  EXPECT_EQ(frames[0].error,
            "message of 1000 bytes exceeds the limit of 999 bytes; its body is skipped");
  EXPECT_TRUE(frames[0].body.empty());
  EXPECT_EQ(frames[1].body, "next");
}

TEST(Framing, TruncatedInput) {
  auto frames = read_all("Content-Length: 10\r\n\r\nabc", 2);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].status, FrameStatus::TruncatedInput);
  EXPECT_EQ(frames[0].error, "input ended inside a message body");
  frames = read_all(frame_message("a") + "Content-Len", 3);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].status, FrameStatus::TruncatedInput);
  EXPECT_EQ(frames[1].error, "input ended inside a message header");
  // Oversized and truncated: said as soon as the header is read, then the input's end.
  frames = read_all("Content-Length: 5000\r\n\r\n", 1, 10);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].status, FrameStatus::TooLarge);
  EXPECT_EQ(frames[1].status, FrameStatus::TruncatedInput);
  EXPECT_EQ(frames[1].error, "input ended inside the body of the message over the limit");
}

TEST(Framing, AnOversizedMessageIsReportedBeforeItsBodyArrives) {
  // The reader must not wait for a body of a gigabyte before saying that it will skip it.
  std::string input = "Content-Length: 1000000000000\r\n\r\n";
  std::size_t reads = 0;
  MessageReader reader([&](char* buf, std::size_t cap) -> std::size_t {
    ++reads;
    if (input.empty()) return 0;
    const std::size_t n = std::min(cap, input.size());
    std::memcpy(buf, input.data(), n);
    input.erase(0, n);
    return n;
  });
  const Frame f = reader.next();
  EXPECT_EQ(f.status, FrameStatus::TooLarge);
  EXPECT_EQ(reads, 1u);
}

// Bodies of a mebibyte and more are read straight into their own buffer: the same frames under
// any split of the input, whatever was buffered with the header, and room to grow as a document.
TEST(Framing, LargeBodiesUnderAnySplit) {
  std::string big(3u << 20, 'x');
  for (std::size_t i = 0; i < big.size(); i += 4093) big[i] = static_cast<char>('a' + i % 26);
  const std::string at_threshold(1u << 20, 'y');
  const std::string input = frame_message("s") + frame_message(big) + frame_message("t") +
                            frame_message(at_threshold) + frame_message(big) + frame_message("u");
  for (const std::size_t chunk : {std::size_t{1} << 20, std::size_t{65536}, std::size_t{4099},
                                  std::size_t{7}, input.size()}) {
    const auto frames = read_all(input, chunk);
    ASSERT_EQ(frames.size(), 7u) << "chunk " << chunk;
    EXPECT_EQ(frames[0].body, "s");
    EXPECT_TRUE(frames[1].body == big) << "chunk " << chunk;
    EXPECT_EQ(frames[2].body, "t");
    EXPECT_TRUE(frames[3].body == at_threshold) << "chunk " << chunk;
    EXPECT_TRUE(frames[4].body == big) << "chunk " << chunk;
    EXPECT_EQ(frames[5].body, "u");
    EXPECT_EQ(frames[6].status, FrameStatus::EndOfInput);
    EXPECT_GE(frames[1].body.capacity(), big.size() + big.size() / 64 + 256)
        << "a document made of the body edits without copying it first";
    EXPECT_LE(frames[1].body.capacity(), big.size() + big.size() / 32)
        << "the head room is what a document asks for, not more";
  }
  // The whole input in one read, then ended inside a large body.
  const std::string cut = frame_message(big).substr(0, 2u << 20);
  for (const std::size_t chunk : {std::size_t{5}, cut.size()}) {
    const auto frames = read_all(frame_message("a") + cut, chunk);
    ASSERT_EQ(frames.size(), 2u);
    EXPECT_EQ(frames[0].body, "a");
    EXPECT_EQ(frames[1].status, FrameStatus::TruncatedInput);
    EXPECT_EQ(frames[1].error, "input ended inside a message body");
    EXPECT_TRUE(frames[1].body.empty());
  }
}

TEST(Framing, EmptyInputIsACleanEnd) {
  const auto frames = read_all("", 1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].status, FrameStatus::EndOfInput);
}

TEST(Framing, FrameMessage) {
  EXPECT_EQ(frame_message("{}"), "Content-Length: 2\r\n\r\n{}");
}

}  // namespace
}  // namespace mgf::lsp
