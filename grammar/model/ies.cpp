#include "grammar/model/ies.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "grammar/quoted.hpp"
#include "grammar/syntax/lexical.hpp"

namespace mgf::model {
namespace {

// The numbers after the TILT= line, read as a flat list (LM-63 allows any line breaks).
struct NumberStream {
  std::string_view text;
  std::size_t pos = 0;
  std::string bad;  // the first word that was not a number

  std::optional<double> next() {
    while (pos < text.size() &&
           (std::isspace(static_cast<unsigned char>(text[pos])) || text[pos] == ','))
      ++pos;
    if (pos >= text.size()) return std::nullopt;
    const std::size_t start = pos;
    while (pos < text.size() && !std::isspace(static_cast<unsigned char>(text[pos])) &&
           text[pos] != ',')
      ++pos;
    const std::string_view w = text.substr(start, pos - start);
    if (!syntax::is_float_syntax(w)) {
      bad = std::string(w.substr(0, 64));  // (quoted() shortens it, marking the cut)
      return std::nullopt;
    }
    return syntax::parse_float(w);
  }
};

bool is_count(double v) {
  return v >= 1 && v <= 100000 && std::floor(v) == v;
}

}  // namespace

std::optional<std::string> check_ies(std::string_view text, std::string* tilt_file) {
  // Find the TILT= line among the header lines.
  std::size_t pos = 0, line = 0;
  std::string_view tilt;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ' || l.back() == '\t'))
      l.remove_suffix(1);
    std::size_t lead = 0;
    while (lead < l.size() && (l[lead] == ' ' || l[lead] == '\t')) ++lead;
    l.remove_prefix(lead);
    pos = end + 1;
    ++line;
    if (l.starts_with("TILT=") || l.starts_with("TILT =")) {
      tilt = l.substr(l.find('=') + 1);
      break;
    }
    if (line > 1000) break;
  }
  if (tilt.data() == nullptr) return "no TILT= line: this is not an IES LM-63 photometry file";
  while (!tilt.empty() && tilt.front() == ' ') tilt.remove_prefix(1);
  // TILT=<file>: the tilt data are in another file, which the caller looks for.
  if (tilt_file && !tilt.empty() && tilt != "NONE" && tilt != "INCLUDE") *tilt_file = tilt;

  NumberStream in{text, std::min(pos, text.size()), {}};
  auto need = [&](std::string_view) { return in.next(); };
  auto missing = [&](std::string_view what) {
    // (Quoted: the word comes from the file and may hold control bytes; found by review.)
    if (!in.bad.empty()) return fmt::format("{} where {} was expected", mgf::quoted(in.bad), what);
    return fmt::format("the file ends before {}", what);
  };

  if (tilt == "INCLUDE") {
    if (!need("the lamp-to-luminaire geometry")) return missing("the lamp-to-luminaire geometry");
    const auto pairs = need("the number of tilt angles");
    if (!pairs) return missing("the number of tilt angles");
    if (!is_count(*pairs)) return fmt::format("{} tilt angles is not a valid count", *pairs);
    for (int k = 0; k < 2 * static_cast<int>(*pairs); ++k)
      if (!need("tilt angles and multipliers")) return missing("the tilt angles and multipliers");
  }

  static constexpr const char* kHeader[] = {"the number of lamps",
                                            "the lumens per lamp",
                                            "the candela multiplier",
                                            "the number of vertical angles",
                                            "the number of horizontal angles",
                                            "the photometric type",
                                            "the units type",
                                            "the luminous width",
                                            "the luminous length",
                                            "the luminous height",
                                            "the ballast factor",
                                            "the ballast-lamp factor",
                                            "the input watts"};
  double h[13];
  for (int k = 0; k < 13; ++k) {
    const auto v = need(kHeader[k]);
    if (!v) return missing(kHeader[k]);
    h[k] = *v;
  }
  if (!is_count(h[3])) return fmt::format("{} vertical angles is not a valid count", h[3]);
  if (!is_count(h[4])) return fmt::format("{} horizontal angles is not a valid count", h[4]);
  if (h[5] != 1 && h[5] != 2 && h[5] != 3)
    return fmt::format("photometric type {} is not 1 (C), 2 (B) or 3 (A)", h[5]);
  if (h[6] != 1 && h[6] != 2)
    return fmt::format("units type {} is not 1 (feet) or 2 (metres)", h[6]);

  const auto vertical = static_cast<std::size_t>(h[3]), horizontal = static_cast<std::size_t>(h[4]);
  auto angles = [&](std::size_t n, std::string_view what) -> std::optional<std::string> {
    double previous = -1e300;
    for (std::size_t k = 0; k < n; ++k) {
      const auto v = need(what);
      if (!v) return fmt::format("{} (expected {} {}, found {})", missing(what), n, what, k);
      // Where only the last one breaks the order, it is more likely the next list's first
      // number, read because the header's count is one too many. Where the second horizontal
      // angle does, the first is more likely the last vertical angle, left over because the
      // vertical count is one too few (found by review).
      if (*v < previous) {
        const bool vertical_short = what == "horizontal angles" && k == 1;
        return fmt::format(
            "the {} are not in increasing order: number {} of {} is {:g}, after "
            "{:g}{}",
            what, k + 1, n, *v, previous,
            vertical_short ? std::string(" (is the count of vertical angles right?)")
            : k + 1 == n   ? fmt::format(" (is the count of {} right?)", what)
                           : "");
      }
      previous = *v;
    }
    return std::nullopt;
  };
  if (auto p = angles(vertical, "vertical angles")) return p;
  if (auto p = angles(horizontal, "horizontal angles")) return p;
  const std::size_t values = vertical * horizontal;
  for (std::size_t k = 0; k < values; ++k) {
    const auto v = need("candela values");
    if (!v)
      return fmt::format("{} (expected {} candela values, found {})", missing("candela values"),
                         values, k);
  }
  // A whole column of numbers or more left over means that the header's counts do not describe
  // the data (a horizontal angle too few leaves one column of values). Fewer are taken as notes
  // after the data, which real files have ("92.5 paint reflectance") and ies2rad ignores.
  std::size_t extra = 0;
  while (in.next()) ++extra;
  if (extra >= std::max<std::size_t>(vertical, 3))
    return fmt::format(
        "{} more number{} after the {} candela values that {} vertical by {} "
        "horizontal angles call for: the counts in the header do not match the "
        "data",
        extra, extra == 1 ? "" : "s", values, vertical, horizontal);
  return std::nullopt;
}

}  // namespace mgf::model
