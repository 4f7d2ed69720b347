// Transcript tests of code actions: the linter's fixes as quick fixes, suppression comments
// (checked by applying them and reading the diagnostics published afterwards), and fix-all.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/server/lsp_test_client.hpp"

namespace mgf::lsp::test {
namespace {

const std::string kUri = "file:///tmp/mgfls_code_action/scene.mgf";
const char* kLiterals =
    R"({"textDocument":{"codeAction":{"codeActionLiteralSupport":{"codeActionKind":{
        "valueSet":["quickfix","source.fixAll"]}}}}})";

// Applies LSP text edits (ASCII text: characters are bytes) to `text`, last first. Lines end as
// the protocol says: at LF, CR LF or a lone CR; a character past a line's end is its end.
std::string apply(std::string text, Json edits) {
  std::vector<std::size_t> starts{0}, ends;
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n' || text[i] == '\r') {
      ends.push_back(i);
      if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      starts.push_back(i + 1);
    }
  ends.push_back(text.size());
  const auto offset = [&](const Json& p) {
    const auto line = p["line"].get<std::size_t>();
    return std::min(starts.at(line) + p["character"].get<std::size_t>(), ends.at(line));
  };
  std::vector<std::pair<std::size_t, Json>> sorted;
  for (const Json& e : edits) sorted.emplace_back(offset(e["range"]["start"]), e);
  std::sort(sorted.begin(), sorted.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [at, e] : sorted)
    text.replace(at, offset(e["range"]["end"]) - at, e["newText"].get<std::string>());
  return text;
}

class CodeActions : public ::testing::Test {
 protected:
  void open(const std::string& text) {
    text_ = text;
    c_.initialize(Json::parse(kLiterals));
    c_.open(kUri, text);
    c_.flush();
  }
  Json actions(std::uint32_t line, std::uint32_t from, std::uint32_t to, Json only = nullptr) {
    Json context = {{"diagnostics", Json::array()}};
    if (!only.is_null()) context["only"] = std::move(only);
    const Json r = c_.request("textDocument/codeAction", {{"textDocument", {{"uri", kUri}}},
                                                          {"range", range(line, from, line, to)},
                                                          {"context", context}});
    EXPECT_FALSE(r.contains("error")) << r.dump();
    return r["result"];
  }
  static const Json* titled(const Json& actions, const std::string& title) {
    for (const Json& a : actions)
      if (a["title"] == title) return &a;
    return nullptr;
  }
  // Applies the action's edit as the client would, and returns the codes published after it.
  std::vector<std::string> apply_and_reanalyse(const Json& action) {
    text_ = apply(text_, action["edit"]["changes"][kUri]);
    c_.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", ++version_}}},
                                         {"contentChanges", Json::array({{{"text", text_}}})}});
    c_.flush();
    const Json published = c_.last_diagnostics(kUri);
    EXPECT_EQ(published["version"], version_);
    std::vector<std::string> codes;
    for (const Json& d : published["diagnostics"]) codes.push_back(d["code"]);
    return codes;
  }

  TestClient c_;
  std::string text_;
  int version_ = 1;
};

TEST_F(CodeActions, CapabilityIsAdvertised) {
  EXPECT_EQ(c_.initialize(
                Json::parse(kLiterals))["capabilities"]["codeActionProvider"]["codeActionKinds"],
            Json::parse(R"(["quickfix","source.fixAll.mgf"])"));
}

TEST(CodeActionsWithoutLiterals, AreNeitherDescribedNorSent) {
  // Such a client takes Command objects only, and every action here is an edit.
  TestClient c;
  EXPECT_EQ(c.initialize()["capabilities"]["codeActionProvider"], true);
  c.open(kUri, "#note\n");
  c.flush();
  const Json r =
      c.request("textDocument/codeAction", {{"textDocument", {{"uri", kUri}}},
                                            {"range", range(0, 0, 0, 0)},
                                            {"context", {{"diagnostics", Json::array()}}}});
  EXPECT_EQ(r["result"], Json::array());
}

