// gen_grammars: derives every editor grammar from the entity table (grammar/entities.cpp), so that
// no editor can disagree with the parser about keywords, argument shapes, transform options or
// number syntax.
//
//   gen_grammars --write ROOT   rewrite the generated files under the repository root ROOT
//   gen_grammars --check ROOT   exit 1, showing the first difference, when a file is out of date
//   gen_grammars --print FILE   write one generated file (its path relative to ROOT) to stdout
//
// Generated: the TextMate grammar (grammar/mgf.tmLanguage.json, scope source.mgf, used by VS Code
// and by anything that reads TextMate grammars), the VS Code language configuration, and the Vim
// syntax and file-type detection files.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "grammar/entities.hpp"

namespace mgf::grammar_gen {
namespace {

using Json = nlohmann::ordered_json;
using syntax::ArgType;
using syntax::Entity;
using syntax::EntityGroup;
using syntax::EntitySpec;
using syntax::ShapeKind;

// ---- TextMate (Oniguruma) building blocks -------------------------------------------------------
//
// Words are maximal runs of bytes other than the four in-line blanks (REFERENCE.md §1.4). A
// backslash right before the line end is a continuation, which separates words like a blank, so a
// word ends before a blank, before such a backslash, or at the end of the line; and a word never
// starts with that backslash. Every regex is written for whole words, as the parser classifies
// whole words.

constexpr std::string_view kBlank = "[ \\t\\x0B\\x0C]";
constexpr std::string_view kWordStart = "(?<![^ \\t\\x0B\\x0C])";
constexpr std::string_view kWordEnd = "(?=[ \\t\\x0B\\x0C]|\\\\$|$)";
constexpr std::string_view kAnyWord = "(?!\\\\$)[^ \\t\\x0B\\x0C\\r\\n]+?";
constexpr std::string_view kInteger = "[+-]?[0-9]+";
constexpr std::string_view kFloat = "[+-]?(?:[0-9]+(?:\\.[0-9]*)?|\\.[0-9]+)(?:[eE][+-]?[0-9]+)?";
constexpr std::string_view kName = "_*[A-Za-z][!-~]*?";
// A logical line ends at a line end that no backslash continues. TextMate engines hand each line
// over with its line feed, and `$` also matches after it: that position never ends a line.
constexpr std::string_view kLogicalEnd = "(?<![\\\\\\n])$";

constexpr std::string_view kIntegerScope = "constant.numeric.integer.mgf";
constexpr std::string_view kFloatScope = "constant.numeric.float.mgf";
constexpr std::string_view kNotNumberScope = "invalid.illegal.not-a-number.mgf";
constexpr std::string_view kIllegalNameScope = "invalid.illegal.name.mgf";
constexpr std::string_view kExtraScope = "invalid.illegal.extra-argument.mgf";
constexpr std::string_view kOptionScope = "variable.parameter.option.mgf";

// One alternative of a word pattern: the regex of the whole word and the scope it gets.
struct WordAlt {
  std::string regex;
  std::string scope;
};

// A state of the per-line automaton: which words may come next and what follows each. A
// transition with an empty `next` stays in the state (a `match` rule); otherwise it pushes the
// next state (a `begin`/`end` rule ending with the logical line, so every pushed state ends there
// too).
struct Transition {
  std::vector<WordAlt> alts;
  std::string next;
};

struct State {
  std::string name;
  std::vector<Transition> transitions;
  std::vector<std::string> includes;  // other states whose transitions also apply, after these
};

std::string regex_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (std::string_view("\\^$.|?*+()[]{}#-").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

// The entity's name in scope and rule names: its keyword, except for `#`.
std::string slug(const EntitySpec& spec) {
  return spec.entity == Entity::Comment ? "comment" : std::string(spec.keyword);
}

// The name space an entity's names live in (c, m, v), as TextMate scope components spell it.
std::string_view kind_of(EntityGroup group) {
  switch (group) {
    case EntityGroup::Color:
      return "color";
    case EntityGroup::Material:
      return "material";
    default:
      return "vertex";
  }
}

std::string definition_scope(std::string_view kind) {
  if (kind == "color") return "entity.name.constant.color.mgf";
  if (kind == "material") return "entity.name.type.material.mgf";
  return "entity.name.variable.vertex.mgf";
}

std::string reference_scope(std::string_view kind) {
  return fmt::format("variable.other.{}.mgf", kind);
}

std::string keyword_scope(const EntitySpec& spec) {
  const std::string kw = slug(spec);
  switch (spec.group) {
    case EntityGroup::Comment:
      return "punctuation.definition.comment.mgf";
    case EntityGroup::Hierarchy:
      return fmt::format("keyword.control.context.{}.mgf", kw);
    case EntityGroup::Include:
      return fmt::format("keyword.control.import.{}.mgf", kw);
    case EntityGroup::Geometry:
      return fmt::format("keyword.other.geometry.{}.mgf", kw);
    case EntityGroup::Color:
    case EntityGroup::Material:
    case EntityGroup::Vertex:
      if (spec.shape == ShapeKind::ContextControl)
        return fmt::format("keyword.other.context.{}.mgf", kind_of(spec.group));
      return fmt::format("keyword.other.attribute.{}.{}.mgf", kind_of(spec.group), kw);
  }
  return "keyword.other.mgf";
}

// How a word in a slot of this type is scoped: the legal forms first, then the catch-all.
std::vector<WordAlt> slot_alts(const EntitySpec& spec, ArgType type) {
  const std::string any(kAnyWord);
  switch (type) {
    case ArgType::Float:
      return {{std::string(kInteger), std::string(kIntegerScope)},
              {std::string(kFloat), std::string(kFloatScope)},
              {any, std::string(kNotNumberScope)}};
    case ArgType::Integer:
      return {{std::string(kInteger), std::string(kIntegerScope)},
              {std::string(kFloat), "invalid.illegal.not-an-integer.mgf"},
              {any, std::string(kNotNumberScope)}};
    case ArgType::NewName:
      if (spec.shape == ShapeKind::Object)
        return {{std::string(kName), "entity.name.section.object.mgf"},
                {any, std::string(kIllegalNameScope)}};
      // `c id =` defines id; `c id` selects an existing one. Only a `=` on the same physical line
      // can be seen from here.
      return {{fmt::format("{}(?={}+=(?:{}|\\\\$|$))", kName, kBlank, kBlank),
               definition_scope(kind_of(spec.group))},
              {std::string(kName), reference_scope(kind_of(spec.group))},
              {any, std::string(kIllegalNameScope)}};
    case ArgType::VertexRef:
      return {{std::string(kName), reference_scope("vertex")},
              {any, std::string(kIllegalNameScope)}};
    case ArgType::ColorRef:
      return {{std::string(kName), reference_scope("color")},
              {any, std::string(kIllegalNameScope)}};
    case ArgType::ContextRef:
      return {{std::string(kName), reference_scope(kind_of(spec.group))},
              {any, std::string(kIllegalNameScope)}};
    case ArgType::Equals:
      return {{"=", "keyword.operator.assignment.mgf"},
              {any, "invalid.illegal.expected-equals.mgf"}};
    case ArgType::Path:
      return {{any, "string.unquoted.path.mgf"}};
    case ArgType::Separator:
      // The reference reads every word starting with `-` as a separator; only `-` alone is right.
      return {{"-", "punctuation.separator.hole.mgf"},
              {"-[^ \\t\\x0B\\x0C\\r\\n]+?", "invalid.illegal.separator.mgf"}};
    case ArgType::TransformWords:
    case ArgType::Text:
      break;
  }
  return {{any, "meta.argument.mgf"}};
}

// The alternatives of several slot types in one word position, where the position cannot tell
// them apart (the repeated vertices and the final length of `prism`; the contours of `fh`): each
// legal form once, then one catch-all.
std::vector<WordAlt> union_alts(const EntitySpec& spec, std::span<const syntax::ArgSlot> slots,
                                std::string_view catch_all) {
  std::vector<WordAlt> out;
  for (const auto& slot : slots)
    for (auto& alt : slot_alts(spec, slot.type)) {
      if (alt.regex == kAnyWord) continue;
      const bool seen = std::any_of(out.begin(), out.end(),
                                    [&](const WordAlt& a) { return a.regex == alt.regex; });
      if (!seen) out.push_back(std::move(alt));
    }
  if (!catch_all.empty()) out.push_back({std::string(kAnyWord), std::string(catch_all)});
  return out;
}

std::string option_slug(const syntax::TransformOptionSpec& o) {
  return std::string(o.word.substr(1));
}

// Transform words (REFERENCE.md §4.1): an option, then exactly its operands, then the next option.
void add_transform_states(std::vector<State>& states, const EntitySpec& any_entity) {
  State xform{"xform", {}, {}};
  for (const auto& o : syntax::transform_options()) {
    const bool multiplier = o.option == syntax::TransformOption::Multiplier;
    const std::string first = fmt::format("xform-{}-1", option_slug(o));
    Transition t{{{regex_escape(o.word), std::string(kOptionScope)}},
                 o.operands == 0 ? std::string() : first};
    for (std::uint8_t k = 1; k <= o.operands; ++k) {
      const std::string next = k == o.operands ? std::string("xform")
                                               : fmt::format("xform-{}-{}", option_slug(o), k + 1);
      states.push_back(State{fmt::format("xform-{}-{}", option_slug(o), k),
                             {Transition{slot_alts(any_entity, o.operand_type), next}},
                             {}});
    }
    // `-m` is legal only as the first word after an `ies` path.
    if (multiplier)
      states.push_back(State{"ies-options", {std::move(t)}, {"xform"}});
    else
      xform.transitions.push_back(std::move(t));
  }
  xform.transitions.push_back(
      Transition{{{std::string(kAnyWord), "invalid.illegal.transform-option.mgf"}}, ""});
  states.push_back(std::move(xform));
}

// The states of one entity's arguments; returns the name of the first.
std::string add_entity_states(std::vector<State>& states, const EntitySpec& spec) {
  const std::string base = slug(spec);
  auto arg_state = [&](std::size_t k) { return fmt::format("{}-arg-{}", base, k); };
  auto chain = [&](std::span<const syntax::ArgSlot> slots, const std::string& after) {
    for (std::size_t k = 0; k < slots.size(); ++k)
      states.push_back(State{arg_state(k),
                             {Transition{slot_alts(spec, slots[k].type),
                                         k + 1 == slots.size() ? after : arg_state(k + 1)}},
                             {}});
  };
  auto extras = [&](const std::string& name) {
    states.push_back(
        State{name, {Transition{{{std::string(kAnyWord), std::string(kExtraScope)}}, ""}}, {}});
  };

  switch (spec.shape) {
    case ShapeKind::Comment:
      return "";
    case ShapeKind::Fixed:
    case ShapeKind::ContextControl:
    case ShapeKind::Object: {
      const std::size_t n = spec.shape == ShapeKind::Object ? 1 : spec.prefix.size();
      chain(spec.prefix.first(n), arg_state(n));
      extras(arg_state(n));
      return arg_state(0);
    }
    case ShapeKind::Variadic: {
      const std::string rep0 = fmt::format("{}-repeat-0", base);
      chain(spec.prefix, rep0);
      if (!spec.suffix.empty()) {
        std::vector<syntax::ArgSlot> slots(spec.repeat.begin(), spec.repeat.end());
        slots.insert(slots.end(), spec.suffix.begin(), spec.suffix.end());
        states.push_back(State{
            rep0, {Transition{union_alts(spec, slots, "invalid.illegal.argument.mgf"), ""}}, {}});
      } else if (spec.repeat.size() == 1) {
        states.push_back(State{rep0, {Transition{slot_alts(spec, spec.repeat[0].type), ""}}, {}});
      } else {
        // A repeated group of several slots (cmix: weight, colour) cycles through its states.
        const std::size_t r = spec.repeat.size();
        for (std::size_t i = 0; i < r; ++i)
          states.push_back(State{fmt::format("{}-repeat-{}", base, i),
                                 {Transition{slot_alts(spec, spec.repeat[i].type),
                                             fmt::format("{}-repeat-{}", base, (i + 1) % r)}},
                                 {}});
      }
      return spec.prefix.empty() ? rep0 : arg_state(0);
    }
    case ShapeKind::Transform:
      return "xform";
    case ShapeKind::Include:
      states.push_back(
          State{arg_state(0), {Transition{slot_alts(spec, ArgType::Path), "xform"}}, {}});
      return arg_state(0);
    case ShapeKind::Ies:
      states.push_back(
          State{arg_state(0), {Transition{slot_alts(spec, ArgType::Path), "ies-options"}}, {}});
      return arg_state(0);
    case ShapeKind::FaceHoles: {
      const std::string name = fmt::format("{}-contours", base);
      states.push_back(
          State{name, {Transition{union_alts(spec, spec.prefix, kIllegalNameScope), ""}}, {}});
      return name;
    }
  }
  return "";
}

Json word_rule(const Transition& t) {
  std::string regex = fmt::format("{}(?:", kWordStart);
  Json captures = Json::object();
  for (std::size_t i = 0; i < t.alts.size(); ++i) {
    regex += fmt::format("{}({})", i == 0 ? "" : "|", t.alts[i].regex);
    captures[std::to_string(i + 1)] = Json{{"name", t.alts[i].scope}};
  }
  regex += fmt::format("){}", kWordEnd);
  if (t.next.empty()) return Json{{"match", regex}, {"captures", captures}};
  return Json{{"begin", regex},
              {"beginCaptures", captures},
              {"end", kLogicalEnd},
              {"patterns", Json::array({Json{{"include", "#" + t.next}}})}};
}

Json include(std::string_view rule) {
  return Json{{"include", fmt::format("#{}", rule)}};
}

std::string textmate_grammar() {
  const auto table = syntax::entity_table();
  std::vector<State> states;
  add_transform_states(states, table.front());

  Json repository = Json::object();
  repository["line-continuation"] =
      Json{{"match", "\\\\$"}, {"name", "constant.character.escape.line-continuation.mgf"}};

  Json top = Json::array({include("line-continuation")});
  for (const auto& spec : table) {
    const std::string name = slug(spec);
    const std::string begin =
        fmt::format("^{}*({}){}", kBlank, regex_escape(spec.keyword), kWordEnd);
    Json rule;
    if (spec.shape == ShapeKind::Comment) {
      rule = Json{{"name", "comment.line.number-sign.mgf"},
                  {"begin", begin},
                  {"beginCaptures", {{"1", {{"name", keyword_scope(spec)}}}}},
                  {"end", kLogicalEnd},
                  {"patterns", Json::array({include("line-continuation")})}};
    } else {
      const std::string first = add_entity_states(states, spec);
      rule = Json{{"name", fmt::format("meta.entity.{}.mgf", name)},
                  {"begin", begin},
                  {"beginCaptures", {{"1", {{"name", keyword_scope(spec)}}}}},
                  {"end", kLogicalEnd},
                  {"patterns", Json::array({include(first)})}};
    }
    repository[fmt::format("entity-{}", name)] = rule;
    top.push_back(include(fmt::format("entity-{}", name)));
  }
  // Anything else at the start of a logical line is an unknown entity (MGF101, a warning: the
  // reference parser skips such lines).
  repository["unknown-entity"] =
      Json{{"name", "meta.entity.unknown.mgf"},
           {"begin", fmt::format("^{}*({}){}", kBlank, kAnyWord, kWordEnd)},
           {"beginCaptures", {{"1", {{"name", "invalid.illegal.unknown-entity.mgf"}}}}},
           {"end", kLogicalEnd},
           {"patterns", Json::array({include("line-continuation")})}};
  top.push_back(include("unknown-entity"));

  for (const auto& state : states) {
    Json patterns = Json::array({include("line-continuation")});
    for (const auto& t : state.transitions) patterns.push_back(word_rule(t));
    for (const auto& other : state.includes) patterns.push_back(include(other));
    repository[state.name] = Json{{"patterns", patterns}};
  }

  Json grammar = {
      {"information_for_contributors",
       Json::array({"Generated by grammar/tools/gen_grammars.cpp from the entity table in "
                    "grammar/entities.cpp; do not edit. Regenerate with `cmake --build --preset "
                    "release --target regenerate-grammars`."})},
      {"name", "MGF"},
      {"scopeName", "source.mgf"},
      {"fileTypes", Json::array({"mgf"})},
      {"patterns", top},
      {"repository", repository}};
  return grammar.dump(2) + "\n";
}

// ---- keyword lists shared by the other generators ----------------------------------------------

std::vector<std::string_view> keywords_where(bool (*pred)(const EntitySpec&)) {
  std::vector<std::string_view> out;
  for (const auto& spec : syntax::entity_table())
    if (pred(spec)) out.push_back(spec.keyword);
  return out;
}

std::string join(const std::vector<std::string_view>& words, std::string_view sep,
                 std::string (*escape)(std::string_view)) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) out += sep;
    out += escape(words[i]);
  }
  return out;
}

