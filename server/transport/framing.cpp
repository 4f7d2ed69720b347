#include "server/transport/framing.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <utility>

#include "grammar/model/huge_pages.hpp"

namespace mgf::lsp {
namespace {

constexpr std::size_t kChunk = 64 * 1024;
// Bodies from this size on are read straight into their own buffer, not through buffer_: each
// byte is then copied from the kernel once (a 100 MB didOpen was copied twice more).
constexpr std::size_t kDirectBodyBytes = 1 << 20;

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return (x | 0x20) == (y | 0x20);
         });
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Printable excerpt of a header line for error messages.
std::string excerpt(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += (c >= 0x20 && c < 0x7f) ? c : '?';
  if (s.size() > 40) out += "...";
  return out;
}

}  // namespace

MessageReader::MessageReader(ReadFunction read, std::size_t max_message_bytes)
    : read_(std::move(read)), max_message_bytes_(max_message_bytes) {}

bool MessageReader::fill() {
  if (eof_) return false;
  if (pos_ > 0 && pos_ == buffer_.size()) {
    buffer_.clear();
    pos_ = 0;
  } else if (pos_ > kChunk) {
    buffer_.erase(0, pos_);
    pos_ = 0;
  }
  // Read into a fixed scratch area: growing buffer_ for each read would zero-fill 64 KiB per
  // call, which for the small messages of an editing session costs more than the message.
  if (scratch_.empty()) scratch_.resize(kChunk);
  const std::size_t got = std::min(read_(scratch_.data(), kChunk), kChunk);
  buffer_.append(scratch_.data(), got);
  if (got == 0) eof_ = true;
  return got > 0;
}

bool MessageReader::read_header_line(std::string& line) {
  line.clear();
  for (;;) {
    const auto start = buffer_.begin() + static_cast<std::ptrdiff_t>(pos_);
    const auto nl = std::find(start, buffer_.end(), '\n');
    if (nl != buffer_.end()) {
      line.append(start, nl);
      pos_ = static_cast<std::size_t>(nl - buffer_.begin()) + 1;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return true;
    }
    // Keep an over-long line bounded: remember only what the error message needs.
    if (line.size() < kMaxHeaderBytes) line.append(start, buffer_.end());
    pos_ = buffer_.size();
    if (!fill()) return false;
  }
}

bool MessageReader::skip_body(std::size_t length) {
  while (length > 0) {
    if (pos_ == buffer_.size() && !fill()) return false;
    const std::size_t take = std::min(length, buffer_.size() - pos_);
    pos_ += take;
    length -= take;
  }
  return true;
}

// After a header that could not be used, the length of the body that follows is unknown. A body
// ends where the next message's header begins, with no line end between them, so the reader
// skips to the next `Content-Length: digits` line end, wherever it starts: one bad header costs
// its own message, not the next one too (which a read of the body as header lines swallowed).
bool MessageReader::resync() {
  static constexpr std::string_view kName = "content-length";
  // Whether the bytes from `j` on complete a header line of a length: 1 yes, 0 no, -1 not known
  // until more bytes are read.
  const auto length_line = [&](std::size_t j) {
    const std::size_t limit = j + kMaxHeaderBytes;
    const auto at = [&](std::size_t k) {
      return k < buffer_.size() ? static_cast<int>(static_cast<unsigned char>(buffer_[k])) : -1;
    };
    const auto blanks = [&] {
      while (j < limit && (at(j) == ' ' || at(j) == '\t')) ++j;
    };
    blanks();
    if (at(j) != ':') return at(j) < 0 && j < limit ? -1 : 0;
    ++j;
    blanks();
    std::size_t digits = 0;
    for (; at(j) >= '0' && at(j) <= '9' && digits <= 20; ++j) ++digits;
    if (at(j) < 0 && j < limit) return -1;
    if (digits == 0 || digits > 20) return 0;
    blanks();
    if (at(j) == '\r') ++j;
    return at(j) == '\n' ? 1 : at(j) < 0 && j < limit ? -1 : 0;
  };
  for (;;) {
    std::size_t i = pos_;
    for (; i + kName.size() <= buffer_.size(); ++i) {
      if ((buffer_[i] | 0x20) != 'c' ||
          !iequals(std::string_view(buffer_).substr(i, kName.size()), kName))
        continue;
      const int verdict = length_line(i + kName.size());
      if (verdict > 0) {
        pos_ = i;
        return true;
      }
      if (verdict < 0) break;  // decided once more is read
    }
    // From the undecided candidate, or the last bytes, which may begin the name.
    pos_ = i;
    if (!fill()) {
      pos_ = buffer_.size();  // (the rest was that body's)
      return false;
    }
  }
}

