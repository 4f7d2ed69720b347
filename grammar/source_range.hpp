// Positions inside the engine: a 0-based physical line, a 0-based byte column on that line, and
// the byte offset from the start of the buffer. Conversion to an editor's encoding (UTF-16 by
// default) happens once, in server/ (ARCHITECTURE invariant 4).
#pragma once

#include <cstdint>

namespace mgf {

struct Position {
  std::uint32_t line = 0;    // 0-based physical line
  std::uint32_t column = 0;  // 0-based byte column on that physical line
  std::uint32_t offset = 0;  // byte offset in the buffer

  friend bool operator==(const Position&, const Position&) = default;
};

// Half-open byte range [start, end). `end` may lie on a later physical line when a range covers a
// continued logical line.
struct Range {
  Position start;
  Position end;

  friend bool operator==(const Range&, const Range&) = default;
};

}  // namespace mgf