TEST_F(CodeActions, ARuleIsAddedBeforeTheReason) {
  open("# mgflint: disable-next-line undefined-vertex -- legacy scene\nf a b q \n");
  const Json a = actions(1, 0, 9);
  const Json* line = titled(a, "Disable trailing-whitespace (MGF603) for this line");
  ASSERT_NE(line, nullptr) << a.dump();
  EXPECT_EQ(apply_and_reanalyse(*line), std::vector<std::string>{}) << text_;
  EXPECT_EQ(text_,
            "# mgflint: disable-next-line undefined-vertex,trailing-whitespace -- legacy scene\n"
            "f a b q \n");
}

TEST_F(CodeActions, NoLineSuppressionWhereItCannotReach) {
  // Trailing blanks on a blank line: disable-next-line would apply to the line after it.
  open("v a =\n\tp 0 0 0\n   \nsph a 1\n");
  const Json a = actions(2, 1, 1);
  EXPECT_EQ(titled(a, "Disable trailing-whitespace (MGF603) for this line"), nullptr) << a.dump();
  EXPECT_NE(titled(a, "Disable trailing-whitespace (MGF603) for this file"), nullptr);
}

// The findings about the file's line ends are suppressed for the file only: a comment line
// above would end in the reported line end itself and carry the finding (found by review).
// A directive-looking line that continues the line before it (`\` at that line's end) is more
// words of it, not a comment: the suppression goes on a line of its own (found by review).
TEST_F(CodeActions, AContinuationIsNoDirectiveToExtend) {
  open(
      "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nf a b \\\n# mgflint: disable-next-line non-ascii\n"
      "f a b zz\n");
  const Json a = actions(6, 6, 6);
  const Json* line = titled(a, "Disable undefined-vertex (MGF201) for this line");
  ASSERT_NE(line, nullptr) << a.dump();
  const Json edit = (*line)["edit"];
  EXPECT_NE(edit.dump().find("# mgflint: disable-next-line undefined-vertex"), std::string::npos)
      << edit.dump();
}

TEST_F(CodeActions, LineEndFindingsAreSuppressedForTheFileOnly) {
  open("v a =\r\tp 0 0 0\rsph a 1\r");
  const Json a = actions(0, 5, 5);
  EXPECT_EQ(titled(a, "Disable cr-line-end (MGF501) for this line"), nullptr) << a.dump();
  const Json* file = titled(a, "Disable cr-line-end (MGF501) for this file");
  ASSERT_NE(file, nullptr) << a.dump();
  EXPECT_EQ(apply_and_reanalyse(*file), std::vector<std::string>{}) << text_;
}

TEST_F(CodeActions, InsertedLinesKeepTheFilesLineEnds) {
  open("v a =\r\n\tp 0 0 0\r\nf a b q\r\n");
  const Json a = actions(2, 6, 6);
  const Json* line = titled(a, "Disable undefined-vertex (MGF201) for this line");
  ASSERT_NE(line, nullptr) << a.dump();
  EXPECT_EQ((*line)["edit"]["changes"][kUri][0]["newText"],
            "# mgflint: disable-next-line undefined-vertex\r\n");
}

TEST_F(CodeActions, AFixIsAPreferredQuickFix) {
  open("#note\nv a =\n");
  const Json a = actions(0, 0, 0);
  const Json* fix = titled(a, "Insert a blank after `#`");
  ASSERT_NE(fix, nullptr) << a.dump();
  EXPECT_EQ((*fix)["kind"], "quickfix");
  EXPECT_EQ((*fix)["isPreferred"], true);
  EXPECT_EQ((*fix)["diagnostics"][0]["code"], "MGF114");
  EXPECT_EQ((*fix)["edit"]["changes"][kUri],
            Json::parse(R"([{"range":{"start":{"line":0,"character":1},
                            "end":{"line":0,"character":1}},"newText":" "}])"));
  const std::vector<std::string> after = apply_and_reanalyse(*fix);
  EXPECT_EQ(std::count(after.begin(), after.end(), "MGF114"), 0);
}

