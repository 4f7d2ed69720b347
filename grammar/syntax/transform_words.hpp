// Transform words: the argument list of `xf` and the tail of `i` and `ies` (REFERENCE.md §4.1).
// The parser checks every option and its operands and returns the steps as data (the option and
// where its words are); building matrices from them is the numerics layer's job, on demand.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "grammar/diagnostic.hpp"
#include "grammar/entities.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::syntax {

struct TransformStep {
  TransformOption option;
  std::uint32_t word;  // index of the option word in the parsed span; its operands follow it
};

// Parses `words` as transform words. With `allow_multiplier`, `-m f` may be the first option (the
// `ies` form). Every problem is reported to `sink`; after an error the parser resumes at the next
// known option, so one typo yields one diagnostic. Well-formed steps are appended to `steps` when
// it is not null, and so is an `-a` whose count is some other word (`-a 2.5`: an error, but
// Radiance's parser reads every count with C's atoi and makes that many instances, which the
// model follows). Returns true when the words are free of errors.
bool parse_transform_words(std::span<const Token> words, std::string_view text,
                           bool allow_multiplier, std::vector<TransformStep>* steps,
                           DiagnosticSink& sink);

}  // namespace mgf::syntax
