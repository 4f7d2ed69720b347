#include "grammar/syntax/transform_words.hpp"

#include <fmt/format.h>

#include <cctype>
#include <optional>
#include <string>

#include "grammar/quoted.hpp"
#include "grammar/syntax/argument_checks.hpp"

namespace mgf::syntax {
namespace {

// A close option for an unknown word: same letters in another case, or one edit away.
std::string_view suggest_option(std::string_view w) {
  std::string lower(w);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (auto o = find_transform_option(lower)) return transform_option_spec(*o).word;
  if (w.size() == 4 && w[0] == '-' && w[1] == 'r' && w[2] == w[3])  // -rxx
    if (auto o = find_transform_option(w.substr(0, 3))) return transform_option_spec(*o).word;
  if (w == "-r") return "-rx, -ry or -rz";
  if (w == "-m") return "-mx, -my or -mz";
  return {};
}

// Option-shaped words end an option's operands even when they are not known options, so that
// `-t 1 0 -rxx 90` reads as a short `-t` followed by a misspelt `-rx`.
bool looks_like_option(std::string_view w) {
  return w.size() >= 2 && w[0] == '-' && std::isalpha(static_cast<unsigned char>(w[1]));
}

Range span_range(std::span<const Token> words, std::size_t first, std::size_t last) {
  return {words[first].start(), words[last].end()};
}

}  // namespace

bool parse_transform_words(std::span<const Token> words, std::string_view text,
                           bool allow_multiplier, std::vector<TransformStep>* steps,
                           DiagnosticSink& sink) {
  const std::size_t errors_before = sink.errors();
  std::size_t i = 0;
  bool first_option = true;
  std::optional<TransformOption> previous;  // the option whose operands ended before word i
  while (i < words.size()) {
    const Token& w = words[i];
    const std::string_view word = w.text(text);
    const auto option = find_transform_option(word);
    const bool multiplier_ok =
        option == TransformOption::Multiplier && allow_multiplier && first_option;
    if (!option || (option == TransformOption::Multiplier && !multiplier_ok)) {
      // Skip to the next word that is a known option so that one typo gives one diagnostic.
      std::size_t j = i + 1;
      while (j < words.size() && !looks_like_option(words[j].text(text))) ++j;
      if (option == TransformOption::Multiplier) {
        sink.report(RuleId::MalformedTransform, w.range(), "{}",
                    allow_multiplier ? "`-m` must come before every other transform option"
                                     : "`-m` (luminous multiplier) is only allowed on `ies`");
      } else if (word.empty() || word[0] != '-') {
        if (!previous) {
          sink.report(RuleId::MalformedTransform, span_range(words, i, j - 1),
                      "transform words must start with an option such as `-t`; found {}",
                      quoted(word));
        } else {
          const TransformOptionSpec& prev = transform_option_spec(*previous);
          sink.report(RuleId::MalformedTransform, span_range(words, i, j - 1),
                      "unexpected {}: `{}` takes {} operand{}", quoted(word), prev.word,
                      prev.operands, prev.operands == 1 ? "" : "s");
        }
      } else if (std::string_view hint = suggest_option(word); !hint.empty()) {
        sink.report(RuleId::MalformedTransform, w.range(),
                    "unknown transform option {}; did you mean `{}`?", quoted(word), hint);
      } else {
        sink.report(RuleId::MalformedTransform, w.range(),
                    "unknown transform option {} (options: -t -rx -ry -rz -s -mx -my -mz -i -a)",
                    quoted(word));
      }
      i = j;
      first_option = false;
      continue;
    }
    first_option = false;
    previous = option;
    const TransformOptionSpec& spec = transform_option_spec(*option);
    bool ok = true;
    std::size_t k = 0;
    for (; k < spec.operands; ++k) {
      const std::size_t at = i + 1 + k;
      if (at >= words.size() || looks_like_option(words[at].text(text))) {
        if (*option == TransformOption::Array)
          sink.report(RuleId::MalformedTransform, w.range(),
                      "`-a` needs an instance count (the reference parser crashes without one)");
        else
          sink.report(RuleId::MalformedTransform, span_range(words, i, at - 1),
                      "`{}` needs {} operand{} ({}); found {}", spec.word, spec.operands,
                      spec.operands == 1 ? "" : "s", spec.signature, k);
        ok = false;
        break;
      }
      const ArgumentName what{spec.word, {}, true};
      if (*option == TransformOption::Array && words[at].cls != TokenClass::Integer) {
        // Radiance's parser takes any word here (atoi): say what it makes of this one.
        const std::string_view count = words[at].text(text);
        const std::int64_t made = reference_array_instances(reference_atoi(count));
        sink.report(RuleId::MalformedTransform, words[at].range(),
                    "the count of `-a` must be an integer; {} is not (Radiance's parser reads it "
                    "as {}: {} instance{})",
                    quoted(count), reference_atoi(count), made, made == 1 ? "" : "s");
        ok = false;
        continue;
      }
      if (!check_number_word(words[at], text, spec.operand_type == ArgType::Integer, what, sink,
                             RuleId::MalformedTransform))
        ok = false;
    }
    if (ok && *option == TransformOption::Scale && parse_float(words[i + 1].text(text)) == 0) {
      sink.report(RuleId::MalformedTransform, span_range(words, i, i + 1),
                  "scale factor must not be zero");
      ok = false;
    }
    const bool array_count_written = *option == TransformOption::Array && k == spec.operands;
    if (steps && (ok || array_count_written))
      steps->push_back({*option, static_cast<std::uint32_t>(i)});
    i += 1 + k;
  }
  return sink.errors() == errors_before;
}

}  // namespace mgf::syntax