TEST_F(CodeActions, PastTheTrailingBlankCapOneFixCleansEveryLineItCounts) {
  std::string text;
  for (int i = 0; i < 1005; ++i) text += "# c \n";
  open(text);
  const Json a = actions(1000, 3, 4);  // the 1,001st line: the summary
  const Json* fix = titled(a, "Remove the trailing blanks of these 5 lines");
  ASSERT_NE(fix, nullptr) << a.dump().substr(0, 2000);
  EXPECT_EQ((*fix)["edit"]["changes"][kUri].size(), 5u);
  const std::vector<std::string> after = apply_and_reanalyse(*fix);
  EXPECT_EQ(std::count(after.begin(), after.end(), "MGF603"), 1000) << "the first 1,000 remain";
  EXPECT_EQ(text_.substr(text_.size() - 25), "# c \n# c\n# c\n# c\n# c\n# c\n");
}

TEST_F(CodeActions, PastACapOfASyntaxRuleOneFixCleansEveryLineItCounts) {
  std::string text;
  for (int i = 0; i < 1004; ++i) text += "#c\n";
  open(text);
  const Json a = actions(1000, 0, 1);  // the 1,001st line: the summary
  const Json* fix = titled(a, "Insert a blank after `#` on these 4 lines");
  ASSERT_NE(fix, nullptr) << a.dump().substr(0, 2000);
  EXPECT_EQ((*fix)["edit"]["changes"][kUri].size(), 4u);
  const std::vector<std::string> after = apply_and_reanalyse(*fix);
  EXPECT_EQ(std::count(after.begin(), after.end(), "MGF114"), 1000) << "the first 1,000 remain";
  EXPECT_EQ(text_.substr(text_.size() - 19), "#c\n# c\n# c\n# c\n# c\n");
}

// A summary standing for more lines than a list of edits should carry is fixed by one edit of
// the stretch they span (found by stress test: a million edits took the server minutes and GBs).
TEST_F(CodeActions, AFixOfManyLinesIsOneEdit) {
  std::string text;
  for (int i = 0; i < 4000; ++i) text += "#c\n";
  open(text + "sph a 1\n");
  const Json a = actions(1000, 0, 1);
  const Json* fix = titled(a, "Insert a blank after `#` on these 3000 lines");
  ASSERT_NE(fix, nullptr) << a.dump().substr(0, 2000);
  const Json& edits = (*fix)["edit"]["changes"][kUri];
  ASSERT_EQ(edits.size(), 1u);
  EXPECT_EQ(edits[0]["range"]["start"], Json::parse(R"({"line":1000,"character":1})"));
  EXPECT_EQ(edits[0]["range"]["end"], Json::parse(R"({"line":3999,"character":1})"));
  const std::vector<std::string> after = apply_and_reanalyse(*fix);
  EXPECT_EQ(std::count(after.begin(), after.end(), "MGF114"), 1000) << "the first 1,000 remain";
  std::string expected;
  for (int i = 0; i < 1000; ++i) expected += "#c\n";
  for (int i = 0; i < 3000; ++i) expected += "# c\n";
  EXPECT_EQ(text_, expected + "sph a 1\n");
}

TEST_F(CodeActions, SuppressingForALineKeepsItsIndentation) {
  open("v a =\n\tp 0 0 0\no box\n\tf a b q\no\n");
  const Json a = actions(3, 7, 7);
  const Json* line = titled(a, "Disable undefined-vertex (MGF201) for this line");
  ASSERT_NE(line, nullptr) << a.dump();
  EXPECT_FALSE(line->contains("isPreferred"));
  EXPECT_EQ((*line)["edit"]["changes"][kUri][0]["newText"],
            "\t# mgflint: disable-next-line undefined-vertex\n");
  const std::vector<std::string> after = apply_and_reanalyse(*line);
  EXPECT_EQ(after, std::vector<std::string>{}) << text_;
}

TEST_F(CodeActions, ASecondRuleExtendsTheCommentAbove) {
  open("# mgflint: disable-next-line undefined-vertex\nf a b q \n");
  const Json a = actions(1, 0, 9);
  const Json* line = titled(a, "Disable trailing-whitespace (MGF603) for this line");
  ASSERT_NE(line, nullptr) << a.dump();
  EXPECT_EQ((*line)["edit"]["changes"][kUri][0]["newText"], ",trailing-whitespace");
  EXPECT_EQ(apply_and_reanalyse(*line), std::vector<std::string>{}) << text_;
  EXPECT_EQ(text_, "# mgflint: disable-next-line undefined-vertex,trailing-whitespace\nf a b q \n");
}

