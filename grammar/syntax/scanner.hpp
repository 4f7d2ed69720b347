// The scanner splits a buffer into logical lines and their words (REFERENCE.md §1.1–1.4).
//
// * Physical lines end at LF, CR LF or a lone CR (all three are MGF line ends; the file's own
//   choice is recorded so that portability rules can report it).
// * A backslash immediately before a line end joins the next physical line; the join counts as
//   white space. A backslash anywhere else is an ordinary byte.
// * Words are maximal runs of bytes other than space, TAB, VT, FF and the line ends.
//
// Every byte of the buffer belongs to exactly one logical line: consecutive lines tile it
// ([begin, next) ranges). Tokens keep their physical line, byte column and byte span. The scanner
// never fails and never allocates per token: it reuses two token vectors in turn.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "grammar/source_range.hpp"
#include "grammar/syntax/lexical.hpp"

namespace mgf::syntax {

struct Token {
  std::uint32_t offset = 0;  // byte offset in the buffer
  std::uint32_t length = 0;
  std::uint32_t line = 0;    // physical line, 0-based
  std::uint32_t column = 0;  // byte column on that line, 0-based
  TokenClass cls = TokenClass::Other;
  std::uint8_t flags = 0;  // TokenFlag bits

  std::string_view text(std::string_view buffer) const { return buffer.substr(offset, length); }
  Position start() const { return {line, column, offset}; }
  Position end() const { return {line, column + length, offset + length}; }
  Range range() const { return {start(), end()}; }
};

enum class LineEnd : std::uint8_t { None, Lf, CrLf, Cr };

// A backslash continuation inside a logical line.
struct Continuation {
  Position backslash;  // where the backslash is
  LineEnd line_end;    // the line end it joins across
};

// Facts about a logical line that rules need and that are cheap to collect while scanning.
enum LineFlag : std::uint8_t {
  kLineHasNul = 1 << 0,
  kLineNonAscii = 1 << 1,     // some byte >= 0x80
  kLineInvalidUtf8 = 1 << 2,  // ... and they do not form valid UTF-8
  kLineStrayBackslash = 1 << 3,
};

struct LogicalLine {
  std::uint32_t begin = 0;            // offset of the first byte
  std::uint32_t end = 0;              // offset after the last content byte (before the line end)
  std::uint32_t next = 0;             // offset after the line end: begin of the next logical line
  std::uint32_t first_line = 0;       // physical line of `begin`
  std::uint32_t last_line = 0;        // physical line of `end`
  std::uint32_t last_line_start = 0;  // offset where the last physical line starts
  LineEnd line_end = LineEnd::None;   // how the last physical line ends
  std::uint8_t flags = 0;             // LineFlag bits
  Position first_nul{};               // valid with kLineHasNul
  Position first_non_ascii{};         // valid with kLineNonAscii
  Position first_bad_utf8{};          // valid with kLineInvalidUtf8
  Position stray_backslash{};         // valid with kLineStrayBackslash
  // Words; tokens[0] is the keyword. Valid until the second next() after the one that read the
  // line, so that a caller can read one line ahead.
  std::span<const Token> tokens;
  std::span<const Continuation> continuations;  // valid as long as `tokens`

  bool blank() const { return tokens.empty(); }
  // Byte length the reference parser's line limit counts: content, continuations, line ends.
  std::uint32_t byte_length() const { return next - begin; }
  Position start() const { return {first_line, 0, begin}; }
  Position stop() const { return {last_line, end - last_line_start, end}; }
};

struct LineEndCounts {
  std::uint32_t lf = 0, crlf = 0, cr = 0;
  Position first_cr{};  // the first lone CR, valid when cr > 0
};

class Scanner {
 public:
  // `text` must stay alive while the scanner and the lines it returns are used. Buffers of
  // kMaxBufferBytes (4 GiB - 1) or more are outside the tools' bounds; callers reject them first.
  explicit Scanner(std::string_view text);

  // Reads the next logical line into `out`. Returns false, leaving `out` untouched, when the
  // buffer is exhausted. An empty buffer has no lines; a final line end starts no new line. The
  // line's words stay valid through the following call too (see LogicalLine::tokens).
  bool next(LogicalLine& out);

  // Restarts at `offset` (which must be the begin of a logical line), numbering its first
  // physical line `line`. Used by incremental analysis.
  void seek(std::uint32_t offset, std::uint32_t line);

  const LineEndCounts& line_ends() const { return line_ends_; }

 private:
  std::string_view text_;
  std::uint32_t pos_ = 0;
  std::uint32_t line_ = 0;
  LineEndCounts line_ends_;
  std::vector<Token> tokens_[2];  // two lines' worth, used in turn
  std::vector<Continuation> continuations_[2];
  unsigned buffer_ = 0;
};

inline constexpr std::uint64_t kMaxBufferBytes = 0xffff'ffffull;

}  // namespace mgf::syntax