bool is_block(const EntitySpec& s) {
  return s.shape == ShapeKind::Object || s.shape == ShapeKind::Transform;
}
bool is_context(const EntitySpec& s) {
  return s.shape == ShapeKind::ContextControl;
}

// ---- VS Code language configuration -------------------------------------------------------------

std::string language_configuration() {
  const std::string blocks = join(keywords_where(is_block), "|", regex_escape);
  const std::string contexts = join(keywords_where(is_context), "|", regex_escape);
  // A block opener is `o name` or `xf` with transform words; the bare keyword closes it.
  const std::string opener = fmt::format("^\\s*(?:{})[ \\t]+[^ \\t\\\\].*$", blocks);
  const std::string closer = fmt::format("^\\s*(?:{})\\s*$", blocks);
  // `m name =` or `m name = template` starts a context definition: the attribute lines after it
  // are conventionally indented.
  const std::string definition =
      fmt::format("^\\s*(?:{})[ \\t]+\\S+[ \\t]+=(?:[ \\t]+\\S+)?[ \\t]*$", contexts);
  Json config = {{"comments", {{"lineComment", "#"}}},
                 {"brackets", Json::array()},
                 {"autoClosingPairs", Json::array()},
                 {"surroundingPairs", Json::array()},
                 // MGF names are runs of printable ASCII; a backslash ending a line is a
                 // continuation, not part of a word.
                 {"wordPattern", "[^\\s\\\\]+(?:\\\\+[^\\s\\\\]+)*"},
                 {"folding", {{"markers", {{"start", opener}, {"end", closer}}}}},
                 {"indentationRules",
                  {{"increaseIndentPattern", fmt::format("(?:{})|(?:{})", opener, definition)},
                   {"decreaseIndentPattern", closer}}},
                 {"onEnterRules",
                  Json::array({Json{{"beforeText", definition}, {"action", {{"indent", "indent"}}}},
                               Json{{"beforeText", opener}, {"action", {{"indent", "indent"}}}}})}};
  return config.dump(2) + "\n";
}

