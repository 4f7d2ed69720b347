// The first tier of incremental analysis (server/analysis/layout_edit.hpp): an edit that moves
// words without changing them reuses the last model with its positions mapped. The mapping is
// tested on its own, then the whole server is checked against a full analysis: random edit
// sequences (layout edits mixed with edits that change words) on the bundled examples, corpus
// scenes and a document analysed in its includer's context, where after every edit the published
// diagnostics and the answers to hover, definition, references, highlight, symbols and links
// must equal those of a server that opens the edited text fresh.
#include "server/analysis/layout_edit.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "tests/server/lsp_test_client.hpp"
#include "tests/support/diagnostics_matchers.hpp"

namespace mgf::lsp::test {
namespace {

namespace fs = std::filesystem;
using analysis::LayoutMap;

// ---- the map ------------------------------------------------------------------------------------

struct BetweenCase {
  const char* name;
  const char* base;
  const char* current;
  bool layout;
};

TEST(LayoutMap, AcceptsOnlyEditsThatKeepEveryWord) {
  const BetweenCase cases[] = {
      {"identical", "v a =\np 1 2 3\n", "v a =\np 1 2 3\n", true},
      {"blank at line start", "v a =\np 1 2 3\n", "v a =\n p 1 2 3\n", true},
      {"tab between words", "v a =\np 1 2 3\n", "v a =\np 1\t 2 3\n", true},
      {"blank removed between blanks", "p 1  2 3\n", "p 1 2 3\n", true},
      {"trailing blanks", "p 1 2 3\n", "p 1 2 3   \n", true},
      {"empty line inserted", "v a =\np 1 2 3\n", "v a =\n\np 1 2 3\n", true},
      {"empty lines removed", "v a =\n\n\np 1 2 3\n", "v a =\np 1 2 3\n", true},
      {"last line without end", "p 1 2 3", "  p 1 2 3", true},
      {"empty text", "", "  \n", true},
      {"word changed", "p 1 2 3\n", "p 1 2 4\n", false},
      {"word split", "p 12 3\n", "p 1 2 3\n", false},
      {"words joined", "p 1 2 3\n", "p 12 3\n", false},
      {"word moved to another line", "v a =\np 1 2 3\n", "v a = p\n 1 2 3\n", false},
      {"line split", "p 1 2 3\n", "p 1\n2 3\n", false},
      {"comment typed", "# a\n", "# ab c\n", true},
      {"comment emptied", "# a b\n", "#\n", true},
      {"comment words appended", "# layout edits\nc red =\n", "# layout edits and more\nc red =\n",
       true},
      {"comment made an entity", "# p 1 2 3\n", "p 1 2 3\n", false},
      {"entity commented out", "p 1 2 3\n", "# p 1 2 3\n", false},
      {"not a comment (#word)", "# a\n", "#a\n", false},
      {"continuation in the edit", "p 1 2 \\\n3\n", "p  1 2 \\\n3\n", false},
      {"continuation into the edit", "p 1 \\\n2 3\n", "p 1 \\\n 2 3\n", false},
      {"CR in the edit", "p 1 2 3\r\n", "p 1  2 3\r\n", false},
  };
  for (const BetweenCase& c : cases)
    EXPECT_EQ(LayoutMap::between(c.base, c.current).has_value(), c.layout) << c.name;
}

TEST(LayoutMap, MapsWordsLinesAndLineEnds) {
  //                      0123456789
  const std::string base = "v a =\np 1 2 3\nf a b c\n";
  const std::string current = "v a =\n\n  p 1  2 3\nf a b c\n";
  const std::optional<LayoutMap> map = LayoutMap::between(base, current);
  ASSERT_TRUE(map);
  EXPECT_EQ(map->line_delta(), 1);
  EXPECT_EQ(map->first_line(), 1u);
  // Before the touched lines: unchanged.
  EXPECT_EQ(map->to_current(Position{0, 2, 2}), (Position{0, 2, 2}));
  // The `2` of line 1 (column 4) is at column 7 of line 2 now.
  EXPECT_EQ(map->to_current(Position{1, 4, 10}), (Position{2, 7, 14}));
  // Word ends stay word ends; the line end stays the line end.
  EXPECT_EQ(map->to_current(Position{1, 5, 11}), (Position{2, 8, 15}));
  EXPECT_EQ(map->to_current(Position{1, 7, 13}), (Position{2, 10, 17}));
  // After: shifted by the lines and bytes added.
  EXPECT_EQ(map->to_current(Position{3, 2, 16}), (Position{4, 2, 20}));
  // And back.
  EXPECT_EQ(map->to_base_offset(14), 10u);
  EXPECT_EQ(map->to_base_offset(20), 16u);
}

// ---- against a full analysis --------------------------------------------------------------------

struct Edit {
  std::size_t offset, length;
  std::string text;
};

// Lines as LSP counts them: ended by LF, CR LF or a lone CR.
struct TextLine {
  std::size_t start, end;  // content [start, end), before the line end
};

std::vector<TextLine> text_lines(const std::string& text) {
  std::vector<TextLine> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n' && text[i] != '\r') continue;
    out.push_back({start, i});
    if (text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
    start = i + 1;
  }
  out.push_back({start, text.size()});
  return out;
}

std::pair<std::uint32_t, std::uint32_t> line_column(const std::string& text, std::size_t offset) {
  const std::vector<TextLine> lines = text_lines(text);
  std::size_t k = 0;
  while (k + 1 < lines.size() && lines[k + 1].start <= offset) ++k;
  return {static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(offset - lines[k].start)};
}

// A random edit: mostly layout (blanks, empty lines, re-indentation), sometimes a word change.
Edit random_edit(const std::string& text, std::mt19937& rng) {
  const std::vector<TextLine> lines = text_lines(text);
  const auto [line, end] = lines[rng() % lines.size()];
  const bool last = end == text.size();
  switch (rng() % 8) {
    case 0:
    case 1:
      return {line, 0, rng() % 2 ? " " : "\t"};
    case 2:
      return {end, 0, "  "};  // trailing blanks
    case 3:
      return {end, 0, "\n"};  // an empty line after this one
    case 4: {  // remove a blank somewhere on the line (joins words when it was the only one)
      for (std::size_t i = line; i < end; ++i)
        if (text[i] == ' ' || text[i] == '\t') return {i, 1, ""};
      return {line, 0, " "};
    }
    case 5: {  // a blank doubled inside the line
      for (std::size_t i = end; i-- > line;)
        if (text[i] == ' ') return {i, 0, " "};
      return {end, 0, " "};
    }
    case 6:
      if (line == end && !last && text[end] == '\n') return {line, 1, ""};  // an empty line removed
      return {line, 0, "  "};
    default:
      if (text.compare(line, 2, "# ") == 0) return {end, 0, " note"};   // typing in a comment
      return {line + (end > line ? rng() % (end - line) : 0), 0, "x"};  // a word changes
  }
}

// Sends one ranged change [from, to) -> `text` of `uri` as version `version`.
void change(TestClient& c, const std::string& uri, int version,
            std::pair<std::uint32_t, std::uint32_t> from,
            std::pair<std::uint32_t, std::uint32_t> to, const std::string& text) {
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", uri}, {"version", version}}},
            {"contentChanges",
             Json::array({{{"range",
                            {{"start", {{"line", from.first}, {"character", from.second}}},
                             {"end", {{"line", to.first}, {"character", to.second}}}}},
                           {"text", text}}})}});
}

