#include "grammar/rules.hpp"

#include <array>
#include <cctype>

namespace mgf {
namespace {

using enum Severity;
using enum RuleFamily;

constexpr std::array kCatalog = {
    RuleInfo{
        RuleId::UnknownEntity, "MGF101", "unknown-entity", Syntax, Warning, false,
        "Line starts with a word that is not an MGF entity",
        "Every MGF line begins with one of the 29 entity keywords, compared case-sensitively. A "
        "line with any other first word is an unknown entity: the reference parser warns about "
        "the first one in a file and skips the rest silently, so a misspelt keyword quietly drops "
        "geometry or material data. The diagnostic suggests the keyword you probably meant.",
        "Sph centre 0.5\nsphere centre 0.5", "sph centre 0.5",
        "MG_EUNK \"Unknown entity\" (a warning for the first occurrence only; fatal when the "
        "application disables unknown entities)"},
    RuleInfo{RuleId::WrongArgumentCount, "MGF102", "wrong-argument-count", Syntax, Error, false,
             "Entity has too few or too many arguments",
             "Each entity takes a fixed number of arguments, or a minimum number for the variable "
             "ones (f, fh, prism, cspec, cmix). MGF has no trailing comments: a `#` after the "
             "arguments is just more arguments. The reference parser stops reading the file at the "
             "first such line.",
             "p 0 0\np 1 2 3 # corner", "p 0 0 0\n# corner\np 1 2 3",
             "MG_EARGC \"Wrong number of arguments\""},
    RuleInfo{
        RuleId::WrongArgumentType, "MGF103", "wrong-argument-type", Syntax, Error, false,
        "Argument is not of the type the entity requires",
        "Numeric arguments must be MGF numbers: an optional sign, digits with an optional "
        "decimal point, and an optional exponent (`1`, `-.5`, `2.5e-3`). Hexadecimal, `inf`, "
        "`nan`, decimal commas and Fortran exponents are not numbers. Where an integer is "
        "required (`sides`, `-i`) a float such as `1.0` is wrong too. A vertex argument must "
        "be a name, never a number. The second argument of `c`, `m` and `v` must be exactly `=`.",
        "rd 0,5\nsides 1.0\nsph 0.5 centre", "rd 0.5\nsides 1\nsph centre 0.5",
        "MG_ETYPE \"Wrong argument type\""},
    RuleInfo{RuleId::IllegalName, "MGF104", "illegal-name", Syntax, Error, false,
             "Name defined by c, m, v or o is not a legal MGF name",
             "A name is optional underscores, then an ASCII letter, then any printable ASCII "
             "characters except blanks. Names that start with a digit or a sign, consist only of "
             "underscores, or contain non-ASCII bytes are rejected by the reference parser. "
             "References to names are looked up, not checked, so an illegal name can never be "
             "defined and every use of it fails.",
             "v 1st =\nm _ =", "v v1st =\nm mat =", "MG_EILL \"Illegal argument value\""},
    RuleInfo{
        RuleId::MalformedTransform, "MGF105", "malformed-transform", Syntax, Error, false,
        "Transform words of xf, i or ies are malformed",
        "Transform words are options with a fixed number of operands: `-t dx dy dz`, `-rx`, "
        "`-ry`, `-rz` and `-s` with one number (the scale must not be zero), `-mx`, `-my`, "
        "`-mz` with none, `-i N` and `-a N` with an integer count. `-m f` (luminous "
        "multiplier) is allowed only as the first option of `ies`. Anything else, such as an "
        "unknown option, a missing operand or a stray word, makes the whole transform invalid.",
        "xf -t 1 0\nxf -rxx 90\nxf -a", "xf -t 1 0 0\nxf -rx 90\nxf -a 4 -t 1 0 0",
        "MG_ETYPE \"Wrong argument type\"; `-a` without a count crashes the reference parser"},
    RuleInfo{
        RuleId::MalformedHole, "MGF106", "malformed-hole", Syntax, Error, false,
        "Face with holes has a contour of fewer than three vertices",
        "`fh` lists the outer contour, then each hole after a `-` separator. Every contour, the "
        "outer one and each hole, needs at least three vertices.",
        "fh a b - c d e\nfh a b c - d e", "fh a b c - d e f",
        "MG_EARGC \"Wrong number of arguments\""},
    RuleInfo{RuleId::LineTooLong, "MGF107", "line-too-long", Syntax, Error, false,
             "Logical line is longer than the MGF limit of 4096 bytes",
             "A logical line (physical lines joined by backslash continuation), counted with its "
             "line ends and continuation backslashes, may not exceed 4096 bytes. Split long "
             "polygons into several faces and long spectra into coarser samples. The tools keep "
             "parsing the rest of the file.",
             "f v1 v2 v3 ... (5000 bytes)", "f v1 v2 v3 ... (two shorter faces)",
             "MG_ELINE \"Input line too long\" (fatal; the reported line number is one too low)"},
    RuleInfo{
        RuleId::TooManyWords, "MGF108", "too-many-words", Syntax, Error, false,
        "Logical line has more than 1023 words",
        "The reference parser stores at most 1023 words per logical line, the keyword "
        "included. So a face has at most 1022 vertices, a prism 1021, a `cspec` 1020 samples, a "
        "`cmix` 511 pairs, and a comment 1022 words. All words are still read and checked here.",
        "f v1 v2 ... v1100", "f v1 ... v1000\nf ...", "MG_EARGC \"Wrong number of arguments\""},
    RuleInfo{RuleId::NulByte, "MGF109", "nul-byte", Syntax, Error, false,
             "Line contains a NUL byte",
             "MGF is text. The reference parser reads lines as C strings, so a NUL byte silently "
             "ends the line there (and ends the whole file when it starts a line). This usually "
             "means a binary or UTF-16 file was given as MGF.",
             "p 1 2\\0 3", "p 1 2 3", "silently truncates the line at the NUL"},
    RuleInfo{RuleId::NumberOverflow, "MGF110", "number-overflow", Syntax, Error, false,
             "Number is too large for a double and becomes infinite",
             "A literal beyond about 1.8e308 cannot be represented; the reference parser silently "
             "turns it into infinity, which then spreads NaN through every transform and "
             "computation that uses it.",
             "p 1e999 0 0", "p 1e300 0 0", "accepted silently as infinity"},
    RuleInfo{RuleId::NumberUnderflow, "MGF111", "number-underflow", Syntax, Warning, false,
             "Non-zero number is too small for a double and becomes zero",
             "A non-zero literal below about 4.9e-324 in magnitude rounds to zero. The written "
             "value is lost; write 0 if zero is meant.",
             "rd 1e-400", "rd 0", "accepted silently as 0"},
    RuleInfo{
        RuleId::SubnormalNumber, "MGF112", "subnormal-number", Syntax, Warning, false,
        "Number is subnormal and loses precision",
        "Magnitudes below about 2.2e-308 are stored as subnormal doubles with fewer significant "
        "bits, so the value is not what was written and arithmetic on it is slow and "
        "inaccurate. Such values are almost always a unit or export mistake.",
        "p 4e-320 0 0", "p 0 0 0", "accepted with reduced precision"},
    RuleInfo{RuleId::IntegerOutOfRange, "MGF113", "integer-out-of-range", Syntax, Error, false,
             "Integer argument does not fit in 32 bits",
             "Integer arguments (`sides`, the counts of `-i` and `-a`) are read with C `atoi`, "
             "whose result is undefined for values outside the 32-bit range.",
             "xf -i 99999999999 -rz 1", "xf -i 360 -rz 1", "undefined behaviour in atoi"},
    RuleInfo{
        RuleId::CommentNeedsSpace, "MGF114", "comment-needs-space", Syntax, Warning, true,
        "`#` is not followed by a blank, so the line is not a comment",
        "A comment is the entity `#`, and keywords are whole words: `#note` is the unknown "
        "entity `#note`, not a comment. Many home-grown parsers accept it, the reference parser "
        "does not. The fix inserts a blank after `#`.",
        "#reception area", "# reception area",
        "MG_EUNK \"Unknown entity\" (a warning for the first occurrence only)"},
    RuleInfo{RuleId::StrayBackslash, "MGF115", "stray-backslash", Syntax, Warning, false,
             "Backslash at the end of a line does not continue it",
             "Only a backslash immediately before the line end continues a line. With blanks after "
             "it, or at the very end of the file, the backslash is an ordinary character and "
             "becomes part of the arguments.",
             "p 1 2 \\ \n3", "p 1 2 \\\n3",
             "the backslash becomes an argument: MG_ETYPE or MG_EARGC"},
    RuleInfo{RuleId::EmptyHole, "MGF116", "empty-hole", Syntax, Warning, false,
             "Face with holes has a `-` separator with no hole after it",
             "A trailing `-`, or two `-` in a row, describe an empty hole. The reference converter "
             "ignores a trailing separator and turns a doubled one into a repeated vertex.",
             "fh a b c d -\nfh a b c d - - e f g", "fh a b c d\nfh a b c d - e f g",
             "accepted silently"},
    RuleInfo{RuleId::CommentSwallowsEntity, "MGF117", "comment-swallows-entity", Syntax, Warning,
             false,
             "Comment ends with a backslash and swallows the next line, which looks like an entity",
             "Continuation applies to comments too: a comment whose line ends with a backslash "
             "continues on the next physical line, which is then part of the comment. When that "
             "line starts with an entity keyword it was almost certainly meant to be read.",
             "# see C:\\\nf a b c", "# see C:\\ (drive)\nf a b c", "the next line is ignored"},
    RuleInfo{
        RuleId::InvalidUtf8, "MGF118", "invalid-utf8", Syntax, Warning, false,
        "Line contains bytes that are not valid UTF-8",
        "MGF is an ASCII format. Bytes that do not form valid UTF-8 usually come from a legacy "
        "8-bit encoding (Latin-1 names in comments); editors and the language server cannot "
        "show them reliably. Re-encode the file as UTF-8 or ASCII.",
        "# caf\\xE9", "# cafe", ""},
    RuleInfo{RuleId::CrLineEnd, "MGF501", "cr-line-end", Portability, Warning, false,
             "File uses carriage returns alone as line ends",
             "The MGF specification allows LF, CR LF or CR alone to end a line, and these tools "
             "accept all three. The reference parser only recognises LF, so it reads a file with "
             "CR-only line ends (classic Mac OS) as one enormous line and rejects it.",
             "v a =\\rp 0 0 0\\r", "v a =\\np 0 0 0\\n",
             "the whole file is one line: MG_EARGC or MG_ELINE"},
    RuleInfo{RuleId::CrlfContinuation, "MGF502", "crlf-continuation", Portability, Warning, false,
             "Backslash continuation before a CR LF line end",
             "The specification allows CR LF line ends, and a backslash before them continues the "
             "line here. The reference parser only checks the byte before LF, which is CR, so on "
             "POSIX systems it does not join the lines: the backslash becomes an argument and the "
             "next physical line is read as a separate, usually unknown, entity. Convert the file "
             "to LF line ends.",
             "cspec 380 780 1 2 \\\\\\r\\n  3 4\\r\\n", "cspec 380 780 1 2 \\\\\\n  3 4\\n",
             "the lines are not joined: MG_ETYPE, MG_EARGC or MG_EUNK"},
    RuleInfo{RuleId::ReferenceLineLimit, "MGF503", "reference-line-limit", Portability, Warning,
             false, "Logical line of 4095 or 4096 bytes exceeds the reference parser's limit",
             "The specification allows logical lines of up to 4096 bytes, but the reference parser "
             "rejects lines of more than 4094 bytes (counting line ends and continuation "
             "backslashes). Shorten the line by a few bytes.",
             "(a 4096-byte line)", "(a line of at most 4094 bytes)",
             "MG_ELINE \"Input line too long\""},
    RuleInfo{RuleId::NonAscii, "MGF504", "non-ascii", Portability, Info, false,
             "Line contains non-ASCII characters",
             "MGF is an ASCII format: names must be ASCII, and other programs may not read "
             "non-ASCII text in comments consistently. Inside names or numbers these bytes are "
             "errors of their own; this note covers the rest (comments, paths).",
             "# Größe in Metern", "# size in metres", ""},
};

static_assert(
    [] {
      for (std::size_t i = 0; i < kCatalog.size(); ++i)
        if (static_cast<std::size_t>(kCatalog[i].id) != i) return false;
      return true;
    }(),
    "kCatalog must list rules in RuleId order");

bool iequal(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

}  // namespace

std::span<const RuleInfo> rule_catalog() {
  return kCatalog;
}

const RuleInfo& rule_info(RuleId id) {
  return kCatalog[static_cast<std::size_t>(id)];
}

std::optional<RuleId> find_rule(std::string_view code_or_name) {
  for (const RuleInfo& r : kCatalog)
    if (iequal(r.code, code_or_name) || r.name == code_or_name) return r.id;
  return std::nullopt;
}

std::string_view severity_name(Severity s) {
  switch (s) {
    case Severity::Error:
      return "error";
    case Severity::Warning:
      return "warning";
    case Severity::Info:
      return "info";
    case Severity::Hint:
      return "hint";
  }
  return "error";
}

std::string_view family_name(RuleFamily f) {
  switch (f) {
    case RuleFamily::Syntax:
      return "syntax";
    case RuleFamily::Reference:
      return "reference";
    case RuleFamily::Semantics:
      return "semantics";
    case RuleFamily::Physics:
      return "physics";
    case RuleFamily::Portability:
      return "portability";
    case RuleFamily::Style:
      return "style";
  }
  return "syntax";
}

}  // namespace mgf
