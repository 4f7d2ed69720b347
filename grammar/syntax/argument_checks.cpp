#include "grammar/syntax/argument_checks.hpp"

#include <fmt/format.h>

#include <cctype>
#include <limits>
#include <string>

#include "grammar/quoted.hpp"

namespace mgf::syntax {
namespace {

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != b[i]) return false;
  return true;
}

// `word` with its first `from` byte replaced by `to` is a float.
bool float_if_replaced(std::string_view word, char from, char to) {
  const auto at = word.find(from);
  if (at == std::string_view::npos || word.size() > 64) return false;
  std::string fixed(word);
  fixed[at] = to;
  return is_float_syntax(fixed);
}

}  // namespace

std::string_view number_mistake_hint(std::string_view w) {
  std::string_view body = w;
  if (!body.empty() && (body[0] == '+' || body[0] == '-')) body.remove_prefix(1);
  if (iequals(body, "inf") || iequals(body, "infinity") || iequals(body, "nan"))
    return "infinities and NaN cannot be written in MGF";
  if (body.size() > 2 && body[0] == '0' && (body[1] == 'x' || body[1] == 'X'))
    return "MGF numbers are decimal; hexadecimal is not allowed";
  if (float_if_replaced(w, ',', '.')) return "the decimal separator must be `.`";
  if (float_if_replaced(w, 'd', 'e') || float_if_replaced(w, 'D', 'e'))
    return "the exponent is written with `e`, not `d`";
  if (const auto e = w.find_first_of("eE");
      e != std::string_view::npos && e > 0 && is_float_syntax(w.substr(0, e))) {
    std::string_view exponent = w.substr(e + 1);
    if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) exponent.remove_prefix(1);
    if (exponent.empty()) return "the exponent has no digits";
  }
  if (!w.empty() && w.back() == '\\')
    return "a backslash continues a line only when a line end follows it directly";
  return {};
}

std::string_view name_problem(std::string_view w) {
  std::size_t i = 0;
  while (i < w.size() && w[i] == '_') ++i;
  if (i == w.size()) return "a name needs a letter after its leading underscores";
  const auto c = static_cast<unsigned char>(w[i]);
  if (std::isdigit(c))
    return "a name must start with a letter (after optional underscores), not a digit";
  if (c >= 0x80) return "names must be ASCII";
  if (!std::isalpha(c)) return "a name must start with a letter (after optional underscores)";
  for (; i < w.size(); ++i) {
    const auto b = static_cast<unsigned char>(w[i]);
    if (b >= 0x80) return "names must be ASCII";
    if (b < 0x21 || b > 0x7e) return "names may only contain printable ASCII characters";
  }
  return {};
}

std::string ArgumentName::describe() const {
  if (operand) return fmt::format("operand of `{}`", owner);
  if (slot.empty()) return fmt::format("the argument of `{}`", owner);
  return fmt::format("`{}` argument {}", owner, slot);
}

bool check_number_word(const Token& t, std::string_view text, bool integer, const ArgumentName& arg,
                       DiagnosticSink& sink, RuleId type_rule) {
  const std::string_view w = t.text(text);
  if (integer ? t.cls != TokenClass::Integer
              : t.cls != TokenClass::Integer && t.cls != TokenClass::Float) {
    if (!sink.collecting()) {
      sink.report(type_rule, t.range(), "");
      return false;
    }
    const std::string what = arg.describe();
    if (integer && t.cls == TokenClass::Float) {
      sink.report(type_rule, t.range(), "{} must be an integer; {} is not", what, quoted(w));
      return false;
    }
    const std::string_view hint = number_mistake_hint(w);
    if (!hint.empty())
      sink.report(type_rule, t.range(), "{} must be {}; {} is not ({})", what,
                  integer ? "an integer" : "a number", quoted(w), hint);
    else
      sink.report(type_rule, t.range(), "{} must be {}; found {}", what,
                  integer ? "an integer" : "a number", quoted(w));
    return false;
  }
  if (t.flags & kNumberOverflow)
    sink.report(RuleId::NumberOverflow, t.range(),
                "{} is too large for a double and becomes infinite", quoted(w));
  else if (t.flags & kNumberUnderflow)
    sink.report(RuleId::NumberUnderflow, t.range(), "{} is too small for a double and becomes 0",
                quoted(w));
  else if (t.flags & kNumberSubnormal)
    sink.report(RuleId::SubnormalNumber, t.range(),
                "{} is a subnormal number and is stored with reduced precision", quoted(w));
  if (integer) {
    const auto v = parse_integer(w);
    if (!v || *v > std::numeric_limits<std::int32_t>::max() ||
        *v < std::numeric_limits<std::int32_t>::min()) {
      sink.report(RuleId::IntegerOutOfRange, t.range(),
                  "{} is {}, which does not fit in a 32-bit integer", arg.describe(), quoted(w));
      return false;
    }
  }
  return true;
}

}  // namespace mgf::syntax