// The server's scheduling status (mgf/serverStatus "diagnostics").
Json scheduling(TestClient& c) {
  return c.request("mgf/serverStatus", Json::object())["result"]["diagnostics"];
}

// Word starts spread over the text (where requests are made), each with the blank before it
// when that blank is on no word (blanks an edit inserted map to the edge of a word: found by
// review).
std::vector<std::pair<std::uint32_t, std::uint32_t>> probe_positions(const std::string& text,
                                                                     std::size_t count) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> all;
  std::uint32_t line = 0, column = 0;
  const auto inline_blank = [&](std::size_t i) { return text[i] == ' ' || text[i] == '\t'; };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool blank = c == ' ' || c == '\t' || c == '\n' || c == '\r';
    if (!blank && i >= 2 && inline_blank(i - 1) && inline_blank(i - 2))
      all.emplace_back(line, column - 1);
    if (!blank && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n'))
      all.emplace_back(line, column);
    if (c == '\n') {
      ++line;
      column = 0;
    } else {
      ++column;
    }
  }
  std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
  const std::size_t step = std::max<std::size_t>(1, all.size() / count);
  for (std::size_t i = 0; i < all.size(); i += step) out.push_back(all[i]);
  return out;
}

const char* kCapabilities = R"({"general":{"positionEncodings":["utf-8"]},
    "textDocument":{"publishDiagnostics":{"relatedInformation":true},
                    "documentSymbol":{"hierarchicalDocumentSymbolSupport":true},
                    "hover":{"contentFormat":["markdown"]}}})";

