#include "grammar/syntax/scanner.hpp"

#include <array>

#include "grammar/syntax/word_class.hpp"
#include "grammar/utf8.hpp"

namespace mgf::syntax {
namespace {

// Returns the offset of the first byte that does not start a valid UTF-8 sequence, or npos.
constexpr std::size_t kNpos = static_cast<std::size_t>(-1);
std::size_t first_invalid_utf8(const unsigned char* p, std::size_t n) {
  const std::string_view s(reinterpret_cast<const char*>(p), n);
  for (std::size_t i = 0; i < n;) {
    const std::size_t len = utf8::sequence_length(s, i);
    if (len == 0) return i;
    i += len;
  }
  return kNpos;
}

}  // namespace

Scanner::Scanner(std::string_view text) : text_(text) {
  // Continuations are rare and grow on demand: two allocations per scanner, as with one buffer.
  for (auto& t : tokens_) t.reserve(64);
}

void Scanner::seek(std::uint32_t offset, std::uint32_t line) {
  pos_ = offset;
  line_ = line;
}

bool Scanner::next(LogicalLine& out) {
  const auto* const data = reinterpret_cast<const unsigned char*>(text_.data());
  const auto* const end = data + text_.size();
  const auto* p = data + pos_;
  if (p >= end) return false;
  // The buffers of the line before stay as they are, for the caller that holds two lines.
  std::vector<Token>& tokens = tokens_[buffer_];
  std::vector<Continuation>& continuations = continuations_[buffer_];
  buffer_ ^= 1;

  tokens.clear();
  continuations.clear();
  out.begin = pos_;
  out.first_line = line_;
  out.flags = 0;
  bool bad_bytes = false;  // some word holds a byte outside printable ASCII

  for (;;) {  // one physical line per iteration
    const auto* const line_start = p;
    const auto line_start_offset = static_cast<std::uint32_t>(line_start - data);
    const std::size_t first_token_of_line = tokens.size();

    // Words. Before the last word-ending byte of the buffer a word cannot run off the end, so
    // that loop needs no bounds check; only a word at the very end takes the checked loop.
    for (;;) {
      std::uint8_t sep = detail::kWordByte;
      while (p < end && (sep = detail::kSeparator[*p]) == detail::kBlankByte) ++p;
      if (p == end || sep != detail::kWordByte) break;
      const auto* const w = p;
      Token t;
      t.offset = static_cast<std::uint32_t>(w - data);
      t.line = line_;
      t.column = t.offset - line_start_offset;
      p += detail::clean_prefix(p, static_cast<std::size_t>(end - p));
      detail::Classified c{TokenClass::Other, false};
      if (p < end && detail::kSeparator[*p] == detail::kWordByte) {
        // A byte outside printable ASCII: the rest of the word is taken byte by byte, and the
        // line gets a closer look for NUL and encoding problems below.
        bad_bytes = true;
        while (p < end && detail::kSeparator[*p] == detail::kWordByte) ++p;
      } else {
        const auto n = static_cast<std::size_t>(p - w);
        c = p < end ? detail::classify_clean<true>(w, n) : detail::classify_clean<false>(w, n);
      }
      t.length = static_cast<std::uint32_t>(p - w);
      t.cls = c.cls;
      if (c.check_range)
        t.flags = detail::number_range_flags({reinterpret_cast<const char*>(w), t.length});
      tokens.push_back(t);
    }

    LineEnd line_end = LineEnd::None;
    std::uint32_t end_len = 0;
    if (p < end) {
      if (*p == '\n') {
        line_end = LineEnd::Lf;
        end_len = 1;
        ++line_ends_.lf;
      } else if (p + 1 < end && p[1] == '\n') {
        line_end = LineEnd::CrLf;
        end_len = 2;
        ++line_ends_.crlf;
      } else {
        line_end = LineEnd::Cr;
        end_len = 1;
        if (line_ends_.cr++ == 0)
          line_ends_.first_cr = {line_, static_cast<std::uint32_t>(p - line_start),
                                 static_cast<std::uint32_t>(p - data)};
      }
    }

    // A backslash right before the line end is the last byte of the last word: take it out,
    // and classify what is left of the word again (rare).
    const bool continued = line_end != LineEnd::None && p > line_start && p[-1] == '\\';
    const bool has_word_here = tokens.size() > first_token_of_line;
    if (continued) {
      Token& last = tokens.back();
      const auto bs = static_cast<std::uint32_t>(p - 1 - data);
      continuations.push_back({{line_, bs - line_start_offset, bs}, line_end});
      if (--last.length == 0) {
        tokens.pop_back();
      } else {
        const WordClass wc = classify_word(text_.substr(last.offset, last.length));
        last.cls = wc.cls;
        last.flags = wc.flags;
      }
    } else if (has_word_here && !(out.flags & kLineStrayBackslash)) {
      // A physical line whose last word ends in a backslash that continues nothing: blanks
      // follow it, or it is the last byte of the buffer.
      const Token& last = tokens.back();
      const std::uint32_t bs = last.offset + last.length - 1;
      if (data[bs] == '\\') {
        out.flags |= kLineStrayBackslash;
        out.stray_backslash = {line_, bs - line_start_offset, bs};
      }
    }

    if (continued) {
      p += end_len;
      ++line_;
      continue;
    }
    out.end = static_cast<std::uint32_t>(p - data);
    out.last_line = line_;
    out.last_line_start = line_start_offset;
    out.line_end = line_end;
    p += end_len;
    if (line_end != LineEnd::None) ++line_;
    break;
  }

  out.next = static_cast<std::uint32_t>(p - data);
  pos_ = out.next;

  if (bad_bytes) {
    // Rare: find the first offending bytes for precise diagnostics. Positions are computed from
    // the tokens, which carry their physical line.
    for (const Token& t : tokens) {
      const auto* w = data + t.offset;
      for (std::uint32_t k = 0; k < t.length; ++k) {
        const Position at{t.line, t.column + k, t.offset + k};
        if (w[k] == 0 && !(out.flags & kLineHasNul)) {
          out.flags |= kLineHasNul;
          out.first_nul = at;
        }
        if (w[k] >= 0x80 && !(out.flags & kLineNonAscii)) {
          out.flags |= kLineNonAscii;
          out.first_non_ascii = at;
        }
      }
      if ((out.flags & kLineNonAscii) && !(out.flags & kLineInvalidUtf8)) {
        const std::size_t bad = first_invalid_utf8(w, t.length);
        if (bad != kNpos) {
          out.flags |= kLineInvalidUtf8;
          out.first_bad_utf8 = {t.line, t.column + static_cast<std::uint32_t>(bad),
                                t.offset + static_cast<std::uint32_t>(bad)};
        }
      }
    }
  }

  out.tokens = tokens;
  out.continuations = continuations;
  return true;
}

}  // namespace mgf::syntax