// ---- Vim ----------------------------------------------------------------------------------------

std::string vim_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (std::string_view("\\/.*$^~[]").find(c) != std::string_view::npos) out += '\\';
    out += c;
  }
  return out;
}

std::string vim_group(const EntitySpec& spec) {
  switch (spec.group) {
    case EntityGroup::Comment:
      return "mgfComment";
    case EntityGroup::Hierarchy:
      return "mgfBlock";
    case EntityGroup::Include:
      return "mgfInclude";
    case EntityGroup::Geometry:
      return "mgfGeometry";
    default:
      return spec.shape == ShapeKind::ContextControl ? "mgfContext" : "mgfAttribute";
  }
}

std::string vim_syntax() {
  // Vim regex pieces: a word ends before a blank, a continuation backslash or the line end.
  const std::string word_end = "\\ze\\%([ \\t\\x0b\\x0c]\\|\\\\\\=$\\)";
  const std::string word_start = "\\%(^\\|[ \\t\\x0b\\x0c]\\)\\@<=";
  std::string out;
  out +=
      "\" Vim syntax file\n"
      "\" Language:  MGF (Materials and Geometry Format)\n"
      "\" Generated by grammar/tools/gen_grammars.cpp from the entity table in\n"
      "\" grammar/entities.cpp; do not edit. Install: copy to ~/.vim/syntax/mgf.vim (and\n"
      "\" ftdetect/mgf.vim to ~/.vim/ftdetect/).\n"
      "if exists('b:current_syntax')\n"
      "  finish\n"
      "endif\n"
      "let s:cpo_save = &cpo\n"
      "set cpo&vim\n\n"
      "\" Words that may appear in arguments. Floats first: for a word that is both, the integer\n"
      "\" item (defined later) wins.\n";
  out += fmt::format(
      "syn match mgfFloat /{}[+-]\\=\\%(\\d\\+\\%(\\.\\d*\\)\\=\\|\\.\\d\\+\\)\\%([eE][+-]\\=\\d\\+"
      "\\)\\={}/ contained\n",
      word_start, word_end);
  out += fmt::format("syn match mgfInteger /{}[+-]\\=\\d\\+{}/ contained\n", word_start, word_end);
  std::vector<std::string_view> options;
  for (const auto& o : syntax::transform_options()) options.push_back(o.word);
  out += fmt::format("syn match mgfOption /{}\\%({}\\){}/ contained\n", word_start,
                     join(options, "\\|", vim_escape), word_end);
  out += fmt::format("syn match mgfSeparator /{}-{}/ contained\n", word_start, word_end);
  out += fmt::format("syn match mgfOperator /{}={}/ contained\n", word_start, word_end);
  out += "syn match mgfContinuation /\\\\$/\n";
  out += fmt::format(
      "syn match mgfDefinition /\\%(^\\s*\\%({}\\)\\s\\+\\)\\@<=\\S\\+\\ze\\s\\+=\\%(\\s\\|$\\)/ "
      "contained\n",
      join(keywords_where(is_context), "\\|", vim_escape));
  out += fmt::format("syn match mgfObjectName /\\%(^\\s*\\%({}\\)\\s\\+\\)\\@<=\\S\\+/ contained\n",
                     vim_escape(syntax::entity_spec(Entity::Object).keyword));
  out += fmt::format(
      "syn match mgfPath /\\%(^\\s*\\%({}\\)\\s\\+\\)\\@<=\\S\\+/ contained\n\n",
      join(keywords_where([](const EntitySpec& s) { return s.group == EntityGroup::Include; }),
           "\\|", vim_escape));

  out +=
      "\" One region per logical line, opened by its keyword and kept open by a continuation.\n"
      "\" An unknown first word is defined first, so that every keyword (defined later) wins.\n"
      "syn region mgfUnknownLine matchgroup=mgfUnknown start=/^\\s*\\zs\\S\\+/ skip=/\\\\$/ "
      "end=/$/ keepend contains=mgfContinuation\n";
  for (const auto& spec : syntax::entity_table()) {
    std::string contains = "mgfContinuation";
    switch (spec.shape) {
      case ShapeKind::Comment:
        break;
      case ShapeKind::ContextControl:
        contains += ",mgfDefinition,mgfOperator";
        break;
      case ShapeKind::Object:
        contains += ",mgfObjectName";
        break;
      case ShapeKind::Transform:
        contains += ",mgfOption,mgfFloat,mgfInteger";
        break;
      case ShapeKind::Include:
      case ShapeKind::Ies:
        contains += ",mgfPath,mgfOption,mgfFloat,mgfInteger";
        break;
      case ShapeKind::FaceHoles:
        contains += ",mgfSeparator";
        break;
      case ShapeKind::Fixed:
      case ShapeKind::Variadic:
        contains += ",mgfFloat,mgfInteger";
        break;
    }
    const std::string group = vim_group(spec);
    if (spec.shape == ShapeKind::Comment)
      out += fmt::format(
          "syn region mgfComment start=/^\\s*{}\\ze\\%([ \\t\\x0b\\x0c]\\|$\\)/ skip=/\\\\$/ "
          "end=/$/ keepend contains=mgfContinuation\n",
          vim_escape(spec.keyword));
    else
      out += fmt::format(
          "syn region mgfEntity_{} matchgroup={} start=/^\\s*\\zs{}{}/ skip=/\\\\$/ end=/$/ "
          "keepend contains={}\n",
          slug(spec), group, vim_escape(spec.keyword), word_end, contains);
  }
  out +=
      "\nhi def link mgfComment Comment\n"
      "hi def link mgfBlock Structure\n"
      "hi def link mgfInclude Include\n"
      "hi def link mgfContext StorageClass\n"
      "hi def link mgfAttribute Type\n"
      "hi def link mgfGeometry Statement\n"
      "hi def link mgfUnknown Error\n"
      "hi def link mgfFloat Float\n"
      "hi def link mgfInteger Number\n"
      "hi def link mgfOption Special\n"
      "hi def link mgfSeparator Delimiter\n"
      "hi def link mgfOperator Operator\n"
      "hi def link mgfContinuation SpecialChar\n"
      "hi def link mgfDefinition Identifier\n"
      "hi def link mgfObjectName Label\n"
      "hi def link mgfPath String\n\n"
      "let b:current_syntax = 'mgf'\n"
      "let &cpo = s:cpo_save\n"
      "unlet s:cpo_save\n";
  return out;
}