// Everything a client would see of `uri` in `c`: its diagnostics and the feature answers.
Json observe(TestClient& c, const std::string& uri, const std::string& text) {
  Json seen;
  seen["diagnostics"] = c.last_diagnostics(uri)["diagnostics"];
  const Json doc = {{"uri", uri}};
  seen["symbols"] = c.request("textDocument/documentSymbol", {{"textDocument", doc}})["result"];
  seen["links"] = c.request("textDocument/documentLink", {{"textDocument", doc}})["result"];
  Json answers = Json::array();
  for (const auto& [line, column] : probe_positions(text, 12)) {
    const Json at = {{"textDocument", doc}, {"position", {{"line", line}, {"character", column}}}};
    Json refs = at;
    refs["context"] = {{"includeDeclaration", true}};
    answers.push_back({c.request("textDocument/hover", at)["result"],
                       c.request("textDocument/definition", at)["result"],
                       c.request("textDocument/references", refs)["result"],
                       c.request("textDocument/documentHighlight", at)["result"]});
  }
  seen["answers"] = std::move(answers);
  return seen;
}

// Applies `edits` random edits to `path` opened in one server, and compares after each what a
// client sees with a fresh server that opens the edited text. Returns the layout reuses made.
std::size_t check_against_fresh(const std::string& path, int edits, unsigned seed,
                                const std::string& root_uri = "") {
  const std::string uri = "file://" + fs::absolute(path).lexically_normal().string();
  std::string text = mgf::test::read_file(path);
  TestClient c;
  c.initialize(Json::parse(kCapabilities), nullptr, root_uri);
  c.open(uri, text);
  c.flush();
  std::mt19937 rng(seed);
  int version = 1;
  for (int i = 0; i < edits; ++i) {
    // Sometimes two edits arrive before the analysis (typing faster than the debounce).
    const int burst = rng() % 4 == 0 ? 2 : 1;
    Edit e;
    for (int k = 0; k < burst; ++k) {
      e = random_edit(text, rng);
      const auto [l0, c0] = line_column(text, e.offset);
      const auto [l1, c1] = line_column(text, e.offset + e.length);
      change(c, uri, ++version, {l0, c0}, {l1, c1}, e.text);
      text.replace(e.offset, e.length, e.text);
    }
    const auto [l0, c0] = line_column(text, e.offset);
    c.flush();
    TestClient fresh;
    fresh.initialize(Json::parse(kCapabilities), nullptr, root_uri);
    fresh.open(uri, text, version);
    fresh.flush();
    const Json got = observe(c, uri, text), want = observe(fresh, uri, text);
    if (got != want) {
      ADD_FAILURE() << path << ", edit " << i << " (\"" << e.text << "\" at " << l0 << ":" << c0
                    << ", replacing " << e.length << " bytes)\n"
                    << "what differs from a fresh analysis (JSON patch): "
                    << Json::diff(want, got).dump().substr(0, 3000);
      break;
    }
  }
  return scheduling(c)["layoutReuses"].get<std::size_t>();
}

TEST(LayoutReuse, ABlankAtALineStartReusesTheModel) {
  const std::string path = std::string(MGF_SOURCE_DIR) + "/tests/examples/typos.mgf";
  const std::string uri = "file://" + path;
  TestClient c;
  c.initialize(Json::parse(kCapabilities));
  c.open(uri, mgf::test::read_file(path));
  c.flush();
  change(c, uri, 2, {3, 0}, {3, 0}, "  ");
  c.flush();
  const Json status = scheduling(c);
  EXPECT_EQ(status["layoutReuses"], 1);
  EXPECT_EQ(status["documents"][uri]["lastAnalysis"], "layout");
  // A word typed on a line the word-edit tier does not take (an unknown keyword) is analysed in
  // full.
  change(c, uri, 3, {3, 2}, {3, 2}, "x");
  c.flush();
  const Json after = scheduling(c);
  EXPECT_EQ(after["layoutReuses"], 1);
  EXPECT_EQ(after["documents"][uri]["lastAnalysis"], "full");
}

