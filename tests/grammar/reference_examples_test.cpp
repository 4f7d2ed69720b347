// The lexical rules of REFERENCE.md §1 and the syntax-level verdicts of EXAMPLES.md, each with the
// documented result. Where these tools deliberately differ from Radiance's parser (because it is
// buggy or stricter than the specification), the test says so and why.
#include <gtest/gtest.h>

#include <string>

#include "tests/support/diagnostics_matchers.hpp"

namespace mgf {
namespace {

using test::syntax_diagnostics;
using test::syntax_findings;

// ---- REFERENCE.md §1.1 lines and line ends ------------------------------------------------------

TEST(Lexical, CrlfFilesWorkForOrdinaryLines) {
  EXPECT_CLEAN("v a =\r\n\tp 1 2 3\r\nf a a a\r\n");
}

// Deliberate difference: the spec allows CR line ends; the reference reads the file as one line.
// We parse it by the spec and warn once for the file.
TEST(Lexical, CrOnlyFilesParseAndWarnOnce) {
  EXPECT_FINDINGS("v a =\r\tp 1 2 3\rv b =\r", "MGF501@1:6");
  const auto d = syntax_diagnostics("a =\rb\rc\r");
  EXPECT_NE(test::message_of(d, "MGF501").find("3 lines"), std::string::npos);
}

TEST(Lexical, BlankAndIndentedLines) {
  EXPECT_CLEAN("\n   \n\t\t\nm x =\n\t  rd .5\n");
}

// One finding for the NUL: what the words from it on would say of the line (a word that is no
// number, a count of arguments) is not what Radiance's parser reads, which stops at the NUL.
TEST(Lexical, NulByteIsAnError) {
  EXPECT_FINDINGS(std::string("p 1 2\0 3\n", 9), "MGF109@1:6");
  EXPECT_FINDINGS(std::string("sph a \0 1\n", 10), "MGF109@1:7");
  // What Radiance reads of the keyword is checked: `sph` is known (MGF109 says it ends there),
  // `s` and `xyzzy` are not (found by review: the NUL right after a keyword hid MGF101).
  EXPECT_FINDINGS(std::string("sph\0 a 1\n", 9), "MGF109@1:4");
  EXPECT_FINDINGS(std::string("s\0ph a 1\n", 9), "MGF101@1:1", "MGF109@1:2");
  EXPECT_FINDINGS(std::string("xyzzy\0 1\n", 9), "MGF101@1:1", "MGF109@1:6");
  EXPECT_FINDINGS(std::string("\0sph a 1\n", 9), "MGF109@1:1");
  // An unknown keyword before the NUL is still one.
  EXPECT_FINDINGS(std::string("foo a\0\n", 7), "MGF101@1:1", "MGF109@1:6");
}

// ---- §1.2 continuation
// ---------------------------------------------------------------------------

TEST(Lexical, ContinuationActsAsWhiteSpace) {
  EXPECT_CLEAN("p 1\\\n2 3\n");
}

// Deliberate difference: before CR LF a backslash continues the line (spec); the reference
// misreads it, so we warn (MGF502) instead of failing.
TEST(Lexical, BackslashBeforeCrLf) {
  EXPECT_FINDINGS("v a =\r\np 1 2 \\\r\n3\r\n", "MGF502@2:7");
}

TEST(Lexical, OneCrLfFindingPerEntity) {
  const auto d = syntax_diagnostics("cspec 380 780 \\\r\n 1 2 \\\r\n 3 4\r\n");
  EXPECT_EQ(test::findings(d), (std::vector<std::string>{"MGF502@1:15"}));
  EXPECT_NE(test::message_of(d, "MGF502").find("2 in this entity"), std::string::npos);
}

TEST(Lexical, BackslashAtEndOfFileIsNotAContinuation) {
  // `3\` is a word: a type error, exactly as in the reference, plus the explanation.
  EXPECT_FINDINGS("p 1 2 3\\", "MGF103@1:7", "MGF115@1:8");
}

TEST(Lexical, BackslashThenBlankIsNotAContinuation) {
  EXPECT_FINDINGS("p 1 2 \\ \n3\n", "MGF103@1:7", "MGF115@1:7", "MGF101@2:1");
}

TEST(Lexical, CommentContinuationSwallowsTheNextLine) {
  // Documented behaviour; we warn only when the swallowed line reads as a valid entity.
  EXPECT_FINDINGS("# see \\\nf a b c\n", "MGF117@2:1");
  EXPECT_CLEAN("# a long comment \\\n  continued in prose\n");
  EXPECT_CLEAN("# a long comment \\\n  p is for point\n");                  // not a valid `p`
  EXPECT_FINDINGS("# a long comment \\\n  f is a letter\n", "MGF117@2:3");  // a valid face!
  // Every swallowed line of one comment continued many times (one pass over its words).
  EXPECT_FINDINGS("# a \\\nsph a 1 \\\n# x\\\ncyl a 1 b \\\nzz\\\nsph b 2\n", "MGF117@2:1",
                  "MGF117@4:1", "MGF117@6:1");
}

// ---- §1.3 limits --------------------------------------------------------------------------------

std::string line_of(std::size_t bytes_with_lf) {
  // "# " + filler + "\n" totalling `bytes_with_lf` bytes.
  return "# " + std::string(bytes_with_lf - 3, 'x') + "\n";
}

TEST(Lexical, LineLengthLimits) {
  EXPECT_CLEAN(line_of(4094));                   // longest the reference accepts
  EXPECT_FINDINGS(line_of(4095), "MGF503@1:1");  // spec yes, reference no
  EXPECT_FINDINGS(line_of(4096), "MGF503@1:1");
  EXPECT_FINDINGS(line_of(4097), "MGF107@1:1");  // beyond the spec
  EXPECT_CLEAN("# " + std::string(4092, 'x'));   // 4094 bytes without a final LF
  EXPECT_FINDINGS("# " + std::string(4093, 'x'), "MGF503@1:1");
}

TEST(Lexical, LimitCountsContinuationsAndLineEnds) {
  const std::string half = std::string(2045, 'x');
  EXPECT_CLEAN("# " + half + " " + half + "\n");  // 2 + 2045 + 1 + 2045 + 1 = 4094 bytes
  // The same words continued: the backslash and the inner LF add 2 bytes, 4096 in all.
  EXPECT_FINDINGS("# " + half + " \\\n" + half + "\n", "MGF503@1:1");
}

TEST(Lexical, RestOfFileIsStillParsedAfterALongLine) {
  EXPECT_FINDINGS(line_of(5000) + "p 0 0\n", "MGF107@1:1", "MGF102@2:1");
}

// ---- §1.4–1.6 tokens, comments, keywords ------------------------------------------------------

TEST(Lexical, VerticalTabAndFormFeedSeparate) {
  EXPECT_CLEAN("p\v1\f2\t3\n");
}

TEST(Lexical, NoTrailingComments) {
  EXPECT_FINDINGS("p 0 0 0 # note\n", "MGF102@1:9");
}

TEST(Lexical, KeywordsAreCaseSensitive) {
  EXPECT_FINDINGS("F a b c\nSph a 1\n", "MGF101@1:1", "MGF101@2:1");
}

TEST(Lexical, HashWordIsAnUnknownEntity) {
  EXPECT_FINDINGS("#no-blank here\n", "MGF114@1:1");
}

TEST(Lexical, NonAsciiInCommentsIsANote) {
  EXPECT_FINDINGS(
      "# Gr\xc3\xb6\xc3\x9f"
      "e\n",
      "MGF504@1:5");
  EXPECT_FINDINGS("# caf\xe9\n", "MGF118@1:6");
  // The range is the whole character (two bytes here), never half of one.
  const auto d = test::syntax_diagnostics("# caf\xc3\xa9 ok\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].range.start.offset, 5u);
  EXPECT_EQ(d[0].range.end.offset, 7u);
  const auto four = test::syntax_diagnostics("# \xf0\x9f\x98\x80\n");
  ASSERT_EQ(four.size(), 1u);
  EXPECT_EQ(four[0].range.end.offset - four[0].range.start.offset, 4u);
}

// ---- EXAMPLES.md --------------------------------------------------------------------------------

TEST(Examples, MinimalScene) {
  EXPECT_CLEAN(
      "# A single white square tile, 2 m on a side, facing +Z\n"
      "m white =\n\tc\n\trd 0.8\nv s0 =\n\tp 0 0 0\nv s1 =\n\tp 2 0 0\nv s2 =\n\tp 2 2 0\n"
      "v s3 =\n\tp 0 2 0\nf s0 s1 s2 s3\n");
}

TEST(Examples, LexicalValid) {
  EXPECT_CLEAN(
      "# A comment needs a blank after the pound sign; \\\n"
      "  this second physical line is still part of the comment\n"
      "v a =\n\tp 1.5 \\\n\t  -2 \\\n\t  +.25e1\n");
}

TEST(Examples, TrailingCommentLine2) {
  EXPECT_FINDINGS("v a =\np 0 0 0 # trailing comment\n", "MGF102@2:9");
}

TEST(Examples, NamedContextErrors) {
  EXPECT_CLEAN("m blue");  // undefined name: a model finding, not syntax
  EXPECT_CLEAN("c red=");  // the name `red=`: undefined, again a model finding
  EXPECT_FINDINGS("v 1st =", "MGF104@1:3");
  EXPECT_FINDINGS("c a b", "MGF103@1:5");
  EXPECT_FINDINGS("v a = b c", "MGF102@1:9");
}

TEST(Examples, Colours) {
  EXPECT_CLEAN(
      "c R =\n\tcxy 0.640 0.330\nc G =\n\tcxy 0.290 0.600\nc B =\n\tcxy 0.150 0.060\n"
      "c white =\n\tcmix 0.265 R 0.670 G 0.065 B\nc tungsten =\n\tcct 2856\n"
      "c sodium =\n\tcspec 580 600 0 1 0\nc warm =\n\tcmix 3 tungsten 1 white\n");
  EXPECT_FINDINGS("c\ncspec 380 780 1\n", "MGF102@2:1");
}

TEST(Examples, Materials) {
  EXPECT_CLEAN(
      "m glass =\n\tsides 2\n\tir 1.52 0\n\tc\n\trs 0.08 0\n\tc\n\t\tcxy 0.30 0.33\n\tts 0.85 0\n"
      "m lamp =\n\tc\n\t\tcct 3000\n\ted 5000\n");
  EXPECT_FINDINGS("m x =\nsides 1.0\n", "MGF103@2:7");
}

TEST(Examples, Transforms) {
  EXPECT_CLEAN("xf -t 1 0 0 -rz 90\nxf\nxf -t 0 0 5\n\txf -rz 90\n\txf\nxf\n");
  EXPECT_FINDINGS("xf -s 0", "MGF105@1:4");
  EXPECT_FINDINGS("xf -rx", "MGF105@1:4");
  EXPECT_FINDINGS("xf -t 1 0", "MGF105@1:4");
  EXPECT_CLEAN("xf -i -1 -t 1 0 0");  // accepted (a model warning: applied zero times)
  EXPECT_CLEAN("xf -s -2");
}

TEST(Examples, Arrays) {
  EXPECT_CLEAN(
      "o grid\n\txf -a 3 -t 2 0 0 -a 2 -t 0 2 0 -i 1 -t 0 0 1\n\t\tsph c0 0.25\n\txf\no\n");
  EXPECT_CLEAN("xf -a 0 -t 1 0 0\nxf -a -3 -t 1 0 0\n");  // model warnings, not syntax
  // Deliberate difference: the reference silently makes one instance of `-a x` and `-a 1e3`; a
  // count that is not an integer is malformed.
  EXPECT_FINDINGS("xf -a x -t 1 0 0", "MGF105@1:7");
  EXPECT_FINDINGS("xf -a 1e3 -t 1 0 0", "MGF105@1:7");
  // Deliberate difference: `-a` without a count crashes the reference; here it is an error.
  EXPECT_FINDINGS("xf -a", "MGF105@1:4");
}

TEST(Examples, Includes) {
  EXPECT_CLEAN("i lib/tile.mgf -t 5 0 0\ni lib/tile.mgf -a 4 -t 1 0 0\n");
  EXPECT_FINDINGS("i lib/tile.mgf -q", "MGF105@1:16");
  EXPECT_FINDINGS("i", "MGF102@1:1");
}

TEST(Examples, Holes) {
  EXPECT_CLEAN("fh w1 w2 w3 w4 - h1 h2 h3 h4\nf w1 w2 w3 w4 h4 h1 h2 h3 h4 w4\n");
  EXPECT_FINDINGS("fh a b - a b c", "MGF106@1:4");
  EXPECT_FINDINGS("fh a b c - a d", "MGF106@1:10");
  EXPECT_FINDINGS("fh a b c -", "MGF116@1:10");  // accepted by the reference: a warning
}

TEST(Examples, CurvedPrimitives) {
  EXPECT_CLEAN(
      "cyl base 0.3 top\nring base 0 0.3\nring top 0 0.3\ncone top 0.3 tip 0\nsph tip 0.05\n"
      "torus base 0.3 0.4\n");
  EXPECT_FINDINGS("ring c x 1", "MGF103@1:8");
}

TEST(Examples, Prism) {
  EXPECT_CLEAN("prism q0 q1 q2 q3 1\n");
  EXPECT_FINDINGS("prism a b 1", "MGF102@1:1");
  EXPECT_FINDINGS("prism a b c x", "MGF103@1:13");
}

}  // namespace
}  // namespace mgf