std::string vim_ftdetect() {
  return "\" MGF (Materials and Geometry Format) scenes. Generated by "
         "grammar/tools/gen_grammars.cpp.\n"
         "autocmd BufRead,BufNewFile *.mgf setfiletype mgf\n";
}

// ---- files --------------------------------------------------------------------------------------

struct Output {
  std::string_view path;  // relative to the repository root
  std::string (*generate)();
};

constexpr Output kOutputs[] = {
    {"grammar/mgf.tmLanguage.json", textmate_grammar},
    {"editors/vscode/language-configuration.json", language_configuration},
    {"editors/vim/syntax/mgf.vim", vim_syntax},
    {"editors/vim/ftdetect/mgf.vim", vim_ftdetect},
};

bool read_file(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

std::vector<std::string_view> split_lines(std::string_view s) {
  std::vector<std::string_view> lines;
  while (!s.empty()) {
    const auto nl = s.find('\n');
    lines.push_back(s.substr(0, nl));
    s = nl == std::string_view::npos ? std::string_view() : s.substr(nl + 1);
  }
  return lines;
}

// The first difference between the committed and the generated text, with a little context.
void report_difference(std::string_view path, std::string_view committed,
                       std::string_view generated) {
  const auto a = split_lines(committed), b = split_lines(generated);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  std::fprintf(stderr, "%.*s is out of date (first difference at line %zu):\n",
               static_cast<int>(path.size()), path.data(), i + 1);
  const std::size_t from = i >= 2 ? i - 2 : 0;
  for (std::size_t k = from; k < i; ++k)
    std::fprintf(stderr, "  %.*s\n", static_cast<int>(a[k].size()), a[k].data());
  for (std::size_t k = i; k < std::min(a.size(), i + 3); ++k)
    std::fprintf(stderr, "- %.*s\n", static_cast<int>(a[k].size()), a[k].data());
  for (std::size_t k = i; k < std::min(b.size(), i + 3); ++k)
    std::fprintf(stderr, "+ %.*s\n", static_cast<int>(b[k].size()), b[k].data());
}

int usage() {
  std::fputs(
      "usage: gen_grammars --write ROOT | --check ROOT | --print FILE\n"
      "  --write ROOT  rewrite the generated editor grammars under the repository root\n"
      "  --check ROOT  exit 1 when a committed file differs from what the entity table generates\n"
      "  --print FILE  write one generated file (path relative to the root) to standard output\n",
      stderr);
  return 2;
}

int run(int argc, char** argv) {
  if (argc != 3) return usage();
  const std::string_view mode = argv[1];
  const std::string root = argv[2];
  if (mode == "--print") {
    for (const auto& out : kOutputs)
      if (out.path == root) {
        const std::string text = out.generate();
        std::fwrite(text.data(), 1, text.size(), stdout);
        return 0;
      }
    std::fprintf(stderr, "gen_grammars: %s is not a generated file\n", argv[2]);
    return 2;
  }
  if (mode != "--write" && mode != "--check") return usage();
  int stale = 0;
  for (const auto& out : kOutputs) {
    const std::string path = root + "/" + std::string(out.path);
    const std::string text = out.generate();
    std::string committed;
    const bool exists = read_file(path, committed);
    if (exists && committed == text) continue;
    if (mode == "--check") {
      if (!exists)
        std::fprintf(stderr, "%s is missing\n", path.c_str());
      else
        report_difference(out.path, committed, text);
      ++stale;
      continue;
    }
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file << text;
    if (!file) {
      std::fprintf(stderr, "gen_grammars: cannot write %s\n", path.c_str());
      return 2;
    }
    std::printf("wrote %s\n", path.c_str());
  }
  if (stale) {
    std::fprintf(stderr,
                 "%d generated file(s) out of date: run `cmake --build --preset release --target "
                 "regenerate-grammars` and commit the result\n",
                 stale);
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace mgf::grammar_gen

int main(int argc, char** argv) {
  return mgf::grammar_gen::run(argc, argv);
}