// Blanks inserted before a word map to that word's start in the model's text; a request on them
// is on no word, as in a fresh analysis (found by review: hover, definition and rename answered
// for the next vertex, or for the block of an indented `xf`).
TEST(LayoutReuse, ARequestOnInsertedBlanksIsOnNoWord) {
  const std::string uri = "file:///nonexistent/blanks.mgf";
  TestClient c;
  c.initialize(Json::parse(kCapabilities));
  c.open(uri, "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nxf -t 1 0 0\nf a b c\nxf\n");
  c.flush();
  change(c, uri, 2, {7, 4}, {7, 4}, "   ");
  change(c, uri, 3, {8, 0}, {8, 0}, "  ");
  c.flush();
  EXPECT_EQ(scheduling(c)["documents"][uri]["lastAnalysis"], "layout");
  const auto at = [&](std::uint32_t line, std::uint32_t character) {
    return Json{{"textDocument", {{"uri", uri}}},
                {"position", {{"line", line}, {"character", character}}}};
  };
  for (const auto& [line, character] :
       std::vector<std::pair<std::uint32_t, std::uint32_t>>{{7, 4}, {7, 5}, {7, 6}, {8, 1}}) {
    EXPECT_TRUE(c.request("textDocument/hover", at(line, character))["result"].is_null())
        << line << ":" << character;
    EXPECT_TRUE(c.request("textDocument/definition", at(line, character))["result"].is_null())
        << line << ":" << character;
    EXPECT_TRUE(c.request("textDocument/prepareRename", at(line, character)).contains("error") ||
                c.request("textDocument/prepareRename", at(line, character))["result"].is_null())
        << line << ":" << character;
  }
  // The words themselves, at their start and just after their end, still answer.
  EXPECT_FALSE(c.request("textDocument/hover", at(7, 7))["result"].is_null());
  EXPECT_FALSE(c.request("textDocument/definition", at(7, 3))["result"].is_null());
  EXPECT_FALSE(c.request("textDocument/definition", at(8, 2))["result"].is_null());
}

// The word-edit tier (word_edit.hpp) through the server: an edited coordinate is answered without
// a full analysis, with the diagnostics a fresh server publishes; the full analysis that follows
// once the document is idle (here: the next flush), or that a request needs first, agrees.
TEST(WordReuse, TheServerAnswersAWordEditAndAFullAnalysisAgreesLater) {
  const std::string uri = "file:///nonexistent/words.mgf";
  const std::string text =
      "m grey =\n\tc\n\trd .5\nv a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 1 1 0\n"
      "v d =\n\tp 0 1 0\nf a b c d\nf a b c\nsph d 1\n";
  Json capabilities = Json::parse(kCapabilities);
  capabilities["textDocument"]["codeAction"] = Json::parse(
      R"({"codeActionLiteralSupport":{"codeActionKind":{"valueSet":["quickfix","source"]}}})");
  TestClient c;
  c.initialize(capabilities);
  c.open(uri, text);
  c.flush();
  // `p 0 1 0` -> `p 0 1 07`: face `a b c d` is no longer planar.
  change(c, uri, 2, {10, 8}, {10, 8}, "7");
  c.flush();
  Json status = scheduling(c);
  EXPECT_EQ(status["documents"][uri]["lastAnalysis"], "words");
  EXPECT_EQ(status["wordReuses"], 1);
  EXPECT_TRUE(status["documents"][uri]["pending"].get<bool>()) << "the model is brought up to date";
  std::string edited = text;
  edited.insert(edited.find("\tp 0 1 0\n") + 8, "7");
  TestClient fresh;
  fresh.initialize(Json::parse(kCapabilities));
  fresh.open(uri, edited, 2);
  fresh.flush();
  const Json published = c.last_diagnostics(uri);
  EXPECT_EQ(published["diagnostics"], fresh.last_diagnostics(uri)["diagnostics"]);
  EXPECT_TRUE(published["diagnostics"].dump().find("MGF316") != std::string::npos);
  const std::size_t publications = scheduling(c)["publications"].get<std::size_t>();
  c.flush();
  status = scheduling(c);
  EXPECT_EQ(status["documents"][uri]["lastAnalysis"], "full");
  EXPECT_EQ(status["wordReusesConfirmed"], 1);
  EXPECT_EQ(status["publications"], publications) << "the same findings are not published again";
  // Another edit, then requests. Code actions where no undefined name is need only the findings:
  // the model stays behind. Hover needs the model: it gets the full analysis's.
  change(c, uri, 3, {10, 9}, {10, 9}, "7");
  c.flush();
  EXPECT_EQ(scheduling(c)["documents"][uri]["lastAnalysis"], "words");
  const Json actions = c.request(
      "textDocument/codeAction",
      {{"textDocument", {{"uri", uri}}},
       {"range",
        {{"start", {{"line", 11}, {"character", 0}}}, {"end", {{"line", 11}, {"character", 1}}}}},
       {"context", {{"diagnostics", Json::array()}}}});
  EXPECT_TRUE(actions["result"].dump().find("MGF316") != std::string::npos) << actions.dump();
  EXPECT_EQ(scheduling(c)["documents"][uri]["lastAnalysis"], "words");
  const Json hover =
      c.request("textDocument/hover",
                {{"textDocument", {{"uri", uri}}}, {"position", {{"line", 11}, {"character", 8}}}});
  EXPECT_TRUE(hover["result"].dump().find("p (0, 1, 77)") != std::string::npos) << hover.dump();
  EXPECT_EQ(scheduling(c)["documents"][uri]["lastAnalysis"], "full");
}

