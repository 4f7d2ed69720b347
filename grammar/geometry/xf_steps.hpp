// Bridge from the syntax layer's transform words to the numerics: converts the steps that
// syntax::parse_transform_words() returns (an option and the index of its word) into XfSteps with
// their operands as numbers. Header-only on purpose: it uses the syntax layer's number conversion,
// which lives in mgf_grammar, and mgf_grammar is the library that links mgf_geometry, so an
// out-of-line definition here would make the two libraries depend on each other.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "grammar/entities.hpp"
#include "grammar/geometry/transform.hpp"
#include "grammar/syntax/lexical.hpp"
#include "grammar/syntax/scanner.hpp"
#include "grammar/syntax/transform_words.hpp"

namespace mgf::geometry {

// `words` and `text` are what was given to parse_transform_words(); `steps` its output (only
// well-formed steps, so every operand word exists and has number syntax). Operands that do not
// fit (an integer beyond 64 bits) become 0, which XfProgram reports as an invalid count. Never
// fails.
inline std::vector<XfStep> xf_steps(std::span<const syntax::Token> words, std::string_view text,
                                    std::span<const syntax::TransformStep> steps) {
  std::vector<XfStep> out;
  out.reserve(steps.size());
  for (const syntax::TransformStep& s : steps) {
    XfStep x;
    x.option = s.option;
    const syntax::TransformOptionSpec& spec = syntax::transform_option_spec(s.option);
    for (std::size_t k = 0; k < spec.operands && k < 3; ++k) {
      const std::size_t at = s.word + 1 + k;
      if (at >= words.size()) break;
      const std::string_view w = words[at].text(text);
      if (spec.operand_type == syntax::ArgType::Integer)
        x.count = syntax::parse_integer(w).value_or(0);
      else
        x.operand[k] = syntax::parse_float(w);
    }
    out.push_back(x);
  }
  return out;
}

}  // namespace mgf::geometry
