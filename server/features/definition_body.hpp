// Which lines belong to a definition (`c`/`m`/`v name =`): the field lines that follow it, which
// the outline and folding both show as the definition's body. A vertex's `p` and `n`; a colour's
// `cxy`, `cspec`, `cct`, `cmix`; a material's fields, and its colour (`c`, `c name`, and that
// colour's fields). Another definition, or any other entity, ends the body; blank lines and
// comments do not.
#pragma once

#include <cstdint>
#include <string_view>

#include "grammar/entities.hpp"

namespace mgf::lsp {

// Whether a line of entity `line` continues the body of a definition of kind `definition`
// (Color, Material or Vertex): an entity that sets only that context (from the entity table), and
// for a material also its colour (`c`, `c name` and the colour's fields). A line that defines a
// name (`K name =`) never does; callers check that.
inline bool continues_body(syntax::Entity definition, syntax::Entity line) {
  using syntax::Entity;
  if (line == Entity::Color) return definition == Entity::Material;
  const syntax::EntitySpec& spec = syntax::entity_spec(line);
  if (spec.shape == syntax::ShapeKind::ContextControl) return false;
  const std::uint8_t body = definition == Entity::Vertex  ? syntax::kVertexContext
                            : definition == Entity::Color ? syntax::kColorContext
                            : definition == Entity::Material
                                ? syntax::kMaterialContext | syntax::kColorContext
                                : 0;
  return (spec.writes & body) != 0 && (spec.writes & ~body) == 0;
}

// The end offset of the body of the definition whose logical line starts at `begin` (on
// physical line `line`) in `text`: the end of its last field line, or of the definition's own
// line when no field follows. Reads only the lines of the body and the one after it.
std::uint32_t definition_body_end(std::string_view text, std::uint32_t begin, std::uint32_t line);

}  // namespace mgf::lsp