TEST(WordReuse, ARequestRightAfterAWordEditGetsTheCurrentModel) {
  // Edits that the word-edit tier could answer (a vertex renamed and renamed back), each followed
  // at once by requests, with no idle time between: every answer is that of the current text.
  const std::string uri = "file:///nonexistent/rename_back.mgf";
  TestClient c;
  c.initialize(Json::parse(kCapabilities));
  c.open(uri, "v a =\n\tp 0 0 0\nsph a 2\n");
  c.flush();
  const auto definition = [&](std::uint32_t line, std::uint32_t character) {
    const Json r = c.request("textDocument/definition",
                             {{"textDocument", {{"uri", uri}}},
                              {"position", {{"line", line}, {"character", character}}}});
    return r["result"];
  };
  change(c, uri, 2, {0, 2}, {0, 3}, "c");  // `v c =`: the sphere's `a` is undefined
  EXPECT_TRUE(definition(2, 4).is_null());
  change(c, uri, 3, {0, 2}, {0, 3}, "a");  // `v a =` again
  const Json back = definition(2, 4);
  ASSERT_FALSE(back.is_null()) << "answered from the model of version 2";
  EXPECT_EQ(back, (Json{{"uri", uri}, {"range", range(0, 2, 0, 3)}})) << back.dump();
  // A rename after the use and then the definition were changed to the same new name reaches both.
  change(c, uri, 4, {2, 4}, {2, 5}, "b");
  (void)c.request("textDocument/hover", {{"textDocument", {{"uri", uri}}},
                                         {"position", {{"line", 2}, {"character", 4}}}});
  change(c, uri, 5, {0, 2}, {0, 3}, "b");
  const Json rename =
      c.request("textDocument/rename", {{"textDocument", {{"uri", uri}}},
                                        {"position", {{"line", 0}, {"character", 2}}},
                                        {"newName", "q"}});
  EXPECT_EQ(rename["result"]["changes"][uri].size(), 2u) << rename.dump();
}

TEST(LayoutReuse, TypingInACommentReusesTheModel) {
  const std::string uri = "file:///nonexistent/comment.mgf";
  TestClient c;
  c.initialize(Json::parse(kCapabilities));
  c.open(uri, "# layout edits\nc red =\n\tcxy 0.6 0.3\n");
  c.flush();
  change(c, uri, 2, {0, 14}, {0, 14}, " and more");
  c.flush();
  const Json status = scheduling(c);
  EXPECT_EQ(status["documents"][uri]["lastAnalysis"], "layout");
}