Frame MessageReader::next() {
  Frame frame;
  if (std::exchange(resync_pending_, false) && !resync()) return frame;  // EndOfInput
  if (skip_pending_ > 0) {
    const std::size_t n = std::exchange(skip_pending_, 0);
    if (!skip_body(n)) {
      frame.status = FrameStatus::TruncatedInput;
      frame.error = "input ended inside the body of the message over the limit";
      return frame;
    }
  }
  std::string line;
  std::string problem;
  bool have_length = false;
  std::size_t length = 0;
  std::size_t header_bytes = 0;
  bool any_line = false;

  for (;;) {
    if (!read_header_line(line)) {
      // End of input: clean between messages, truncated inside a header block.
      const bool partial = any_line || !line.empty();
      frame.status = partial ? FrameStatus::TruncatedInput : FrameStatus::EndOfInput;
      if (partial) frame.error = "input ended inside a message header";
      return frame;
    }
    header_bytes += line.size() + 1;
    if (line.empty()) {
      if (!any_line) continue;  // tolerate blank lines between messages
      break;
    }
    any_line = true;
    if (!problem.empty()) continue;  // already malformed: skip to the blank line
    if (header_bytes > kMaxHeaderBytes) {
      problem = "message header longer than 8192 bytes";
      continue;
    }
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) {
      problem = "malformed header line '" + excerpt(line) + "' (no ':')";
      continue;
    }
    const std::string_view name = trim(std::string_view(line).substr(0, colon));
    const std::string_view value = trim(std::string_view(line).substr(colon + 1));
    if (!iequals(name, "Content-Length")) continue;
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), n);
    if (ec != std::errc() || end != value.data() + value.size() || value.empty()) {
      problem = "invalid Content-Length '" + excerpt(value) + "'";
      continue;
    }
    if (have_length && n != length) {
      problem = "conflicting Content-Length headers";
      continue;
    }
    have_length = true;
    length = n;
  }

  if (problem.empty() && !have_length) problem = "message header without Content-Length";
  if (!problem.empty()) {
    frame.status = FrameStatus::BadHeader;
    frame.error = std::move(problem);
    resync_pending_ = true;
    return frame;
  }
  if (length > max_message_bytes_) {
    // Said at once, before the body is skipped (by the next call): a client that sent a wrong
    // length learns why the server reads on without answering.
    frame.error = "message of " + std::to_string(length) + " bytes exceeds the limit of " +
                  std::to_string(max_message_bytes_) + " bytes; its body is skipped";
    skip_pending_ = length;
    frame.status = FrameStatus::TooLarge;
    return frame;
  }
  if (length >= kDirectBodyBytes) {
    if (!read_large_body(length, frame.body)) {
      frame.body.clear();
      frame.status = FrameStatus::TruncatedInput;
      frame.error = "input ended inside a message body";
      return frame;
    }
    frame.status = FrameStatus::Message;
    return frame;
  }
  frame.body.reserve(length);
  while (frame.body.size() < length) {
    if (pos_ == buffer_.size() && !fill()) {
      frame.body.clear();
      frame.status = FrameStatus::TruncatedInput;
      frame.error = "input ended inside a message body";
      return frame;
    }
    const std::size_t take = std::min(length - frame.body.size(), buffer_.size() - pos_);
    frame.body.append(buffer_, pos_, take);
    pos_ += take;
  }
  frame.status = FrameStatus::Message;
  return frame;
}

bool MessageReader::read_large_body(std::size_t length, std::string& body) {
  // Room for a document to grow by editing without a copy: a large body is nearly always a
  // didOpen whose text is decoded in place and becomes the document's buffer, which wants 1/64
  // of head room and 256 bytes (Document::capacity_for); the text is never longer than the body.
  // Huge pages: on a virtual machine each fresh 4 KiB page is a fault that costs more than
  // filling it. A std::string cannot grow uninitialised, so the buffer is grown (zero-filled)
  // a piece at a time just ahead of the read that overwrites it: the zeros stay in the cache,
  // and the faults happen while the writer refills the pipe, not all before the first read
  // (zero-filling 100 MB at once took 16-20 ms, or 190 ms in memory the host had not backed yet,
  // with the writer stalled behind it).
  constexpr std::size_t kPiece = std::size_t{1} << 20;  // the pipe's size (stdio.cpp)
  body.reserve(length + length / 64 + 256);
  model::advise_huge_pages(body.data(), body.capacity());
  const std::size_t buffered = std::min(length, buffer_.size() - pos_);
  body.append(buffer_, pos_, buffered);
  pos_ += buffered;
  // body.size() is how far it has been grown: each byte is zero-filled once, whatever the reads
  // return (a pipe may hand over a few bytes at a time).
  for (std::size_t got = buffered; got < length;) {
    if (eof_) return false;
    if (got == body.size()) body.resize(std::min(length, got + kPiece));
    const std::size_t room = body.size() - got;
    const std::size_t n = std::min(read_(body.data() + got, room), room);
    if (n == 0) {
      eof_ = true;
      return false;
    }
    got += n;
  }
  return true;
}

std::string frame_message(std::string_view body) {
  std::string out = "Content-Length: " + std::to_string(body.size()) + "\r\n\r\n";
  out.append(body);
  return out;
}

}  // namespace mgf::lsp
