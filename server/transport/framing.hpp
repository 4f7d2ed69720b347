// JSON-RPC message framing over a byte stream: the LSP base protocol's `Content-Length` headers.
//
// The reader never touches a file descriptor: it pulls bytes through an injected function, so
// tests and the fuzz target can feed any split of the input (one byte at a time, a whole
// transcript at once) and production code passes a wrapper around read(2). It only frames; what
// the body means is the dispatcher's business. Every failure is a value, not an exception, and the
// reader always resynchronises on the next header block, so one bad message never ends a session.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace mgf::lsp {

// Reads up to `size` bytes into `buffer`; returns how many were read, 0 at end of input. May
// block. Must not throw (a read error is reported as end of input).
using ReadFunction = std::function<std::size_t(char* buffer, std::size_t size)>;

// Writes all of `bytes`. Called with complete framed messages only, one call per message.
using WriteFunction = std::function<void(std::string_view bytes)>;

// Bodies larger than this are refused by default. It must hold a `didOpen` of the largest document
// we serve (the 100 MB benchmark mesh, plus JSON escaping), and is the server's memory bound for a
// single message.
inline constexpr std::size_t kDefaultMaxMessageBytes = 256u << 20;

// Header blocks longer than this are malformed (real clients send about 60 bytes).
inline constexpr std::size_t kMaxHeaderBytes = 8192;

enum class FrameStatus {
  Message,         // `body` holds one complete message body
  EndOfInput,      // clean end: the input ended between messages
  TruncatedInput,  // the input ended inside a header block or a body (the bytes are discarded)
  BadHeader,       // malformed header block (no/invalid Content-Length, unparsable line, too
                   // long); it was skipped up to its blank line and `error` says why, and the
                   // next call skips what follows (the body, of unknown length) up to the next
                   // `Content-Length` header
  TooLarge,        // Content-Length above the limit; the next call reads and discards the body
                   // (first, so that this is known before the body has arrived)
};

struct Frame {
  FrameStatus status = FrameStatus::EndOfInput;
  std::string body;   // with Message
  std::string error;  // with BadHeader, TooLarge, TruncatedInput: a one-line description
};

class MessageReader {
 public:
  // `read` is called from whichever thread calls next(); the reader keeps no other resources.
  explicit MessageReader(ReadFunction read,
                         std::size_t max_message_bytes = kDefaultMaxMessageBytes);

  // Reads the next frame. After EndOfInput or TruncatedInput every further call returns
  // EndOfInput. Headers are case-insensitive; lines may end in CR LF (as the spec says) or a bare
  // LF (as some hand-written clients send); `Content-Type` and unknown headers are ignored.
  Frame next();

 private:
  bool fill();                               // reads more bytes; false at end of input
  bool read_header_line(std::string& line);  // false at end of input
  bool skip_body(std::size_t length);
  bool resync();  // skips to the next `Content-Length`; false at end of input
  bool read_large_body(std::size_t length, std::string& body);  // false at end of input

  ReadFunction read_;
  std::size_t max_message_bytes_;
  std::string buffer_;   // bytes read but not consumed: buffer_[pos_, size)
  std::string scratch_;  // what read_ fills
  std::size_t pos_ = 0;
  bool eof_ = false;
  std::size_t skip_pending_ = 0;  // the body of a message over the limit, still to be skipped
  bool resync_pending_ = false;   // the body after a bad header, still to be skipped
};

// `Content-Length: N\r\n\r\n` followed by `body`.
std::string frame_message(std::string_view body);

}  // namespace mgf::lsp