TEST(LayoutReuse, AFileReadFromDiskThatChangedMeansAFullAnalysis) {
  // No watched-file events here (as from a client that does not send them): the reuse itself
  // notices that the included file changed.
  const fs::path dir = fs::temp_directory_path() / ("mgfls_layout_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "lib.mgf") << "v a =\n\tp 0 0 0\n";
  const std::string uri = analysis::path_to_uri((dir / "scene.mgf").string());
  TestClient c;
  c.initialize(Json::parse(kCapabilities));
  c.open(uri, "i lib.mgf\nsph a 1\nsph b 1\n");
  c.flush();
  const auto edit = [&](int version) {
    change(c, uri, version, {1, 0}, {1, 0}, " ");
    c.flush();
    return scheduling(c)["documents"][uri]["lastAnalysis"];
  };
  const auto undefined_b = [&] {
    const Json published = c.last_diagnostics(uri);  // named: the loop refers into it
    for (const Json& d : published["diagnostics"])
      if (d["code"] == "MGF201" && d["range"]["start"]["line"] == 2) return true;
    return false;
  };
  EXPECT_TRUE(undefined_b());
  EXPECT_EQ(edit(2), "layout");
  std::ofstream(dir / "lib.mgf") << "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\n";
  EXPECT_EQ(edit(3), "full");
  EXPECT_FALSE(undefined_b()) << "the new definition in the included file counts";
  fs::remove_all(dir);
}

TEST(LayoutReuse, ATiltFileThatAppearsMeansAFullAnalysis) {
  // The photometry names a tilt file that is missing (MGF309); once it exists, a layout edit
  // notices, as it notices an included file that changed.
  const fs::path dir = fs::temp_directory_path() / ("mgfls_tilt_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "lamp.ies") << "TILT=lamp.tlt\n1 1000 1 3 1 1 2 .3 .3 0\n1 1 60\n0 45 90\n0\n"
                                     "100 50 0\n";
  const std::string uri = analysis::path_to_uri((dir / "scene.mgf").string());
  TestClient c;
  c.initialize(Json::parse(kCapabilities));
  c.open(uri, "ies lamp.ies\n# a\n");
  c.flush();
  const auto codes = [&] {
    std::vector<std::string> out;
    const Json published = c.last_diagnostics(uri);
    for (const Json& d : published["diagnostics"]) out.push_back(d["code"]);
    return out;
  };
  EXPECT_EQ(codes(), std::vector<std::string>{"MGF309"});
  change(c, uri, 2, {1, 0}, {1, 0}, " ");
  c.flush();
  EXPECT_EQ(scheduling(c)["documents"][uri]["lastAnalysis"], "layout");
  std::ofstream(dir / "lamp.tlt") << "1\n2\n0 90\n1 1\n";
  change(c, uri, 3, {1, 0}, {1, 0}, " ");
  c.flush();
  EXPECT_EQ(scheduling(c)["documents"][uri]["lastAnalysis"], "full");
  EXPECT_TRUE(codes().empty());
  fs::remove_all(dir);
}

TEST(LayoutReuse, EqualsAFullAnalysisOnTheExamples) {
  std::size_t reuses = 0;
  unsigned seed = 1;
  for (const auto& entry : fs::directory_iterator(std::string(MGF_SOURCE_DIR) + "/tests/examples"))
    if (entry.path().extension() == ".mgf")
      reuses += check_against_fresh(entry.path().string(), 24, seed++);
  EXPECT_GT(reuses, 40u);  // most edits are layout edits: the reuse path was really exercised
}

TEST(LayoutReuse, EqualsAFullAnalysisOnCorpusScenes) {
  const fs::path corpus = fs::path(MGF_CORPUS_DIR);
  if (!fs::exists(corpus)) GTEST_SKIP() << "no corpus at " << corpus;
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(corpus))
    if (entry.path().extension() == ".mgf" && entry.file_size() < 40000)
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 20u);
  std::size_t reuses = 0;
  // Every seventh scene (a spread over the corpus, in a bounded time).
  for (std::size_t i = 0; i < files.size(); i += 7)
    reuses += check_against_fresh(files[i], 12, static_cast<unsigned>(100 + i));
  EXPECT_GT(reuses, 20u);
}

