// Checks of single argument words shared by the line checker and the transform parser: numbers
// (type, range, integer width) and names. Internal to the syntax layer.
#pragma once

#include <string>
#include <string_view>

#include "grammar/diagnostic.hpp"
#include "grammar/syntax/scanner.hpp"

namespace mgf::syntax {

// How messages name an argument. Kept as parts so that nothing is formatted unless a diagnostic
// is actually reported (this is on the hot path of every numeric word).
struct ArgumentName {
  std::string_view owner;  // the entity keyword, or the transform option ("-t")
  std::string_view slot;   // the slot name; empty when it is the entity's only argument
  bool operand = false;    // `owner` is a transform option

  std::string describe()
      const;  // "the argument of `rd`", "`rs` argument alpha_r", "operand of `-t`"
};

// Checks that `t` is a number (an integer when `integer` is set) and that its value is finite and
// representable. `what` names the argument in messages. Returns false
// when the word cannot be used as the number (wrong type or an integer out of range); range
// warnings alone keep it usable.
// Type errors are reported under `type_rule` (the transform parser files them as malformed
// transforms).
bool check_number_word(const Token& t, std::string_view text, bool integer,
                       const ArgumentName& what, DiagnosticSink& sink,
                       RuleId type_rule = RuleId::WrongArgumentType);

// Why a word that is not an MGF number might have been meant as one, or empty.
std::string_view number_mistake_hint(std::string_view word);

// Why `word` fails the name syntax, for messages ("starts with a digit", ...).
std::string_view name_problem(std::string_view word);

}  // namespace mgf::syntax
