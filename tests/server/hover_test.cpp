#include "server/features/hover.hpp"

#include <gtest/gtest.h>

namespace mgf::lsp {
namespace {

// Hover at the first occurrence of `marker` in `text` (the marker is not removed: it is a word).
std::optional<HoverInfo> hover(const std::string& text, const std::string& at,
                               std::size_t nth = 0) {
  std::size_t pos = text.find(at);
  while (nth-- > 0) pos = text.find(at, pos + 1);
  EXPECT_NE(pos, std::string::npos);
  return hover_at(text, LineTable(text), static_cast<std::uint32_t>(pos));
}

TEST(Hover, KeywordShowsSummarySignatureAndDescription) {
  const auto h = hover("v c =\n\tp 0 0 0\nsph c 0.5\n", "sph");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find("\n\n")), "**`sph`** — sphere");
  EXPECT_NE(h->markdown.find("```\nsph vc radius\n```"), std::string::npos);
  EXPECT_NE(h->markdown.find("A sphere of the given radius"), std::string::npos);
  EXPECT_EQ(h->range.start.line, 2u);
  EXPECT_EQ(h->range.start.column, 0u);
  EXPECT_EQ(h->range.end.column, 3u);
}

TEST(Hover, ArgumentIsHighlightedInTheSignature) {
  const auto h = hover("cone a 1 b 2\n", "2");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown,
            "`cone` v1 rad1 v2 **rad2**\n\n**rad2**: radius at v2 (m)\n\n"
            "**`cone`** — truncated right cone (open-ended)");
  EXPECT_EQ(h->range.start.column, 11u);
}

TEST(Hover, VariadicArgumentsAreNumberedAsWritten) {
  auto h = hover("f a b c d\n", "c");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')), "`f` v1 v2 **v3** v4");
  h = hover("prism a b c 0.5\n", "0.5");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')), "`prism` v1 v2 v3 **length**");
  h = hover("prism a\n", "a");  // too short: read from the left, `a` is the first vertex
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')), "`prism` **v1** v2 v3 length");
  h = hover("cmix .3 red .7 blue\n", "blue");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')), "`cmix` w1 c1 w2 **c2**");
  h = hover("cspec 400 700 1 2 3\n", "700");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')), "`cspec` l_min **l_max** v1 v2 v3");
}

TEST(Hover, LongSignaturesAreElidedAroundTheArgument) {
  std::string face = "f";
  for (int i = 0; i < 40; ++i) face += " v" + std::to_string(i);
  const auto h = hover(face + "\n", "v20");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')),
            "`f` v1 v2 … v19 v20 **v21** v22 v23 … v39 v40");
}

TEST(Hover, ContextControlAndObject) {
  auto h = hover("m red = base\n", "base");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')), "`m` id = **template**");
  h = hover("o chair\n", "chair");
  ASSERT_TRUE(h);
  EXPECT_NE(h->markdown.find("**name**: object name"), std::string::npos);
}

TEST(Hover, TransformOptionsAndOperands) {
  auto h = hover("xf -rz 90 -t 1 2 3\n", "-t");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown, "`-t` dx dy dz\n\n**`-t`** — translate (transform option of `xf`)");
  h = hover("xf -rz 90 -t 1 2 3\n", "2");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown,
            "`-t` dx **dy** dz\n\n**dy**: operand 2 of `-t` (number)\n\n"
            "**`-t`** — translate (transform option of `xf`)");
  h = hover("i lamp.mgf -a 4 -t 1 0 0\n", "4");
  ASSERT_TRUE(h);
  EXPECT_NE(h->markdown.find("**N**: operand 1 of `-a` (integer)"), std::string::npos);
  EXPECT_NE(h->markdown.find("transform option of `i`"), std::string::npos);
  h = hover("i lamp.mgf -a 4\n", "lamp.mgf");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')), "`i` **path** [xform]");
  EXPECT_FALSE(hover("xf -q 1\n", "-q")) << "unknown option: nothing reliable to say";
}

TEST(Hover, FaceWithHoles) {
  const auto h = hover("fh a b c - d e f\n", "e");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find("\n\n")), "`fh` … **h2** …");
  EXPECT_NE(h->markdown.find("(hole 1)"), std::string::npos);
}

TEST(Hover, ContinuedLinesAreOneEntity) {
  const std::string text = "# note\nsph \\\n  centre \\\n  0.25\n";
  const auto h = hover(text, "0.25");
  ASSERT_TRUE(h);
  EXPECT_EQ(h->markdown.substr(0, h->markdown.find('\n')), "`sph` vc **radius**");
  EXPECT_EQ(h->range.start.line, 3u);
}

TEST(Hover, NothingOnBlanksCommentsUnknownKeywordsAndBeyondTheText) {
  EXPECT_FALSE(hover_at("sph a  1\n", LineTable("sph a  1\n"), 6)) << "between two blanks";
  EXPECT_FALSE(hover("# text here\n", "text"));
  EXPECT_TRUE(hover("# text here\n", "#"));
  EXPECT_FALSE(hover("sphere a 1\n", "sphere"));
  EXPECT_FALSE(hover("sph a 1 extra\n", "extra")) << "no slot for a surplus argument";
  const std::string t = "sph a 1";
  EXPECT_FALSE(hover_at(t, LineTable(t), 99));
  EXPECT_TRUE(hover_at(t, LineTable(t), 3)) << "just after a word counts as on it";
}

TEST(Hover, PlainTextFallback) {
  EXPECT_EQ(markdown_to_plaintext("**`sph`** — sphere\n\n```\nsph vc radius\n```\n"),
            "sph — sphere\n\nsph vc radius\n");
  EXPECT_EQ(markdown_to_plaintext("`cone` v1 **rad1** v2\n\n**rad1**: radius at v1 (m)"),
            "cone v1 [rad1] v2\n\n[rad1]: radius at v1 (m)");
}

}  // namespace
}  // namespace mgf::lsp
