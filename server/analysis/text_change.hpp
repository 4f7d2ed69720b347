// What edits changed in a text since an earlier version of it: the documents layer records it,
// and a layout reuse (layout_edit.hpp) uses it instead of comparing the two texts.
#pragma once

#include <cstdint>

namespace mgf::lsp::analysis {

// The current text's bytes [begin, end) replaced the earlier text's [begin, end - growth); every
// other byte is the same (shifted by `growth` after the change). `line` is the current text's
// line (LF, CR LF or a lone CR ending lines) that contains `begin`.
struct TextChange {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  std::int64_t growth = 0;
  std::uint32_t line = 0;
};

}  // namespace mgf::lsp::analysis