TEST(LayoutReuse, EqualsAFullAnalysisAroundTheCapOfTrailingBlanks) {
  // 1,000 lines ending in a blank among as many plain ones. Blanks typed at the end of plain
  // lines take the file past the linter's cap of 1,000 listed findings (one summary at the first
  // line left out counts the rest), further past it, and before the summary (which moves it);
  // deleting them brings it back. After each edit the server shows what a fresh one shows.
  const fs::path dir = fs::temp_directory_path() / ("mgfls_trailing_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "blanks.mgf").string();
  const std::string uri = "file://" + path;
  std::string text = "v a =\n\tp 0 0 0\nsph a 1\n";
  for (int i = 0; i < 1000; ++i) text += fmt::format("# line {} \n# plain {}\n", i, i);
  TestClient c;
  c.initialize(Json::parse(kCapabilities));
  c.open(uri, text);
  c.flush();
  const std::size_t reuses_before = scheduling(c)["layoutReuses"].get<std::size_t>();
  int version = 1;
  // (line, add): blanks appended to a plain line (lines 4, 6, ...), or deleted again.
  const std::pair<std::uint32_t, bool> edits[] = {{1004, true},  {1802, true}, {6, true},
                                                  {1004, false}, {6, false},   {1802, false}};
  for (const auto& [line, add] : edits) {
    const std::size_t begin = [&] {
      std::size_t at = 0;
      for (std::uint32_t l = 0; l < line; ++l) at = text.find('\n', at) + 1;
      return at;
    }();
    const std::size_t end = text.find('\n', begin);
    const auto column = static_cast<std::uint32_t>(end - begin);
    if (add) {
      change(c, uri, ++version, {line, column}, {line, column}, "  ");
      text.insert(end, "  ");
    } else {
      change(c, uri, ++version, {line, column - 2}, {line, column}, "");
      text.erase(end - 2, 2);
    }
    c.flush();
    TestClient fresh;
    fresh.initialize(Json::parse(kCapabilities));
    fresh.open(uri, text, version);
    fresh.flush();
    const Json got = observe(c, uri, text), want = observe(fresh, uri, text);
    ASSERT_TRUE(got == want) << "line " << line << (add ? " +" : " -") << ": "
                             << Json::diff(want, got).dump().substr(0, 2000);
  }
  const Json last = c.last_diagnostics(uri)["diagnostics"];
  EXPECT_EQ(last.size(), 1000u);
  EXPECT_EQ(scheduling(c)["layoutReuses"].get<std::size_t>() - reuses_before, std::size(edits))
      << "every edit was taken by the first tier";
  fs::remove_all(dir);
}

TEST(LayoutReuse, EqualsAFullAnalysisPastTheCapOfASyntaxRule) {
  // 1,200 lines with a misspelt keyword: the model lists 1,000 MGF101 findings and puts one
  // summary at line 1,001. Blanks typed before and between the words of a listed line, of the
  // summary's line and of a line past it move findings, never change which are listed: the
  // first tier takes every edit, and the server shows what a fresh one shows.
  const std::string uri = "file:///nonexistent/keywords.mgf";
  std::string text;
  for (int i = 0; i < 1200; ++i) text += fmt::format("vv a{}\n", i);
  TestClient c;
  c.initialize(Json::parse(kCapabilities));
  c.open(uri, text);
  c.flush();
  const std::size_t reuses_before = scheduling(c)["layoutReuses"].get<std::size_t>();
  int version = 1;
  // (line, column) where two blanks are typed.
  const std::pair<std::uint32_t, std::uint32_t> edits[] = {
      {1000, 0}, {1000, 4}, {4, 0}, {1100, 2}, {999, 2}};
  for (const auto& [line, column] : edits) {
    std::size_t at = 0;
    for (std::uint32_t l = 0; l < line; ++l) at = text.find('\n', at) + 1;
    change(c, uri, ++version, {line, column}, {line, column}, "  ");
    text.insert(at + column, "  ");
    c.flush();
    TestClient fresh;
    fresh.initialize(Json::parse(kCapabilities));
    fresh.open(uri, text, version);
    fresh.flush();
    const Json got = observe(c, uri, text), want = observe(fresh, uri, text);
    ASSERT_TRUE(got == want) << "line " << line << ":" << column << ": "
                             << Json::diff(want, got).dump().substr(0, 2000);
  }
  const Json last = c.last_diagnostics(uri)["diagnostics"];
  ASSERT_EQ(last.size(), 1001u);
  EXPECT_EQ(last[1000]["range"]["start"], Json::parse(R"({"line":1000,"character":2})"));
  EXPECT_EQ(scheduling(c)["layoutReuses"].get<std::size_t>() - reuses_before, std::size(edits))
      << "every edit was taken by the first tier";
}

TEST(LayoutReuse, EqualsAFullAnalysisInAnIncludersContext) {
  const std::string dir = std::string(MGF_SOURCE_DIR) + "/tests/e2e/fixtures";
  const std::size_t reuses = check_against_fresh(dir + "/nav_lib.mgf", 30, 7, "file://" + dir) +
                             check_against_fresh(dir + "/nav_scene.mgf", 30, 8, "file://" + dir);
  EXPECT_GT(reuses, 10u);
}

}  // namespace
}  // namespace mgf::lsp::test
