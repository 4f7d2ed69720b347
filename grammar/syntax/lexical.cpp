#include "grammar/syntax/lexical.hpp"

#include <locale.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "grammar/syntax/word_class.hpp"

namespace mgf::syntax {
namespace {

locale_t c_locale() {
  static const locale_t loc = newlocale(LC_ALL_MASK, "C", locale_t{});
  return loc;
}

detail::Classified classify_bytes(std::string_view w) {
  const auto* p = reinterpret_cast<const unsigned char*>(w.data());
  // A word with a blank, line end, control byte, DEL or non-ASCII byte is neither name nor number.
  if (w.empty() || detail::clean_prefix(p, w.size()) != w.size()) return {TokenClass::Other, false};
  return detail::classify_clean(p, w.size());
}

}  // namespace

std::uint8_t detail::number_range_flags(std::string_view w) {
  const double v = parse_float(w);
  if (std::isinf(v)) return kNumberOverflow;
  if (std::fpclassify(v) == FP_SUBNORMAL) return kNumberSubnormal;
  if (v == 0) {
    // Zero is an underflow only if some mantissa digit is not 0.
    for (const char ch : w) {
      if (ch == 'e' || ch == 'E') break;
      if (ch >= '1' && ch <= '9') return kNumberUnderflow;
    }
  }
  return 0;
}

bool is_integer_syntax(std::string_view w) {
  return classify_bytes(w).cls == TokenClass::Integer;
}

bool is_float_syntax(std::string_view w) {
  const TokenClass c = classify_bytes(w).cls;
  return c == TokenClass::Integer || c == TokenClass::Float;
}

bool is_name(std::string_view w) {
  return classify_bytes(w).cls == TokenClass::Name;
}

WordClass classify_word(std::string_view w) {
  const detail::Classified c = classify_bytes(w);
  return {c.cls, c.check_range ? detail::number_range_flags(w) : std::uint8_t{0}};
}

std::int64_t reference_atoi(std::string_view w) {
  std::size_t i = 0;
  const bool negative = !w.empty() && w[0] == '-';
  if (!w.empty() && (w[0] == '-' || w[0] == '+')) i = 1;
  constexpr std::uint64_t kLimit = std::uint64_t{1} << 63;  // |INT64_MIN|
  std::uint64_t v = 0;
  for (; i < w.size() && w[i] >= '0' && w[i] <= '9'; ++i) {
    const auto d = static_cast<std::uint64_t>(w[i] - '0');
    v = v > (kLimit - d) / 10 ? kLimit : v * 10 + d;
  }
  if (negative)
    return v == kLimit ? std::numeric_limits<std::int64_t>::min() : -static_cast<std::int64_t>(v);
  return static_cast<std::int64_t>(std::min(v, kLimit - 1));
}

double parse_float(std::string_view w) {
  std::string_view digits = w;
  if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
  double value = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value,
                                         std::chars_format::general);
  if (ec == std::errc{} && ptr == digits.data() + digits.size()) return value;
  // Out of range (or, defensively, anything from_chars declined): strtod_l rounds correctly to
  // infinity, zero or a subnormal and ignores the process locale. It needs a terminated string;
  // words longer than the buffer are numbers with thousands of digits, rare enough for the heap.
  char local[512];
  std::string heap;
  const char* cstr;
  if (w.size() < sizeof local) {
    w.copy(local, w.size());
    local[w.size()] = '\0';
    cstr = local;
  } else {
    heap.assign(w);
    cstr = heap.c_str();
  }
  return strtod_l(cstr, nullptr, c_locale());
}

std::optional<std::int64_t> parse_integer(std::string_view w) {
  std::string_view digits = w;
  if (!digits.empty() && digits[0] == '+') digits.remove_prefix(1);
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc{} || ptr != digits.data() + digits.size()) return std::nullopt;
  return value;
}

}  // namespace mgf::syntax