TEST_F(CodeActions, SuppressingForTheFile) {
  open("f a b q\nf q r s\n");
  const Json* file = nullptr;
  const Json a = actions(0, 2, 2);
  file = titled(a, "Disable undefined-vertex (MGF201) for this file");
  ASSERT_NE(file, nullptr) << a.dump();
  EXPECT_EQ(apply_and_reanalyse(*file), std::vector<std::string>{}) << text_;
  EXPECT_TRUE(text_.starts_with("# mgflint: disable-file undefined-vertex\n"));
}

TEST_F(CodeActions, FixAllAppliesEveryFix) {
  open("#one\nv a = \n\tp 0 0 0\t\nv b =\n\tp 1 0 0\nsph b 1\n#two\n");
  const Json a = actions(0, 0, 0, Json::array({"source.fixAll"}));
  ASSERT_EQ(a.size(), 1u) << a.dump();
  EXPECT_EQ(a[0]["kind"], "source.fixAll.mgf");
  EXPECT_EQ(a[0]["edit"]["changes"][kUri].size(), 4u);
  const std::vector<std::string> after = apply_and_reanalyse(a[0]);
  EXPECT_EQ(text_, "# one\nv a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nsph b 1\n# two\n");
  EXPECT_EQ(after, std::vector<std::string>{"MGF205"}) << "the unused vertex has no automatic fix";
  // Nothing left to fix: no fix-all action; quick fixes only when asked for them.
  EXPECT_TRUE(actions(0, 0, 0, Json::array({"source.fixAll"})).empty());
}

TEST_F(CodeActions, FixesOfLineEndsAreWholeLineEnds) {
  // The engine deletes the CR of a continuation's CR LF, and replaces lone CRs by LF: positions
  // inside or just past a line end, which clients address as whole line ends. Applied as a client
  // applies them, the fixes must give what mgflint --fix writes.
  open("c x =\r\ncspec 380 780 1 2 \\\r\n  3 4\r\n");
  Json a = actions(0, 0, 0, Json::array({"source.fixAll"}));
  ASSERT_EQ(a.size(), 1u) << a.dump();
  EXPECT_EQ(a[0]["edit"]["changes"][kUri][0]["range"], range(1, 19, 2, 0));
  EXPECT_EQ(a[0]["edit"]["changes"][kUri][0]["newText"], "\n");
  (void)apply_and_reanalyse(a[0]);
  EXPECT_EQ(text_, "c x =\r\ncspec 380 780 1 2 \\\n  3 4\r\n");
}

TEST_F(CodeActions, LoneCrFixesReplaceEachLineEnd) {
  open("v a =\rp 0 0 0\rsph a 1\r");
  const Json published = c_.last_diagnostics(kUri);
  ASSERT_EQ(published["diagnostics"].size(), 1u) << published.dump();
  EXPECT_EQ(published["diagnostics"][0]["range"], range(0, 5, 1, 0)) << "the whole CR";
  const Json a = actions(0, 0, 0, Json::array({"source.fixAll"}));
  ASSERT_EQ(a.size(), 1u) << a.dump();
  const std::vector<std::string> after = apply_and_reanalyse(a[0]);
  EXPECT_EQ(text_, "v a =\np 0 0 0\nsph a 1\n");
  EXPECT_TRUE(after.empty());
}

