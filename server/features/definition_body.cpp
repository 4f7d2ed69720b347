#include "server/features/definition_body.hpp"

#include <optional>

#include "grammar/syntax/scanner.hpp"

namespace mgf::lsp {

std::uint32_t definition_body_end(std::string_view text, std::uint32_t begin, std::uint32_t line) {
  syntax::Scanner scanner(text);
  scanner.seek(begin, line);
  syntax::LogicalLine l;
  if (!scanner.next(l) || l.blank()) return begin;
  const std::optional<syntax::Entity> definition = syntax::find_entity(l.tokens[0].text(text));
  std::uint32_t end = l.end;
  if (!definition) return end;
  while (scanner.next(l)) {
    if (l.blank()) continue;
    const std::optional<syntax::Entity> e = syntax::find_entity(l.tokens[0].text(text));
    if (e == syntax::Entity::Comment) continue;  // a comment between fields is inside the body
    if (!e || (l.tokens.size() >= 3 && l.tokens[2].text(text) == "=") ||
        !continues_body(*definition, *e))
      break;
    end = l.end;
  }
  return end;
}

}  // namespace mgf::lsp
