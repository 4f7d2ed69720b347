// Transform words (REFERENCE.md §4.1): every option, its operands, and the error cases.
#include "grammar/syntax/transform_words.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/support/diagnostics_matchers.hpp"

namespace mgf::syntax {
namespace {

struct Parsed {
  bool ok;
  std::vector<TransformStep> steps;
  std::vector<std::string> findings;
  std::vector<std::string> messages;
};

Parsed parse(std::string_view words, bool ies = false) {
  const std::string text = std::string("xf ") + std::string(words);
  Scanner s(text);
  LogicalLine l;
  EXPECT_TRUE(s.next(l));
  std::vector<Diagnostic> d;
  DiagnosticSink sink(&d);
  Parsed p;
  p.ok = parse_transform_words(l.tokens.subspan(1), text, ies, &p.steps, sink);
  p.findings = test::findings(d);
  for (const Diagnostic& x : d) p.messages.push_back(x.message);
  return p;
}

TEST(TransformWords, EveryOptionAccepted) {
  const Parsed p = parse("-t 1 2 3 -rx 90 -ry -45 -rz 1e2 -s 2.5 -mx -my -mz -i 3 -a 4 -t 1 0 0");
  EXPECT_TRUE(p.ok);
  EXPECT_TRUE(p.findings.empty());
  using enum TransformOption;
  std::vector<TransformOption> options;
  for (const TransformStep& s : p.steps) options.push_back(s.option);
  EXPECT_EQ(options,
            (std::vector<TransformOption>{Translate, RotateX, RotateY, RotateZ, Scale, MirrorX,
                                          MirrorY, MirrorZ, Iterate, Array, Translate}));
  EXPECT_EQ(p.steps[1].word, 4u);  // -rx is the fifth word
}

TEST(TransformWords, ReferenceErrorCases) {
  // REFERENCE.md §4.1: all ETYPE in the reference.
  for (const char* bad :
       {"-q", "-r", "-rxx 1", "t 1 2 3", "-t 1 2", "-rx", "-t 1 2 3 4", "-mx 1", "-i 1.5 -t 1 0 0",
        "-s 0", "-s 0.0e5", "-a", "-a 1.5", "-a x -t 1 0 0", "-a 1e3", "-m 2"}) {
    const Parsed p = parse(bad);
    EXPECT_FALSE(p.ok) << bad;
    ASSERT_FALSE(p.findings.empty()) << bad;
    EXPECT_TRUE(p.findings[0].starts_with("MGF105")) << bad << ": " << p.findings[0];
  }
}

TEST(TransformWords, ArrayCountsThatAreNotIntegers) {
  // Radiance's parser reads the count with atoi and makes that many instances: the message says
  // how many, and the step stays (the model follows the instances); a bad `-i` is dropped.
  using enum TransformOption;
  const struct {
    const char* count;
    const char* reading;
  } cases[] = {
      {"2.5", "2: 2 instances"},  {"1e3", "1: 1 instance"},          {"x", "0: 1 instance"},
      {"-7.5", "-7: 1 instance"}, {"65538.5", "65538: 2 instances"}, {"+3x", "3: 3 instances"}};
  for (const auto& c : cases) {
    const Parsed p = parse(std::string("-a ") + c.count + " -t 1 0 0");
    EXPECT_FALSE(p.ok) << c.count;
    EXPECT_EQ(p.findings, (std::vector<std::string>{"MGF105@1:7"})) << c.count;
    ASSERT_EQ(p.messages.size(), 1u);
    EXPECT_EQ(p.messages[0], fmt::format("the count of `-a` must be an integer; `{}` is not "
                                         "(Radiance's parser reads it as {})",
                                         c.count, c.reading));
    ASSERT_EQ(p.steps.size(), 2u) << c.count;
    EXPECT_EQ(p.steps[0].option, Array);
    EXPECT_EQ(p.steps[1].option, Translate);
  }
  const Parsed bad_iterate = parse("-i 1.5 -t 1 0 0");
  ASSERT_EQ(bad_iterate.steps.size(), 1u);
  EXPECT_EQ(bad_iterate.steps[0].option, Translate);
  // No count at all is another error, and no step.
  EXPECT_TRUE(parse("-a -t 1 0 0").steps.size() == 1);
}

TEST(TransformWords, OneTypoOneFinding) {
  EXPECT_EQ(parse("-rxx 90 -t 1 2 3").findings, (std::vector<std::string>{"MGF105@1:4"}));
  EXPECT_EQ(parse("-t 1 0 -rxx 90").findings,
            (std::vector<std::string>{"MGF105@1:4", "MGF105@1:11"}));
  EXPECT_EQ(parse("-t 1 2 3 4 5").findings, (std::vector<std::string>{"MGF105@1:13"}));
}

TEST(TransformWords, NegativeOperandsAreNotOptions) {
  EXPECT_TRUE(parse("-t -1 -.5 -2e3 -rz -90").ok);
}

TEST(TransformWords, SilentlyAcceptedCountsAreSyntacticallyFine) {
  // Value warnings for these belong to the model; the words themselves are well formed.
  EXPECT_TRUE(parse("-i 0 -t 1 0 0").ok);
  EXPECT_TRUE(parse("-i -1 -t 1 0 0").ok);
  EXPECT_TRUE(parse("-a 0 -t 1 0 0").ok);
  EXPECT_TRUE(parse("-a -3 -t 1 0 0").ok);
}

TEST(TransformWords, MultiplierOnlyFirstOnIes) {
  EXPECT_TRUE(parse("-m 2 -t 1 0 0", true).ok);
  EXPECT_FALSE(parse("-t 1 0 0 -m 2", true).ok);
  EXPECT_FALSE(parse("-m 2 -t 1 0 0", false).ok);
  EXPECT_FALSE(parse("-m", true).ok);
}

TEST(TransformWords, SuggestionsForNearOptions) {
  std::vector<Diagnostic> d;
  const std::string text = "xf -RX 90";
  Scanner s(text);
  LogicalLine l;
  ASSERT_TRUE(s.next(l));
  DiagnosticSink sink(&d);
  EXPECT_FALSE(parse_transform_words(l.tokens.subspan(1), text, false, nullptr, sink));
  EXPECT_NE(test::message_of(d, "MGF105").find("did you mean `-rx`"), std::string::npos);
}

}  // namespace
}  // namespace mgf::syntax