TEST_F(CodeActions, FixAllMakesAnEditTwoFixesShareOnce) {
  // A lone CR then a CR LF: MGF501 and the line-end style both make the CR an LF; the style's
  // other edits are not lost to that overlap.
  const std::string dir = "/tmp/mgfls_code_action_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/.mgflint.json") << R"({"line-ends": "lf"})";
  const std::string uri = "file://" + dir + "/scene.mgf";
  c_.initialize(Json::parse(kLiterals));
  text_ = "v a =\r\r\n\tp 0 0 0\r\nsph a 1\r\n";
  c_.open(uri, text_);
  c_.flush();
  const Json r =
      c_.request("textDocument/codeAction",
                 {{"textDocument", {{"uri", uri}}},
                  {"range", range(0, 0, 0, 0)},
                  {"context", {{"diagnostics", Json::array()}, {"only", {"source.fixAll"}}}}});
  ASSERT_EQ(r["result"].size(), 1u) << r.dump();
  EXPECT_EQ(apply(text_, r["result"][0]["edit"]["changes"][uri]), "v a =\n\n\tp 0 0 0\nsph a 1\n");
  std::filesystem::remove_all(dir);
}

TEST_F(CodeActions, OnlyTheKindsAskedFor) {
  open("#one\n\n");
  for (const Json& a : actions(0, 0, 0, Json::array({"quickfix"})))
    EXPECT_EQ(a["kind"], "quickfix");
  EXPECT_TRUE(actions(0, 0, 0, Json::array({"refactor"})).empty());
  // Away from any finding: no quick fixes, but fix-all for the document.
  const Json elsewhere = actions(1, 0, 0);
  ASSERT_EQ(elsewhere.size(), 1u) << elsewhere.dump();
  EXPECT_EQ(elsewhere[0]["kind"], "source.fixAll.mgf");
}

TEST_F(CodeActions, DidYouMeanAKeyword) {
  open("v a =\n\tp 0 0 0\nSph a 1\n");
  const Json a = actions(2, 1, 1);
  const Json* change = titled(a, "Change to `sph`");
  ASSERT_NE(change, nullptr) << a.dump();
  EXPECT_EQ((*change)["isPreferred"], true);
  EXPECT_EQ(apply_and_reanalyse(*change), std::vector<std::string>{}) << text_;
}

TEST_F(CodeActions, DidYouMeanAVisibleName) {
  open(
      "v corner =\n\tp 0 0 0\nv center =\n\tp 1 0 0\nv c2 =\n\tp 0 1 0\n"
      "f cornr center c2\nv cornet =\n\tp 0 0 1\nf corne center c2\n");
  // Only `corner` is visible at line 7 (`cornet` comes later); at line 10 both are, and the one
  // nearest above comes first.
  const Json first = actions(6, 3, 3);
  EXPECT_NE(titled(first, "Change to `corner`"), nullptr) << first.dump();
  EXPECT_EQ(titled(first, "Change to `cornet`"), nullptr);
  EXPECT_EQ((*titled(first, "Change to `corner`"))["isPreferred"], true);
  const Json second = actions(9, 3, 3);
  std::vector<std::string> changes;
  for (const Json& x : second)
    if (x["title"].get<std::string>().starts_with("Change to")) changes.push_back(x["title"]);
  EXPECT_EQ(changes, (std::vector<std::string>{"Change to `cornet`", "Change to `corner`"}));
  EXPECT_FALSE(titled(second, "Change to `cornet`")->contains("isPreferred"));
  // Applying the fix on line 7 resolves that use.
  const std::vector<std::string> after = apply_and_reanalyse(*titled(first, "Change to `corner`"));
  EXPECT_EQ(std::count(after.begin(), after.end(), "MGF201"), 1) << text_;
}

TEST_F(CodeActions, DidYouMeanANameCutShort) {
  // `OakWo` is two edits from `OakWood`, more than a third of its length, but it begins it.
  open("m OakWood =\n\trd .4\nm Oa\nm OakWo\n");
  EXPECT_NE(titled(actions(3, 3, 3), "Change to `OakWood`"), nullptr);
  for (const Json& a : actions(2, 3, 3))
    EXPECT_FALSE(a["title"].get<std::string>().starts_with("Change to"))
        << "two bytes are too short to tell: " << a.dump();
}

TEST_F(CodeActions, NoSuggestionFarFromEveryName) {
  open("v corner =\n\tp 0 0 0\nsph zzz 1\n");
  for (const Json& a : actions(2, 5, 5))
    EXPECT_FALSE(a["title"].get<std::string>().starts_with("Change to")) << a.dump();
}

}  // namespace
}  // namespace mgf::lsp::test
