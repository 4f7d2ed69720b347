// What the entity table says about the line under a cursor, shared by hover, completion and
// signature help: the logical line and the word the cursor is in, the slot an argument fills,
// the signature of an argument list as written (one argument active), and a keyword's
// documentation. Pure functions of the text; no model.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/entities.hpp"
#include "grammar/model/model.hpp"
#include "grammar/syntax/scanner.hpp"
#include "server/documents/line_table.hpp"

namespace mgf::lsp {

// One display word of a signature.
struct SigWord {
  std::string text;
  bool active = false;
  const syntax::ArgSlot* slot = nullptr;  // the slot the word stands for, when known
};

// The slot an argument fills, and its label in the signature ("v4", "rad1").
struct SlotPick {
  const syntax::ArgSlot* slot = nullptr;
  std::string label;
};

// "`cone` v1 **rad1** v2 rad2"; a long list is elided around the active word.
std::string render_signature(std::string_view keyword, const std::vector<SigWord>& words);

// The slot of argument `index` (0-based, after the keyword) of a Fixed or Variadic entity whose
// line has `nargs` arguments, and the signature of that line (appended to `sig`) with the
// argument active. A variadic line too short for its minimum is read from the left.
SlotPick positional_slot(const syntax::EntitySpec& spec, std::size_t index, std::size_t nargs,
                         std::vector<SigWord>& sig);

// Operand names of a transform option, from its signature ("-t dx dy dz" -> dx, dy, dz).
std::vector<std::string_view> operand_names(std::string_view signature);

// The keyword's documentation: summary, signature, description (markdown).
std::string keyword_markdown(const syntax::EntitySpec& spec);

// The logical line that holds a cursor, and where in it the cursor is.
struct CursorLine {
  std::vector<syntax::Token> words;  // of the logical line; words[0] is the keyword
  std::uint32_t begin = 0;           // where the logical line begins (the cursor when none does)
  // The word the cursor is in or just after (`in_word`), else the index a word typed at the
  // cursor would get (the number of words before it).
  std::size_t index = 0;
  bool in_word = false;
  std::uint32_t word_begin = 0;  // where that word begins (the cursor when there is none yet)
  std::uint32_t cursor = 0;

  // The word's text up to the cursor.
  std::string_view prefix(std::string_view text) const {
    return text.substr(word_begin, cursor - word_begin);
  }
  // Whether no word follows the one at the cursor (the end of the line is being typed).
  bool at_end() const { return index + 1 >= words.size(); }
  bool is_comment(std::string_view text) const {
    return !words.empty() && words[0].text(text).starts_with('#');
  }
};

// The cursor at byte `offset` of `text` (whose line table is `lines`): nullopt only for a text
// too large for the scanner or an offset past its end. Any text is valid input.
std::optional<CursorLine> cursor_line(std::string_view text, const LineTable& lines,
                                      std::uint32_t offset);

// What the word at a cursor can be, from the entity table (the model supplies names).
enum class Expect : std::uint8_t {
  Nothing,          // a number, free text, or an unknown keyword's argument
  Keyword,          // the first word of a line
  Name,             // a name of `kind`: c/m/v names and templates, vertices of geometry, cmix
  Equals,           // the `=` of `c name =`
  Path,             // the file of `i` (MGF) or `ies` (photometry)
  TransformOption,  // a transform option of `xf`, `i` or `ies` (`-m` too where allowed)
};
struct Expectation {
  Expect what = Expect::Nothing;
  std::optional<syntax::Entity> entity;  // the line's entity (when index > 0 and known)
  model::NameKind name_kind = model::NameKind::Vertex;  // Name: which names
  bool multiplier_allowed = false;                      // TransformOption: `-m` may come here
};
Expectation expectation_at(std::string_view text, const CursorLine& c);

}  // namespace mgf::lsp
