// Which lines belong to a definition (`c`/`m`/`v name =`): the field lines that follow it, which
// the outline and folding both show as the definition's body. A vertex's `p` and `n`; a colour's
// `cxy`, `cspec`, `cct`, `cmix`; a material's fields, and its colour (`c`, `c name`, and that
// colour's fields). Another definition, or any other entity, ends the body; blank lines do not.
#pragma once

#include <cstdint>
#include <string_view>

#include "grammar/entities.hpp"

namespace mgf::lsp {

// Whether a line of entity `line` continues the body of a definition of kind `definition`
// (Color, Material or Vertex). A line that defines a name (`K name =`) never does.
inline bool continues_body(syntax::Entity definition, syntax::Entity line) {
  using syntax::Entity;
  const bool color_field =
      line == Entity::Cxy || line == Entity::Cspec || line == Entity::Cct || line == Entity::Cmix;
  switch (definition) {
    case Entity::Vertex:
      return line == Entity::Point || line == Entity::Normal;
    case Entity::Color:
      return color_field;
    case Entity::Material:
      switch (line) {
        case Entity::Sides:
        case Entity::Rd:
        case Entity::Td:
        case Entity::Ed:
        case Entity::Rs:
        case Entity::Ts:
        case Entity::Ir:
        case Entity::Color:
          return true;
        default:
          return color_field;
      }
    default:
      return false;
  }
}

// The end offset of the body of the definition whose logical line starts at `begin` (on
// physical line `line`) in `text`: the end of its last field line, or of the definition's own
// line when no field follows. Reads only the lines of the body and the one after it.
std::uint32_t definition_body_end(std::string_view text, std::uint32_t begin, std::uint32_t line);

}  // namespace mgf::lsp
