// Transcript tests of the model-backed features: definition, declaration, references, document
// highlight, document symbols and document links, on a scene on disk with an include, in UTF-16
// and UTF-8.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "server/analysis/analysis.hpp"
#include "server/features/diagnostics.hpp"
#include "tests/server/lsp_test_client.hpp"

namespace mgf::lsp::test {
namespace {

namespace fs = std::filesystem;

// lïb/verts.mgf defines the vertices main.mgf uses. Names are ASCII (MGF104), so the non-ASCII
// text that tells UTF-8 from UTF-16 columns is the include path: `ï` is two bytes, one unit.
const std::string kLib =
    "v a =\n"       // 0
    "\tp 0 0 0\n"   // 1
    "\tn 0 0 1\n"   // 2
    "v b =\n"       // 3
    "\tp 1 0 0\n"   // 4
    "v c =\n"       // 5
    "\tp 0 1 0\n";  // 6

const std::string kMain =
    "c red =\n"                 // 0
    "\tcxy 0.6 0.3\n"           // 1
    "m paint =\n"               // 2
    "\tc red\n"                 // 3
    "\trd 0.5\n"                // 4
    "i lïb/verts.mgf\n"         // 5
    "o box\n"                   // 6
    "\tm paint\n"               // 7
    "\tf a c b\n"               // 8
    "\txf -t 1 0 0\n"           // 9
    "\t\tsph a 0.5\n"           // 10
    "\txf\n"                    // 11
    "o\n"                       // 12
    "c red =\n"                 // 13
    "\tcmix 0.5 red 0.5 red\n"  // 14
    "m shiny = paint\n";        // 15

class Navigation : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mgfls_navigation_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "lïb");
    std::ofstream(dir_ / "lïb" / "verts.mgf", std::ios::binary) << kLib;
    std::ofstream(dir_ / "main.mgf", std::ios::binary) << kMain;
    main_uri_ = analysis::path_to_uri((dir_ / "main.mgf").string());
    lib_uri_ = analysis::path_to_uri((dir_ / "lïb" / "verts.mgf").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A client with `capabilities`, the scene open and analysed.
  void start(TestClient& c, Json capabilities = Json::object()) {
    c.initialize(std::move(capabilities));
    c.open(main_uri_, kMain);
    c.flush();
  }

  Json at(std::uint32_t line, std::uint32_t character) const {
    return {{"textDocument", {{"uri", main_uri_}}},
            {"position", {{"line", line}, {"character", character}}}};
  }

  static Json location(const std::string& uri, Json r) {
    return {{"uri", uri}, {"range", std::move(r)}};
  }

  fs::path dir_;
  std::string main_uri_, lib_uri_;
};

TEST_F(Navigation, CapabilitiesAreAdvertised) {
  TestClient c;
  const Json caps = c.initialize()["capabilities"];
  for (const char* p : {"definitionProvider", "declarationProvider", "referencesProvider",
                        "documentHighlightProvider", "documentSymbolProvider"})
    EXPECT_EQ(caps[p], true) << p;
  EXPECT_EQ(caps["documentLinkProvider"], Json::parse(R"({"resolveProvider":false})"));
}

TEST_F(Navigation, DefinitionOfNamesAcrossIncludes) {
  TestClient c;
  start(c);
  // A vertex of a face, in the included file; the cursor just after the word counts too.
  EXPECT_EQ(c.request("textDocument/definition", at(8, 3))["result"],
            location(lib_uri_, range(0, 2, 0, 3)));
  EXPECT_EQ(c.request("textDocument/definition", at(8, 4))["result"],
            location(lib_uri_, range(0, 2, 0, 3)));
  EXPECT_EQ(c.request("textDocument/definition", at(8, 5))["result"],
            location(lib_uri_, range(5, 2, 5, 3)));
  EXPECT_EQ(c.request("textDocument/definition", at(8, 7))["result"],
            location(lib_uri_, range(3, 2, 3, 3)));
  // A colour selection inside a material, a material selection, a template.
  EXPECT_EQ(c.request("textDocument/definition", at(3, 3))["result"],
            location(main_uri_, range(0, 2, 0, 5)));
  EXPECT_EQ(c.request("textDocument/definition", at(7, 4))["result"],
            location(main_uri_, range(2, 2, 2, 7)));
  EXPECT_EQ(c.request("textDocument/definition", at(15, 12))["result"],
            location(main_uri_, range(2, 2, 2, 7)));
  // cmix operands after the redefinition bind to the second version; declaration is the first.
  EXPECT_EQ(c.request("textDocument/definition", at(14, 11))["result"],
            location(main_uri_, range(13, 2, 13, 5)));
  EXPECT_EQ(c.request("textDocument/declaration", at(14, 19))["result"],
            location(main_uri_, range(0, 2, 0, 5)));
  // Nothing at a keyword, a number or blank space.
  EXPECT_TRUE(c.request("textDocument/definition", at(8, 1))["result"].is_null());
  EXPECT_TRUE(c.request("textDocument/definition", at(1, 6))["result"].is_null());
}

TEST_F(Navigation, DefinitionOfIncludesAndBlockEnds) {
  TestClient c;
  start(c);
  EXPECT_EQ(c.request("textDocument/definition", at(5, 4))["result"],
            location(lib_uri_, range(0, 0, 0, 0)));
  EXPECT_EQ(c.request("textDocument/definition", at(12, 0))["result"],
            location(main_uri_, range(6, 2, 6, 5)))
      << "closing o -> the object's name";
  EXPECT_EQ(c.request("textDocument/definition", at(11, 2))["result"],
            location(main_uri_, range(9, 1, 9, 3)))
      << "closing xf -> the opening xf";
}

TEST_F(Navigation, Utf8PositionsWhenNegotiated) {
  TestClient c;
  start(c, Json::parse(R"({"general":{"positionEncodings":["utf-8"]}})"));
  // In bytes `ï` is two wide: the include path ends at 16, and the cursor at byte 15 is inside it.
  const Json links =
      c.request("textDocument/documentLink", {{"textDocument", {{"uri", main_uri_}}}})["result"];
  ASSERT_EQ(links.size(), 1u);
  EXPECT_EQ(links[0]["range"], range(5, 2, 5, 16));
  EXPECT_EQ(c.request("textDocument/definition", at(5, 15))["result"],
            location(lib_uri_, range(0, 0, 0, 0)));
  EXPECT_EQ(c.request("textDocument/definition", at(8, 5))["result"],
            location(lib_uri_, range(5, 2, 5, 3)));
}

TEST_F(Navigation, ReferencesWithAndWithoutDeclarations) {
  TestClient c;
  start(c);
  Json p = at(3, 3);
  p["context"] = {{"includeDeclaration", true}};
  const Json with = c.request("textDocument/references", p)["result"];
  EXPECT_EQ(
      with,
      (Json{location(main_uri_, range(0, 2, 0, 5)), location(main_uri_, range(3, 3, 3, 6)),
            location(main_uri_, range(13, 2, 13, 5)), location(main_uri_, range(14, 10, 14, 13)),
            location(main_uri_, range(14, 18, 14, 21))}));
  p["context"]["includeDeclaration"] = false;
  EXPECT_EQ(c.request("textDocument/references", p)["result"].size(), 3u);
  // From the definition in the included file to its uses in the document.
  TestClient lib;
  lib.initialize();
  lib.open(main_uri_, kMain);
  lib.open(lib_uri_, kLib);
  lib.flush();
  const Json r = lib.request("textDocument/references",
                             {{"textDocument", {{"uri", main_uri_}}},
                              {"position", {{"line", 10}, {"character", 6}}},
                              {"context", {{"includeDeclaration", true}}}})["result"];
  EXPECT_EQ(r, (Json{location(lib_uri_, range(0, 2, 0, 3)), location(main_uri_, range(8, 3, 8, 4)),
                     location(main_uri_, range(10, 6, 10, 7))}));
}

TEST_F(Navigation, HighlightMarksDefinitionsAsWrites) {
  TestClient c;
  start(c);
  const Json h = c.request("textDocument/documentHighlight", at(14, 11))["result"];
  EXPECT_EQ(h, (Json{{{"range", range(0, 2, 0, 5)}, {"kind", 3}},
                     {{"range", range(3, 3, 3, 6)}, {"kind", 2}},
                     {{"range", range(13, 2, 13, 5)}, {"kind", 3}},
                     {{"range", range(14, 10, 14, 13)}, {"kind", 2}},
                     {{"range", range(14, 18, 14, 21)}, {"kind", 2}}}));
  // A vertex defined in the included file: only its uses in this document.
  EXPECT_EQ(c.request("textDocument/documentHighlight", at(10, 6))["result"].size(), 2u);
  // A block's two ends.
  EXPECT_EQ(c.request("textDocument/documentHighlight", at(11, 1))["result"],
            (Json{{{"range", range(9, 1, 9, 3)}, {"kind", 1}},
                  {{"range", range(11, 1, 11, 3)}, {"kind", 1}}}));
  // An object's two ends, from either end: its opening `o`, its name, or its closing `o`.
  const Json object_ends{{{"range", range(6, 2, 6, 5)}, {"kind", 1}},
                         {{"range", range(12, 0, 12, 1)}, {"kind", 1}}};
  EXPECT_EQ(c.request("textDocument/documentHighlight", at(6, 0))["result"], object_ends);
  EXPECT_EQ(c.request("textDocument/documentHighlight", at(6, 3))["result"], object_ends);
  EXPECT_EQ(c.request("textDocument/documentHighlight", at(12, 0))["result"], object_ends);
  // Hover on the opening `o` says where the object closes, then documents the keyword.
  const Json hover = c.request("textDocument/hover", at(6, 0))["result"];
  const std::string text = hover["contents"]["value"];
  EXPECT_EQ(text.rfind("**object `box`** — closed at line 13\n\n---\n\n**`o`**", 0), 0u) << text;
  EXPECT_EQ(hover["range"], range(6, 0, 6, 1));
  EXPECT_TRUE(c.request("textDocument/definition", at(6, 3))["result"].is_null());
}

// name/kind/range/selectionRange of each symbol, children nested.
Json outline(const Json& symbols) {
  Json out = Json::array();
  for (const Json& s : symbols) {
    Json o = {s["name"], s["kind"], s["range"]["start"]["line"], s["range"]["end"]["line"],
              s["selectionRange"]["start"]["character"]};
    if (s.contains("children")) o.push_back(outline(s["children"]));
    out.push_back(std::move(o));
  }
  return out;
}

TEST_F(Navigation, DocumentSymbolsAreATreeOfBlocks) {
  TestClient c;
  start(c, Json::parse(R"({"textDocument":{"documentSymbol":{"hierarchicalDocumentSymbolSupport":
                            true, "symbolKind":{"valueSet":[1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,
                            16,17,18,19,20,21,22,23,24,25,26]}}}})"));
  const Json s =
      c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", main_uri_}}}})["result"];
  // A client that lists no kinds takes those of LSP's first version, 1 to 18: a material is a
  // class there, an object a namespace (found by review: 23 and 19 were sent to it).
  TestClient plain;
  start(plain,
        Json::parse(
            R"({"textDocument":{"documentSymbol":{"hierarchicalDocumentSymbolSupport":true}}})"));
  const Json first_version = outline(plain.request(
      "textDocument/documentSymbol", {{"textDocument", {{"uri", main_uri_}}}})["result"]);
  EXPECT_EQ(first_version[1][1], 5) << first_version.dump();
  EXPECT_EQ(first_version[3][1], 3) << first_version.dump();
  // A definition spans its field lines (a material's colour selection included).
  EXPECT_EQ(outline(s), Json::parse(R"([
    ["red", 14, 0, 1, 2],
    ["paint", 23, 2, 4, 2],
    ["lïb/verts.mgf", 1, 5, 5, 2],
    ["box", 19, 6, 12, 2, [["xf -t 1 0 0", 3, 9, 11, 1]]],
    ["red", 14, 13, 14, 2],
    ["shiny", 23, 15, 15, 2]])"));
  EXPECT_EQ(s[1]["range"], range(2, 0, 4, 7));
  EXPECT_EQ(s[3]["range"], range(6, 0, 12, 1));
  EXPECT_EQ(s[3]["selectionRange"], range(6, 2, 6, 5));
  EXPECT_EQ(s[0]["detail"], "colour");
  // Without hierarchical support: a flat list with container names.
  TestClient flat;
  start(flat);
  const Json f = flat.request("textDocument/documentSymbol",
                              {{"textDocument", {{"uri", main_uri_}}}})["result"];
  ASSERT_EQ(f.size(), 7u);
  EXPECT_EQ(f[4]["name"], "xf -t 1 0 0");
  EXPECT_EQ(f[4]["containerName"], "box");
  EXPECT_EQ(f[4]["location"], location(main_uri_, range(9, 1, 11, 3)));
  EXPECT_FALSE(f[0].contains("containerName"));
}

TEST_F(Navigation, OverlappingScopesStillMakeATreeOfSymbols) {
  // `xf` opened inside `o a` and closed after it (MGF303): the transform is cut at the object's
  // end, so every child lies inside its parent.
  TestClient c;
  c.initialize(Json::parse(R"({"textDocument":{"documentSymbol":{
      "hierarchicalDocumentSymbolSupport":true}}})"));
  const std::string uri = analysis::path_to_uri((dir_ / "overlap.mgf").string());
  c.open(uri, "o a\nxf -t 1 0 0\nv q =\n\tp 0 0 0\no\nsph q 1\nxf\n");
  c.flush();
  const Json symbols =
      c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})["result"];
  ASSERT_EQ(symbols.size(), 1u) << symbols.dump();
  const Json& object = symbols[0];
  EXPECT_EQ(object["range"], range(0, 0, 4, 1));
  ASSERT_EQ(object["children"].size(), 1u) << symbols.dump();
  EXPECT_EQ(object["children"][0]["range"], range(1, 0, 4, 1));
}

// An include that is there but not followed (a cycle) says so, rather than "could not be read"
// and "not found" (found by stress test).
TEST_F(Navigation, AnIncludeNotFollowedSaysWhy) {
  TestClient c;
  c.initialize(Json::parse(
      R"({"textDocument":{"documentSymbol":{"hierarchicalDocumentSymbolSupport":true}}})"));
  const std::filesystem::path self = dir_ / "self.mgf";
  std::ofstream(self) << "i self.mgf\n";
  const std::string uri = analysis::path_to_uri(self.string());
  c.open(uri, "i self.mgf\n");
  c.flush();
  const Json h = c.request("textDocument/hover", {{"textDocument", {{"uri", uri}}},
                                                  {"position", {{"line", 0}, {"character", 3}}}});
  const std::string text = h["result"]["contents"]["value"];
  EXPECT_NE(text.find("— not followed: the file includes itself"), std::string::npos) << text;
  const Json symbols =
      c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})["result"];
  ASSERT_EQ(symbols.size(), 1u) << symbols.dump();
  EXPECT_EQ(symbols[0]["detail"], "include (not followed)");
}

// The outline nests at most 100 levels deep: what deeper blocks hold joins the block at the
// hundredth, so that the reply stays within what clients' JSON parsers take (found by stress
// test: 600 nested objects made a reply Neovim and Emacs could not decode).
TEST_F(Navigation, TheOutlineNestsAtMostAHundredDeep) {
  TestClient c;
  c.initialize(Json::parse(
      R"({"textDocument":{"documentSymbol":{"hierarchicalDocumentSymbolSupport":true}}})"));
  std::string text = "v a =\n\tp 0 0 0\n";
  for (int i = 0; i < 600; ++i) text += "o o" + std::to_string(i) + "\n";
  text += "sph a 1\n";
  for (int i = 0; i < 600; ++i) text += "o\n";
  const std::string uri = analysis::path_to_uri((dir_ / "deep.mgf").string());
  c.open(uri, text);
  c.flush();
  const Json symbols =
      c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})["result"];
  std::size_t depth = 0, count = 0;
  std::vector<const Json*> level{&symbols};
  while (!level.empty()) {
    std::vector<const Json*> next;
    for (const Json* list : level)
      for (const Json& s : *list) {
        ++count;
        if (s.contains("children")) next.push_back(&s["children"]);
      }
    if (!next.empty()) ++depth;
    level = std::move(next);
  }
  EXPECT_EQ(depth, 100u);
  EXPECT_EQ(count, 601u) << "every object and the vertex are still there";
}

// A name on a continuation line: the symbol starts at its logical line's first line, where
// the keyword is, and a definition's range still takes its field lines (found by review).
TEST_F(Navigation, SymbolsStartWhereTheirLogicalLineDoes) {
  TestClient c;
  c.initialize(Json::parse(
      R"({"textDocument":{"documentSymbol":{"hierarchicalDocumentSymbolSupport":true}}})"));
  const std::string uri = analysis::path_to_uri((dir_ / "joined.mgf").string());
  c.open(uri, "c \\\n red =\n\tcxy 0.3 0.3\no \\\n obj\nv a =\n\tp 0 0 0\no\n");
  c.flush();
  const Json symbols =
      c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})["result"];
  ASSERT_EQ(symbols.size(), 2u) << symbols.dump();
  EXPECT_EQ(symbols[0]["range"], range(0, 0, 2, 12));
  EXPECT_EQ(symbols[0]["selectionRange"], range(1, 1, 1, 4));
  EXPECT_EQ(symbols[1]["range"], range(3, 0, 7, 1));
  EXPECT_EQ(symbols[1]["selectionRange"], range(4, 1, 4, 4));
}

TEST_F(Navigation, UndefinedNamesAreNotSymbols) {
  // Uses of names nothing defines are not definitions (they are the typos being hunted); a
  // definition whose template is undefined still is one, also across a continuation.
  TestClient c;
  c.initialize(Json::parse(R"({"textDocument":{"documentSymbol":{
      "hierarchicalDocumentSymbolSupport":true}}})"));
  const std::string uri = analysis::path_to_uri((dir_ / "undefined.mgf").string());
  c.open(uri,
         "v b =\n\tp 1 0 0\nf x b y\nm nomat\nc nocol\nc q = nocol2\nc r \\\n = \\\n gone\n"
         "sph zz 1\n");
  c.flush();
  const Json symbols =
      c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", uri}}}})["result"];
  std::vector<std::string> names;
  for (const Json& s : symbols) names.push_back(s["name"]);
  EXPECT_EQ(names, (std::vector<std::string>{"b", "q", "r"})) << symbols.dump();
}

TEST_F(Navigation, DocumentLinksForReadableIncludes) {
  std::ofstream(dir_ / "lamp.ies") << "IESNA:LM-63-2002\n";
  const std::string text = kMain + "i missing.mgf\nies lamp.ies\nies gone.ies\n";
  TestClient c;
  c.initialize();
  c.open(main_uri_, text);
  c.flush();
  const Json links =
      c.request("textDocument/documentLink", {{"textDocument", {{"uri", main_uri_}}}})["result"];
  ASSERT_EQ(links.size(), 2u) << links.dump();
  EXPECT_EQ(links[0]["range"], range(5, 2, 5, 15));
  EXPECT_EQ(links[0]["target"], lib_uri_);
  EXPECT_EQ(links[0]["tooltip"], "Open " + (dir_ / "lïb" / "verts.mgf").string());
  EXPECT_EQ(links[1]["range"], range(17, 4, 17, 12));
  EXPECT_EQ(links[1]["target"], analysis::path_to_uri((dir_ / "lamp.ies").string()));
  // Definition on an ies path goes to the file too.
  EXPECT_EQ(c.request("textDocument/definition", at(17, 5))["result"],
            location(analysis::path_to_uri((dir_ / "lamp.ies").string()), range(0, 0, 0, 0)));
  // With the ies file open under another spelling of its URI, both lead to that buffer, as an
  // include's do (found by review).
  std::string spelt = analysis::path_to_uri((dir_ / "lamp.ies").string());
  spelt.replace(spelt.rfind("lamp.ies"), 8, "l%61mp.ies");
  TestClient c2;
  c2.initialize();
  c2.open(spelt, "IESNA:LM-63-2002\n");
  c2.open(main_uri_, text);
  c2.flush();
  const Json again =
      c2.request("textDocument/documentLink", {{"textDocument", {{"uri", main_uri_}}}})["result"];
  ASSERT_EQ(again.size(), 2u) << again.dump();
  EXPECT_EQ(again[1]["target"], spelt);
  EXPECT_EQ(c2.request("textDocument/definition", at(17, 5))["result"],
            location(spelt, range(0, 0, 0, 0)));
}

// The markdown of a hover at (line, character) of the open main document.
std::string hover_text(TestClient& c, const Json& at) {
  const Json r = c.request("textDocument/hover", at)["result"];
  return r.is_null() ? "" : r["contents"]["value"].get<std::string>();
}

::testing::AssertionResult has(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "`" << part << "` not in:\n" << text;
}

// A normal is shown as written; a zero one is no normal to Radiance's parser (REFERENCE §7.1),
// and hover says so rather than giving it a world-space normal (found by review).
TEST_F(Navigation, AZeroNormalIsNoNormal) {
  TestClient c;
  c.initialize();
  const std::string uri = analysis::path_to_uri((dir_ / "normals.mgf").string());
  c.open(uri,
         "v a =\n\tp 0 0 0\n\tn 0 0 0\nv b =\n\tp 1 0 0\n\tn 0 0 2\nxf -t 1 0 0\n"
         "f a b a\nxf\n");
  c.flush();
  const auto hover_on = [&](std::uint32_t line, std::uint32_t character) {
    const Json r = c.request("textDocument/hover",
                             {{"textDocument", {{"uri", uri}}},
                              {"position", {{"line", line}, {"character", character}}}})["result"];
    return r.is_null() ? std::string() : r["contents"]["value"].get<std::string>();
  };
  const std::string a = hover_on(7, 2);
  EXPECT_TRUE(has(a, "p (0, 0, 0) · n (0, 0, 0) (zero: no normal, the surface's own is used)"));
  EXPECT_TRUE(has(a, "in world space (under `-t 1 0 0`): p (1, 0, 0)"));
  EXPECT_EQ(a.find("p (1, 0, 0) · n"), std::string::npos) << a;
  EXPECT_TRUE(has(hover_on(7, 4), "p (2, 0, 0) · n (0, 0, 2)")) << "as written, transformed";
}

// Values "at that moment": `paint` gets rd 0.7 after its first use, and geometry under a
// transform sees its vertices in world space.
const std::string kMoments =
    "i lïb/verts.mgf\n"     // 0
    "c red =\n"             // 1
    "\tcxy 0.6 0.3\n"       // 2
    "m paint =\n"           // 3
    "\tc red\n"             // 4
    "\trd 0.5\n"            // 5
    "xf -rz 90 -t 1 0 0\n"  // 6
    "\tm paint\n"           // 7
    "\tsph b 0.5\n"         // 8
    "\tsph a 0.5\n"         // 9
    "\tsph c 0.5\n"         // 10
    "xf\n"                  // 11
    "m paint\n"             // 12
    "\trd 0.7\n"            // 13
    "m nothing\n";          // 14

TEST_F(Navigation, HoverOnNamesShowsTheirValuesAtThatLine) {
  TestClient c;
  c.initialize();
  c.open(main_uri_, kMoments);
  c.flush();
  const std::string use = hover_text(c, at(7, 4));
  EXPECT_TRUE(has(use, "**`paint`** — material, defined at line 4"));
  EXPECT_TRUE(has(use, "2-sided · rd 0.5 · td 0 · ed 0 · rs 0 (α 0) · ts 0 (α 0)"));
  EXPECT_TRUE(has(use, "rd + td + rs + ts = 0.5"));
  EXPECT_TRUE(has(use,
                  "rd colour: `cxy 0.6 0.3` → CIE xy (0.6000, 0.3000) · sRGB #ff0049 "
                  "(outside the sRGB gamut: clipped)"));
  // The definition shows the version as finally set; the later selection sees it too.
  EXPECT_TRUE(has(hover_text(c, at(3, 3)), "rd 0.7"));
  EXPECT_TRUE(has(hover_text(c, at(12, 3)), "rd 0.5 ·"))
      << "the selection line itself sets nothing";
  // A colour: its definition and what it means.
  EXPECT_TRUE(has(hover_text(c, at(4, 3)),
                  "**`red`** — colour, defined at line 2\n\n`cxy 0.6 0.3` → CIE xy"));
  // A vertex used by geometry under `xf -rz 90 -t 1 0 0`: (1, 0, 0) turns to (0, 1, 0), then moves.
  EXPECT_EQ(hover_text(c, at(8, 6)),
            "**`b`** — vertex, defined at verts.mgf:4\n\np (1, 0, 0)\n\nin world space (under "
            "`-rz 90 -t 1 0 0`): p (1, 1, 0)");
  EXPECT_TRUE(has(hover_text(c, at(9, 6)), "p (0, 0, 0) · n (0, 0, 1)"));
  EXPECT_TRUE(has(hover_text(c, at(9, 6)), "p (1, 0, 0) · n (0, 0, 1)"));
  EXPECT_EQ(hover_text(c, at(14, 3)), "**`nothing`** — material, not defined at this line");
}

// A spectrum's ends: six digits unless they cannot tell them apart (found by review: `380–380`).
TEST_F(Navigation, HoverOnASpectrumShowsItsRange) {
  TestClient c;
  c.initialize();
  c.open(main_uri_, "c wide =\n\tcspec 380 780 1 1\nc narrow =\n\tcspec 380 380.0000000001 1 1\n");
  c.flush();
  EXPECT_TRUE(has(hover_text(c, at(0, 3)), "`cspec` 380–780 nm, 2 samples"))
      << hover_text(c, at(0, 3));
  EXPECT_TRUE(has(hover_text(c, at(2, 3)), "`cspec` 380–380.0000000001 nm, 2 samples"))
      << hover_text(c, at(2, 3));
}

// A selection is a use of its own: field lines after it change the version it shows, also when
// nothing else used the version before (a selection then showed the values as finally set).
TEST_F(Navigation, HoverOnASelectionShowsTheValuesBeforeTheFieldLinesAfterIt) {
  TestClient c;
  c.initialize();
  c.open(main_uri_,
         "m paint =\n\trd .5\nm paint\n\trd .2\nm paint\n\trd .3\n"
         "v a =\n\tp 0 0 0\nv a\n\tp 1 1 1\nc x =\n\tcxy .3 .3\nc x\n\tcxy .4 .4\n");
  c.flush();
  EXPECT_TRUE(has(hover_text(c, at(2, 3)), "rd 0.5 ·"));
  EXPECT_TRUE(has(hover_text(c, at(4, 3)), "rd 0.2 ·"));
  EXPECT_TRUE(has(hover_text(c, at(0, 3)), "rd 0.3 ·")) << "a definition: as finally set";
  EXPECT_TRUE(has(hover_text(c, at(8, 2)), "p (0, 0, 0)"));
  EXPECT_TRUE(has(hover_text(c, at(12, 2)), "`cxy 0.3 0.3`"));
}

// A mixture into the current colour with that colour as a later operand (MGF512): the hover
// shows the intended mixture and says that Radiance's parser gets another colour.
TEST_F(Navigation, HoverOnAnAliasedMixtureSaysRadianceDiffers) {
  TestClient c;
  c.initialize();
  c.open(main_uri_,
         "c red =\n\tcxy .64 .33\nc green =\n\tcxy .29 .6\nc green\n\tcmix 1 red 1 green\n"
         "c green\nc blue =\n\tcmix 1 red 1 green\nc blue\n");
  c.flush();
  EXPECT_TRUE(has(hover_text(c, at(6, 2)),
                  "(Radiance's parser gets another colour: it mixes the "
                  "current colour into itself, MGF512)"));
  EXPECT_FALSE(has(hover_text(c, at(9, 2)), "Radiance's parser gets another colour"));
}

TEST_F(Navigation, HoverOnIncludesAndTransformBlocks) {
  TestClient c;
  c.initialize();
  c.open(main_uri_, kMoments);
  c.flush();
  EXPECT_EQ(hover_text(c, at(0, 4)), "**include** → `" + (dir_ / "lïb" / "verts.mgf").string() +
                                         "`\n\ndefines 3 vertices (`a`, `b`, `c`)");
  const std::string open = hover_text(c, at(6, 1));
  EXPECT_TRUE(has(open, "**`xf -rz 90 -t 1 0 0`** — closed at line 12\n\ninstances: 1"));
  EXPECT_TRUE(has(open, "world transform: p' = p·M + t, t = (1, 0, 0), scale 1"));
  EXPECT_TRUE(has(open, "M = [         0          1          0]"));
  EXPECT_TRUE(has(open, "\n\n---\n\n**`xf`** — ")) << "then the keyword's documentation";
  EXPECT_TRUE(
      has(hover_text(c, at(11, 1)), "**`xf -rz 90 -t 1 0 0`** — closed here, opened at line 7"));
  // An argument that is not a name still gets the entity table's hover.
  EXPECT_TRUE(has(hover_text(c, at(8, 9)), "**radius**: radius"));
}

TEST_F(Navigation, HoverOnArraysCountsInstances) {
  TestClient c;
  c.initialize();
  c.open(main_uri_, "xf -a 4 -t 1 0 0\nxf -a 3 -rz 30\nsph a 1\nxf\nxf\n" + kMain);
  c.flush();
  EXPECT_TRUE(has(hover_text(c, at(1, 0)), "instances: 3 here, 12 with the enclosing arrays"));
  EXPECT_TRUE(has(hover_text(c, at(1, 0)), "world transform (first instance)"));
}

// The world-space position names every transform it goes through, innermost first; a mirrored
// block's zero translation prints as 0, not -0.
TEST_F(Navigation, HoverNamesTheWholeTransformChain) {
  TestClient c;
  c.initialize();
  c.open(main_uri_,
         "v a =\n\tp 1 0 0\nxf -t 0 0 5 -rz 90\nxf -s 2\nsph a 1\nxf\nxf\n"
         "xf -s -2\nsph a 1\nxf\n");
  c.flush();
  EXPECT_TRUE(has(hover_text(c, at(4, 4)),
                  "in world space (under `-s 2` inside `-t 0 0 5 -rz 90`): p (0, 2, 5)"));
  EXPECT_TRUE(has(hover_text(c, at(7, 0)), "t = (0, 0, 0), scale 2, mirrored"));
  // Two turns that make a right angle between them land exactly, with no rounding left over.
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", main_uri_}, {"version", 2}}},
            {"contentChanges", {{{"text", "v a =\n\tp 1 0 0\nxf -rz 30 -rz 60\nsph a 1\nxf\n"}}}}});
  c.flush();
  EXPECT_TRUE(has(hover_text(c, at(3, 4)), "): p (0, 1, 0)"));
}

// A library opened alone is analysed through the scene that includes it: the names the scene
// defines before the `i` line are defined, navigation reaches the scene, and the context shows.
class IncluderContext : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mgfls_context_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "parts");
    fs::create_directories(dir_ / ".hidden");
    std::ofstream(dir_ / "scene.mgf") << "c warm =\n\tcct 3000\nm wall =\n\tc warm\n\trd 0.5\n"
                                         "i parts/room.mgf\n";
    std::ofstream(dir_ / "parts" / "room.mgf") << kRoom;
    // Hidden directories are not scanned: this includer must not be chosen.
    std::ofstream(dir_ / ".hidden" / "a.mgf") << "i ../parts/room.mgf\n";
    room_uri_ = analysis::path_to_uri((dir_ / "parts" / "room.mgf").string());
    root_uri_ = analysis::path_to_uri(dir_.string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  static constexpr const char* kRoom =
      "# The walls of the room.\n"  // 0
      "m wall\n"                    // 1
      "v a =\n"                     // 2
      "\tp 0 0 0\n"                 // 3
      "sph a 1\n";                  // 4

  // The codes of the diagnostics last published for `uri`.
  static std::vector<std::string> codes(TestClient& c, const std::string& uri) {
    std::vector<std::string> out;
    for (const Json& m : c.received())
      if (m.value("method", "") == "textDocument/publishDiagnostics" && m["params"]["uri"] == uri) {
        out.clear();
        for (const Json& d : m["params"]["diagnostics"]) out.push_back(d["code"]);
      }
    return out;
  }

  // The hover text at a position of `uri`.
  static std::string hover_text(TestClient& c, const std::string& uri, std::uint32_t line,
                                std::uint32_t character) {
    return c
        .request("textDocument/hover",
                 {{"textDocument", {{"uri", uri}}},
                  {"position",
                   {{"line", line}, {"character", character}}}})["result"]["contents"]["value"]
        .get<std::string>();
  }

  // The includer the server analyses `uri` through ("" for none), as mgf/serverStatus says.
  static std::string context_of(TestClient& c, const std::string& uri) {
    return c
        .request("mgf/serverStatus",
                 Json::object())["result"]["diagnostics"]["documents"][uri]["context"]
        .get<std::string>();
  }

  Json at(std::uint32_t line, std::uint32_t character) const {
    return {{"textDocument", {{"uri", room_uri_}}},
            {"position", {{"line", line}, {"character", character}}}};
  }

  fs::path dir_;
  std::string room_uri_, root_uri_;
};

TEST_F(IncluderContext, ALibraryOpenedAloneIsAnalysedThroughItsIncluder) {
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(room_uri_, kRoom);
  c.flush();
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{});
  const std::string scene_uri = analysis::path_to_uri((dir_ / "scene.mgf").string());
  EXPECT_EQ(c.request("textDocument/definition", at(1, 3))["result"],
            (Json{{"uri", scene_uri}, {"range", range(2, 2, 2, 6)}}));
  const std::string note = c.request("textDocument/hover", at(0, 5))["result"]["contents"]["value"];
  EXPECT_EQ(note, "*context*: analysed as included by `" + (dir_ / "scene.mgf").string() +
                      "` (its line 6): names it defines before that line are defined here");
  // The hover on a name in the library shows the includer's values.
  EXPECT_NE(c.request("textDocument/hover", at(1, 3))["result"]["contents"]["value"]
                .get<std::string>()
                .find("rd 0.5"),
            std::string::npos);
  EXPECT_EQ(context_of(c, room_uri_), (dir_ / "scene.mgf").string());
  EXPECT_EQ(c.request("mgf/serverStatus",
                      Json::object())["result"]["diagnostics"]["includers"]["filesRead"],
            2)
      << "the hidden one is skipped";
}

// A library read twice, with another `base` before each `i`: a use in it shows the values of
// the first reading, the one its context note names (the second reading's values were shown).
TEST_F(IncluderContext, AFileReadTwiceShowsTheFirstReadingsValues) {
  fs::create_directories(dir_ / "twice");
  std::ofstream(dir_ / "twice" / "lib.mgf") << "c lc = base\nc lc\n";
  std::ofstream(dir_ / "twice" / "main.mgf")
      << "c base =\n\tcxy .3 .3\ni lib.mgf\nc base =\n\tcxy .4 .4\ni lib.mgf\n";
  const std::string lib_uri = analysis::path_to_uri((dir_ / "twice" / "lib.mgf").string());
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(lib_uri, "c lc = base\nc lc\n");
  c.flush();
  const auto hover = [&](std::uint32_t line, std::uint32_t character) {
    return hover_text(c, lib_uri, line, character);
  };
  EXPECT_NE(hover(0, 8).find("`cxy 0.3 0.3`"), std::string::npos) << hover(0, 8);
  EXPECT_NE(hover(1, 2).find("`cxy 0.3 0.3`"), std::string::npos) << hover(1, 2);
  EXPECT_NE(hover(0, 2).find("`cxy 0.3 0.3`"), std::string::npos) << hover(0, 2);
}

// The definition itself shows the version as the first reading leaves it (a reading sets the
// same version afresh, so its final values are the last reading's): its field lines wherever
// they are in that reading, up to the file's end.
TEST_F(IncluderContext, ADefinitionInAFileReadTwiceShowsTheFirstReadingsFields) {
  fs::create_directories(dir_ / "twice2");
  const std::string lib_text =
      "m lm =\n\tc base\n\n# the mirror half\n\trd .2\nv lv =\n\tp 1 2 3\nc\n\tcxy .5 .5\n\tp 4 5 "
      "6\nc le = base\nv lv =\n";
  std::ofstream(dir_ / "twice2" / "lib.mgf") << lib_text;
  std::ofstream(dir_ / "twice2" / "main.mgf")
      << "c base =\n\tcxy .3 .3\ni lib.mgf\nc base =\n\tcxy .4 .4\ni lib.mgf\n";
  const std::string lib_uri = analysis::path_to_uri((dir_ / "twice2" / "lib.mgf").string());
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(lib_uri, lib_text);
  c.flush();
  const std::string lm = hover_text(c, lib_uri, 0, 2);
  EXPECT_NE(lm.find("rd 0.2"), std::string::npos) << lm;
  EXPECT_NE(lm.find("rd colour: `cxy 0.3 0.3`"), std::string::npos) << lm;
  EXPECT_EQ(lm.find("0.4"), std::string::npos) << lm;
  EXPECT_EQ(lm.find("version"), std::string::npos) << "one version, set afresh: " << lm;
  const std::string le = hover_text(c, lib_uri, 10, 2);
  EXPECT_NE(le.find("`cxy 0.3 0.3`"), std::string::npos) << "to the file's end: " << le;
  // A field line changes the current vertex after other entities too (the `p` after `c`), and
  // the definition's own version is shown though the name is bound again further down.
  const std::string lv = hover_text(c, lib_uri, 5, 2);
  EXPECT_NE(lv.find("p (4, 5, 6)"), std::string::npos) << lv;
}

TEST_F(IncluderContext, AnUnsavedIncluderCounts) {
  // A buffer that is not on disk includes a library of the workspace: it is the context.
  const std::string lib = (dir_ / "parts" / "lib2.mgf").string();
  std::ofstream(lib) << "sph p0 1\n";
  const std::string lib_uri = analysis::path_to_uri(lib);
  const std::string top_uri = analysis::path_to_uri((dir_ / "unsaved_top.mgf").string());
  {
    TestClient c;
    c.initialize(Json::object(), nullptr, root_uri_);
    c.open(top_uri, "v p0 =\n\tp 0 0 0\ni parts/lib2.mgf\n");
    c.open(lib_uri, "sph p0 1\n");
    c.flush();
    EXPECT_EQ(codes(c, lib_uri), std::vector<std::string>{});
    EXPECT_EQ(context_of(c, lib_uri), (dir_ / "unsaved_top.mgf").string());
  }
  // The library is open first, alone; the `i` line is then typed into the includer's buffer.
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(lib_uri, "sph p0 1\n");
  c.open(top_uri, "v p0 =\n\tp 0 0 0\n");
  c.flush();
  EXPECT_EQ(codes(c, lib_uri), std::vector<std::string>{"MGF201"});
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", top_uri}, {"version", 2}}},
            {"contentChanges", {{{"range", range(2, 0, 2, 0)}, {"text", "i parts/lib2.mgf\n"}}}}});
  c.flush();
  EXPECT_EQ(codes(c, lib_uri), std::vector<std::string>{}) << "the new includer is its context";
}

// The includer's buffer drops its `i` line, so the library goes alone (and `wall` is undefined);
// closing that buffer unsaved brings back the disk's copy, which includes it: the library is
// analysed through it again (it kept the buffer's findings until its own next edit).
TEST_F(IncluderContext, ClosingAnUnsavedIncluderBringsBackTheDisksIncludes) {
  const std::string scene_uri = analysis::path_to_uri((dir_ / "scene.mgf").string());
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(room_uri_, kRoom);
  c.flush();
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{});
  c.open(scene_uri, "c warm =\n\tcct 3000\nm wall =\n\tc warm\n\trd 0.5\n");
  c.flush();
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{"MGF203"}) << "the buffer's includes";
  EXPECT_EQ(context_of(c, room_uri_), "");
  c.notify("textDocument/didClose", {{"textDocument", {{"uri", scene_uri}}}});
  c.flush();
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{}) << "the disk's includes";
  EXPECT_EQ(context_of(c, room_uri_), (dir_ / "scene.mgf").string());
}

TEST_F(IncluderContext, WhatAnOpenBufferIncludesIsResolvedAgainWhenTheIncludePathChanges) {
  // top.mgf's `i lib3.mgf` names nothing beside it; once `inc` is on the include path, it names
  // inc/lib3.mgf, which is then analysed through the buffer.
  fs::create_directories(dir_ / "inc");
  std::ofstream(dir_ / "inc" / "lib3.mgf") << "sph p0 1\n";
  const std::string lib_uri = analysis::path_to_uri((dir_ / "inc" / "lib3.mgf").string());
  const std::string top_uri = analysis::path_to_uri((dir_ / "top3.mgf").string());
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(top_uri, "v p0 =\n\tp 0 0 0\ni lib3.mgf\n");
  c.open(lib_uri, "sph p0 1\n");
  c.flush();
  EXPECT_EQ(codes(c, lib_uri), std::vector<std::string>{"MGF201"});
  c.notify("workspace/didChangeConfiguration",
           {{"settings", {{"mgf", {{"includePath", Json::array({(dir_ / "inc").string()})}}}}}});
  c.flush();
  EXPECT_EQ(codes(c, lib_uri), std::vector<std::string>{});
}

TEST_F(IncluderContext, AloneWithoutAWorkspaceOrWhenTurnedOff) {
  {
    TestClient c;
    c.initialize();
    c.open(room_uri_, kRoom);
    c.flush();
    EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{"MGF203"}) << "material wall undefined";
    EXPECT_TRUE(c.request("textDocument/hover", at(0, 5))["result"].is_null());
  }
  TestClient off;
  off.initialize(Json::object(), {{"includerContext", false}}, root_uri_);
  off.open(room_uri_, kRoom);
  off.flush();
  EXPECT_EQ(codes(off, room_uri_), std::vector<std::string>{"MGF203"});
}

TEST_F(IncluderContext, IncludesFoundThroughTheIncludePathCount) {
  // scene2 includes `room.mgf`, which is not beside it but in an include-path directory.
  fs::create_directories(dir_ / "scenes");
  std::ofstream(dir_ / "scenes" / "scene2.mgf") << "m wall =\n\trd 0.5\ni room.mgf\n";
  fs::remove(dir_ / "scene.mgf");
  TestClient c;
  c.initialize(Json::object(), {{"includePath", Json::array({(dir_ / "parts").string()})}},
               root_uri_);
  c.open(room_uri_, kRoom);
  c.flush();
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{});
  EXPECT_EQ(context_of(c, room_uri_), (dir_ / "scenes" / "scene2.mgf").string());
}

TEST_F(IncluderContext, AConfiguredContextWins) {
  std::ofstream(dir_ / "other.mgf") << "m wall =\n\trd 0.25\ni parts/room.mgf -t 0 0 5\n";
  TestClient c;
  c.initialize(Json::object(), {{"contexts", {{"parts/room.mgf", "other.mgf"}}}}, root_uri_);
  c.open(room_uri_, kRoom);
  c.flush();
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{});
  EXPECT_NE(c.request("textDocument/hover", at(1, 3))["result"]["contents"]["value"]
                .get<std::string>()
                .find("rd 0.25"),
            std::string::npos);
  // The transform the includer reads the file with applies to its geometry.
  EXPECT_EQ(c.request("textDocument/hover", at(4, 4))["result"]["contents"]["value"],
            "**`a`** — vertex, defined at line 3\n\np (0, 0, 0)\n\nin world space (under `-t 0 0 "
            "5`): p (0, 0, 5)");
}

// An `xf` block around the `i` line counts, and a file read twice shows its first reading's
// transform, as its context note says (found by review: no world position, or the second
// reading's).
TEST_F(IncluderContext, TheIncludersBlocksAroundTheFirstReadingApply) {
  fs::create_directories(dir_ / "blocks");
  std::ofstream(dir_ / "blocks" / "geo.mgf") << "sph va 1\n";
  const std::string geo = analysis::path_to_uri((dir_ / "blocks" / "geo.mgf").string());
  for (const char* later : {"", "i geo.mgf -t 0 0 7\n"}) {
    std::ofstream(dir_ / "blocks" / "main.mgf") << "v va =\n\tp 1 1 1\nxf -t 5 0 0\ni geo.mgf\nxf\n"
                                                << later;
    TestClient c;
    c.initialize(Json::object(), nullptr, root_uri_);
    c.open(geo, "sph va 1\n");
    c.flush();
    const std::string hover =
        c.request("textDocument/hover",
                  {{"textDocument", {{"uri", geo}}},
                   {"position", {{"line", 0}, {"character", 4}}}})["result"]["contents"]["value"];
    EXPECT_NE(hover.find("in world space (under `-t 5 0 0`): p (6, 1, 1)"), std::string::npos)
        << later << hover;
  }
}

TEST_F(IncluderContext, EditsToAnOpenIncluderReanalyseTheLibrary) {
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  const std::string scene_uri = analysis::path_to_uri((dir_ / "scene.mgf").string());
  const std::string scene =
      "c warm =\n\tcct 3000\nm wall =\n\tc warm\n\trd 0.5\ni parts/room.mgf\n";
  c.open(scene_uri, scene);
  c.open(room_uri_, kRoom);
  c.flush();
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{});
  // Rename the material in the open scene: the library's use becomes undefined.
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", scene_uri}, {"version", 2}}},
            {"contentChanges", {{{"range", range(2, 2, 2, 6)}, {"text", "plaster"}}}}});
  c.flush();
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{"MGF203"});
}

TEST_F(IncluderContext, AnIncluderOpenedLaterReplacesOneThatIsNotOpen) {
  // alt.mgf includes the room too but defines no `wall`: chosen while nothing is open (first by
  // path), it gives way to scene.mgf once that is opened, and again after its `i` line is
  // deleted and typed back.
  std::ofstream(dir_ / "alt.mgf") << "i parts/room.mgf\n";
  const std::string scene_uri = analysis::path_to_uri((dir_ / "scene.mgf").string());
  const std::string scene =
      "c warm =\n\tcct 3000\nm wall =\n\tc warm\n\trd 0.5\ni parts/room.mgf\n";
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(room_uri_, kRoom);
  c.flush();
  const auto context = [&] { return context_of(c, room_uri_); };
  ASSERT_EQ(context(), (dir_ / "alt.mgf").string());
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{"MGF203"});
  c.open(scene_uri, scene);
  c.flush();
  EXPECT_EQ(context(), (dir_ / "scene.mgf").string());
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{});
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", scene_uri}, {"version", 2}}},
            {"contentChanges", {{{"range", range(5, 0, 6, 0)}, {"text", ""}}}}});
  c.flush();
  EXPECT_EQ(context(), (dir_ / "alt.mgf").string());
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", scene_uri}, {"version", 3}}},
            {"contentChanges", {{{"range", range(5, 0, 5, 0)}, {"text", "i parts/room.mgf\n"}}}}});
  c.flush();
  EXPECT_EQ(context(), (dir_ / "scene.mgf").string());
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{});
}

TEST_F(IncluderContext, OpeningAFileReanalysesTheOpenDocumentsThatReadIt) {
  // The scene is open and reads the room from disk (an error in it: MGF308); the room is then
  // opened with a fixed buffer, which the scene reads from then on, and the other way round.
  const std::string scene_uri = analysis::path_to_uri((dir_ / "scene.mgf").string());
  std::ofstream(dir_ / "parts" / "room.mgf") << "sph nowhere 1\n";
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(scene_uri, "c warm =\n\tcct 3000\nm wall =\n\tc warm\n\trd 0.5\ni parts/room.mgf\n");
  c.flush();
  EXPECT_EQ(codes(c, scene_uri), std::vector<std::string>{"MGF308"});
  c.open(room_uri_, "\n\n" + std::string(kRoom));
  c.flush();
  EXPECT_EQ(codes(c, scene_uri), std::vector<std::string>{});
  // Definition from the scene's side would name the buffer's line, not the disk's.
  EXPECT_EQ(codes(c, room_uri_), std::vector<std::string>{});
  // An includer opened with a buffer that lacks what the open library uses.
  TestClient d;
  d.initialize(Json::object(), nullptr, root_uri_);
  d.open(room_uri_, kRoom);
  d.flush();
  EXPECT_EQ(codes(d, room_uri_), std::vector<std::string>{});
  d.open(scene_uri, "i parts/room.mgf\n");
  d.flush();
  EXPECT_EQ(codes(d, room_uri_), std::vector<std::string>{"MGF203"});
}

// A file that is not open, read by two open scenes: it shows what either finds in it, whichever
// was analysed last (found by a differential test: an edit of one scene cleared the error the
// other still reported, and the file flipped between the two scenes' findings as either was
// edited).
TEST_F(IncluderContext, AFileTwoOpenScenesReadShowsWhatEitherFinds) {
  std::ofstream(dir_ / "shared.mgf") << "v v2 =\n\tp 1 0 0\nv v3 =\n\tp 0 1 0\nf v1 v2 v3\n";
  const std::string a_uri = analysis::path_to_uri((dir_ / "a.mgf").string());
  const std::string b_uri = analysis::path_to_uri((dir_ / "b.mgf").string());
  const std::string shared_uri = analysis::path_to_uri((dir_ / "shared.mgf").string());
  const std::string defines = "v v1 =\n\tp 0 0 0\ni shared.mgf\n";
  const std::string lacks = "v vX =\n\tp 0 0 0\ni shared.mgf\n";
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(a_uri, defines);
  c.open(b_uri, "i shared.mgf\n");
  c.flush();
  EXPECT_EQ(codes(c, shared_uri), std::vector<std::string>{"MGF201"}) << "b lacks v1";
  const auto edit_a = [&](int version, const std::string& text) {
    c.notify("textDocument/didChange", {{"textDocument", {{"uri", a_uri}, {"version", version}}},
                                        {"contentChanges", {{{"text", text}}}}});
    c.flush();
  };
  edit_a(2, lacks);
  EXPECT_EQ(codes(c, shared_uri), std::vector<std::string>{"MGF201"}) << "the same finding, once";
  edit_a(3, defines);
  EXPECT_EQ(codes(c, shared_uri), std::vector<std::string>{"MGF201"}) << "b still finds it";
  // Closing b leaves a's findings (none); closing a as well clears the file.
  c.notify("textDocument/didClose", {{"textDocument", {{"uri", b_uri}}}});
  c.flush();
  EXPECT_EQ(codes(c, shared_uri), std::vector<std::string>{});
  edit_a(4, lacks);
  EXPECT_EQ(codes(c, shared_uri), std::vector<std::string>{"MGF201"});
  c.notify("textDocument/didClose", {{"textDocument", {{"uri", a_uri}}}});
  c.flush();
  EXPECT_EQ(codes(c, shared_uri), std::vector<std::string>{});
}

// Of several open includers the first by path is the context, whatever the order they were
// opened in (found by a differential test: an open includer was never replaced by a better one
// opened later, until an edit of the library analysed it again).
TEST_F(IncluderContext, TheContextDoesNotDependOnTheOrderFilesWereOpened) {
  const std::string lib = "m mat =\n\tc red\n\trd 0.5\n";
  std::ofstream(dir_ / "main.mgf") << "i lib.mgf\n";
  std::ofstream(dir_ / "lib.mgf") << lib;
  const std::string lib_uri = analysis::path_to_uri((dir_ / "lib.mgf").string());
  const std::string main_uri = analysis::path_to_uri((dir_ / "main.mgf").string());
  // An unsaved scene, first by path, that defines what the library uses.
  const std::string aaa_uri = analysis::path_to_uri((dir_ / "aaa.mgf").string());
  const std::string aaa = "c red =\n\tcxy 0.5 0.3\ni lib.mgf\n";
  const std::vector<std::vector<std::pair<std::string, std::string>>> orders = {
      {{lib_uri, lib}, {main_uri, "i lib.mgf\n"}, {aaa_uri, aaa}},
      {{lib_uri, lib}, {aaa_uri, aaa}, {main_uri, "i lib.mgf\n"}},
      {{aaa_uri, aaa}, {main_uri, "i lib.mgf\n"}, {lib_uri, lib}}};
  for (const auto& order : orders) {
    TestClient c;
    c.initialize(Json::object(), nullptr, root_uri_);
    for (const auto& [uri, text] : order) {
      c.open(uri, text);
      c.flush();
    }
    EXPECT_EQ(context_of(c, lib_uri), (dir_ / "aaa.mgf").string()) << order[0].first;
    EXPECT_EQ(codes(c, lib_uri), std::vector<std::string>{}) << order[0].first;
  }
}

TEST_F(IncluderContext, IncludeChainsThroughFilesOfAnyNameAreFollowed) {
  // scene.mgf -> parts/room.mgf -> parts/mid.inc -> parts/leaf.inc: the walk reads only .mgf
  // files, the `i` lines lead through the others to the top.
  std::ofstream(dir_ / "parts" / "room.mgf") << "v q =\n\tp 0 0 0\ni mid.inc\n";
  std::ofstream(dir_ / "parts" / "mid.inc") << "i leaf.inc\n";
  std::ofstream(dir_ / "parts" / "leaf.inc") << "m wall\nsph q 1\n";
  const std::string leaf_uri = analysis::path_to_uri((dir_ / "parts" / "leaf.inc").string());
  TestClient c;
  c.initialize(Json::object(), nullptr, root_uri_);
  c.open(leaf_uri, "m wall\nsph q 1\n");
  c.flush();
  EXPECT_EQ(codes(c, leaf_uri), std::vector<std::string>{});
  EXPECT_EQ(context_of(c, leaf_uri), (dir_ / "scene.mgf").string());
  EXPECT_EQ(c.request("mgf/serverStatus",
                      Json::object())["result"]["diagnostics"]["includers"]["filesRead"],
            4)
      << "two .mgf, two reached by i";
}

TEST_F(Navigation, RequestsReuseACurrentSnapshotAndAnalyseAStaleOne) {
  TestClient c;
  start(c);
  const std::size_t analyses = c.server().diagnostics().analyses();
  for (int i = 0; i < 3; ++i) c.request("textDocument/definition", at(8, 3));
  c.request("textDocument/documentSymbol", {{"textDocument", {{"uri", main_uri_}}}});
  EXPECT_EQ(c.server().diagnostics().analyses(), analyses);
  // An edit not yet analysed (its debounce is pending): the request analyses first and sees it.
  c.notify("textDocument/didChange",
           {{"textDocument", {{"uri", main_uri_}, {"version", 2}}},
            {"contentChanges", {{{"range", range(0, 0, 0, 0)}, {"text", "\n"}}}}});
  EXPECT_EQ(c.request("textDocument/definition", at(9, 3))["result"],
            location(lib_uri_, range(0, 2, 0, 3)));
  EXPECT_EQ(c.server().diagnostics().analyses(), analyses + 1);
}

TEST_F(Navigation, UnknownDocumentIsInvalidParams) {
  TestClient c;
  c.initialize();
  EXPECT_EQ(c.request("textDocument/definition", at(0, 0))["error"]["code"],
            error_code::kInvalidParams);
}

// Rename: every definition and use of the name in every file the analysis read, and the reasons
// a rename is refused.
TEST_F(Navigation, RenameAcrossIncludes) {
  TestClient c;
  start(c, Json::parse(R"({"textDocument":{"rename":{"prepareSupport":true}}})"));
  const auto rename = [&](std::uint32_t line, std::uint32_t character, const std::string& name) {
    Json params = at(line, character);
    params["newName"] = name;
    return c.request("textDocument/rename", params);
  };
  const auto edits = [](const Json& result, const std::string& uri) {
    std::vector<Json> out;
    for (const Json& e : result["changes"][uri]) {
      EXPECT_TRUE(e["newText"].is_string());
      out.push_back(e["range"]);
    }
    return out;
  };
  // A vertex from the included library, from a use in the main file.
  const Json corner = rename(8, 3, "corner")["result"];
  EXPECT_EQ(edits(corner, lib_uri_), std::vector<Json>{range(0, 2, 0, 3)});
  EXPECT_EQ(edits(corner, main_uri_), (std::vector<Json>{range(8, 3, 8, 4), range(10, 6, 10, 7)}));
  EXPECT_EQ(corner["changes"][main_uri_][0]["newText"], "corner");
  // A colour with two versions: both definitions, the selection and the cmix operands.
  const Json crimson = rename(3, 4, "crimson")["result"];
  EXPECT_EQ(edits(crimson, main_uri_),
            (std::vector<Json>{range(0, 2, 0, 5), range(3, 3, 3, 6), range(13, 2, 13, 5),
                               range(14, 10, 14, 13), range(14, 18, 14, 21)}));
  EXPECT_EQ(crimson["changes"].size(), 1u);
  // prepareRename gives the word and its spelling.
  const Json prepared = c.request("textDocument/prepareRename", at(15, 12))["result"];
  EXPECT_EQ(prepared["range"], range(15, 10, 15, 15));
  EXPECT_EQ(prepared["placeholder"], "paint");
  // Refusals: a taken name (the two would merge), a word that is no name, a keyword.
  const Json taken = rename(8, 3, "b");
  EXPECT_EQ(taken["error"]["code"], error_code::kRequestFailed);
  EXPECT_NE(taken["error"]["message"].get<std::string>().find("already exists (verts.mgf:4)"),
            std::string::npos)
      << taken.dump();
  const Json bad = rename(8, 3, "1st");
  EXPECT_EQ(bad["error"]["code"], error_code::kRequestFailed);
  EXPECT_NE(bad["error"]["message"].get<std::string>().find("not an MGF name"), std::string::npos);
  EXPECT_EQ(c.request("textDocument/prepareRename", at(8, 1))["error"]["code"],
            error_code::kRequestFailed);
  EXPECT_EQ(rename(8, 3, "a")["result"]["changes"], Json::object()) << "same name: no edits";
  const Json reserved = rename(8, 3, "__b");
  EXPECT_EQ(reserved["error"]["code"], error_code::kRequestFailed);
  EXPECT_NE(reserved["error"]["message"].get<std::string>().find("reserves"), std::string::npos);
}

// An include rewritten in place (truncated and written again, as editors save) with no
// watched-files notification: requests analyse again rather than answer from the model that read
// the old bytes, which the mapped file may already show at the old offsets.
TEST_F(Navigation, AnIncludeChangedOnDiskWithoutANotificationIsReadAgain) {
  TestClient c;
  start(c);
  const std::size_t analyses = c.server().diagnostics().analyses();
  {
    std::ofstream lib(dir_ / "lïb" / "verts.mgf", std::ios::binary | std::ios::trunc);
    lib << "# a comment line first\n" << kLib;
  }
  // The size differs, so the change is seen whatever the file clock's resolution.
  Json params = at(8, 3);
  params["newName"] = "corner";
  const Json renamed = c.request("textDocument/rename", params)["result"];
  std::vector<Json> lib_edits;
  for (const Json& e : renamed["changes"][lib_uri_]) lib_edits.push_back(e["range"]);
  EXPECT_EQ(lib_edits, std::vector<Json>{range(1, 2, 1, 3)}) << renamed.dump();
  EXPECT_EQ(c.request("textDocument/definition", at(8, 3))["result"],
            location(lib_uri_, range(1, 2, 1, 3)));
  EXPECT_EQ(c.server().diagnostics().analyses(), analyses + 1);
}

TEST_F(Navigation, NamesOnRejectedSurfacesAreUsesToQueries) {
  // Half-typed surfaces (too many or too few words, a number for a vertex): the syntax error is
  // their finding, but their vertex words are still the user's uses of the names.
  TestClient c;
  c.initialize();
  const std::string uri = analysis::path_to_uri((dir_ / "rejected.mgf").string());
  c.open(uri,
         "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nf a b\nsph a 1 2\nsph a x\ncyl a 1\n"
         "fh a b b - a\nsph a 1\nprism b a\n");
  c.flush();
  const auto where = [&](std::uint32_t line, std::uint32_t character) {
    return Json{{"textDocument", {{"uri", uri}}},
                {"position", {{"line", line}, {"character", character}}}};
  };
  const Json definition = c.request("textDocument/definition", where(5, 4))["result"];
  ASSERT_FALSE(definition.is_null());
  EXPECT_EQ(definition, location(uri, range(0, 2, 0, 3))) << definition.dump();
  Json params = where(0, 2);
  params["newName"] = "aa";
  const Json renamed = c.request("textDocument/rename", params)["result"];
  std::vector<Json> ranges;
  for (const Json& e : renamed["changes"][uri]) ranges.push_back(e["range"]);
  EXPECT_EQ(ranges,
            (std::vector<Json>{range(0, 2, 0, 3), range(4, 2, 4, 3), range(5, 4, 5, 5),
                               range(6, 4, 6, 5), range(7, 4, 7, 5), range(8, 3, 8, 4),
                               range(8, 11, 8, 12), range(9, 4, 9, 5), range(10, 8, 10, 9)}))
      << renamed.dump();
}

TEST_F(Navigation, RenameOfAnUndefinedNameIsRefused) {
  TestClient c;
  c.initialize();
  const std::string uri = analysis::path_to_uri((dir_ / "alone.mgf").string());
  c.open(uri, "f p q r\n");
  c.flush();
  Json params = {{"textDocument", {{"uri", uri}}},
                 {"position", {{"line", 0}, {"character", 2}}},
                 {"newName", "s"}};
  const Json r = c.request("textDocument/rename", params);
  EXPECT_EQ(r["error"]["code"], error_code::kRequestFailed);
  EXPECT_NE(r["error"]["message"].get<std::string>().find("not defined"), std::string::npos);
}

// A longer name must not take a line past what Radiance's parser reads: the face below holds
// the name twice, so 2044 more bytes each are too many; a name that fits is renamed.
TEST_F(Navigation, RenameRefusesANameThatMakesALineTooLong) {
  TestClient c;
  c.initialize();
  const std::string uri = analysis::path_to_uri((dir_ / "long.mgf").string());
  c.open(uri, "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nf a b \\\n c a\n");
  c.flush();
  Json params = {{"textDocument", {{"uri", uri}}},
                 {"position", {{"line", 0}, {"character", 2}}},
                 {"newName", "a" + std::string(2044, 'x')}};
  const Json refused = c.request("textDocument/rename", params);
  EXPECT_EQ(refused["error"]["code"], error_code::kRequestFailed) << refused.dump().substr(0, 200);
  EXPECT_NE(refused["error"]["message"].get<std::string>().find(
                "would make line 7 of long.mgf longer than the 4094 bytes Radiance's parser reads"),
            std::string::npos)
      << refused["error"]["message"].get<std::string>();
  params["newName"] = "a" + std::string(2030, 'x');
  EXPECT_EQ(c.request("textDocument/rename", params)["result"]["changes"][uri].size(), 3u);
  // Lines end at a lone CR too, as everywhere in these tools: 600 short lines, not one long one.
  std::string cr_only = "v a =\r\tp 0 0 0\rv b =\r\tp 1 0 0\rv c =\r\tp 0 1 0\r";
  for (int i = 0; i < 600; ++i) cr_only += "f a b c\r";
  const std::string cr_uri = analysis::path_to_uri((dir_ / "cr.mgf").string());
  c.open(cr_uri, cr_only);
  c.flush();
  const Json renamed =
      c.request("textDocument/rename", {{"textDocument", {{"uri", cr_uri}}},
                                        {"position", {{"line", 0}, {"character", 2}}},
                                        {"newName", "abc"}});
  EXPECT_EQ(renamed["result"]["changes"][cr_uri].size(), 601u) << renamed.dump().substr(0, 300);
}

TEST_F(Navigation, RenameCapabilityFollowsPrepareSupport) {
  TestClient with, without;
  EXPECT_EQ(with.initialize(Json::parse(
                R"({"textDocument":{"rename":{"prepareSupport":true}}})"))["capabilities"]
                                                                          ["renameProvider"],
            Json::parse(R"({"prepareProvider":true})"));
  EXPECT_EQ(without.initialize()["capabilities"]["renameProvider"], true);
}

// workspace/symbol over the same workspace: every file's definitions, open buffers over the disk.
TEST_F(IncluderContext, WorkspaceSymbols) {
  TestClient c, plain;
  c.initialize(Json::parse(R"({"workspace":{"symbol":{"symbolKind":{"valueSet":[1,2,3,4,5,6,7,8,
                   9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26]}}}})"),
               nullptr, root_uri_);
  plain.initialize(Json::object(), nullptr, root_uri_);
  const Json wall = plain.request("workspace/symbol", {{"query", "wall"}})["result"];
  ASSERT_EQ(wall.size(), 1u) << wall.dump();
  EXPECT_EQ(wall[0]["kind"], 5) << "a class, for a client of LSP's first version's kinds only";
  const auto search = [&](const std::string& query) {
    std::vector<std::string> out;
    const Json r = c.request("workspace/symbol", {{"query", query}})["result"];
    for (const Json& s : r)
      out.push_back(s["name"].get<std::string>() + "@" + s["containerName"].get<std::string>() +
                    ":" + std::to_string(s["location"]["range"]["start"]["line"].get<int>()) + "/" +
                    std::to_string(s["kind"].get<int>()));
    return out;
  };
  // Colours are constants (14), materials structs (23), vertices variables (13); the hidden
  // directory is not searched.
  EXPECT_EQ(search("w"), (std::vector<std::string>{"wall@scene.mgf:2/23", "warm@scene.mgf:0/14"}));
  EXPECT_EQ(search(""), (std::vector<std::string>{"a@room.mgf:2/13", "wall@scene.mgf:2/23",
                                                  "warm@scene.mgf:0/14"}));
  EXPECT_EQ(search("WRM"), std::vector<std::string>{"warm@scene.mgf:0/14"}) << "in order, any case";
  EXPECT_TRUE(search("zz").empty());
  // An open buffer's unsaved definitions replace what the disk says.
  c.open(room_uri_, "o lamp\nv bulb =\no\n");
  EXPECT_EQ(search("b"), std::vector<std::string>{"bulb@room.mgf:1/13"});
  EXPECT_EQ(search("lamp"), std::vector<std::string>{"lamp@room.mgf:0/19"});
  EXPECT_EQ(search("a"), (std::vector<std::string>{"lamp@room.mgf:0/19", "wall@scene.mgf:2/23",
                                                   "warm@scene.mgf:0/14"}))
      << "the vertex `a` is gone from the buffer";
}

// References and rename of a library's name reach every scene of the workspace that reads the
// library, not only the one the document is analysed in; a scene's own definition of the same
// name, and its uses, are left alone.
TEST(Workspace, ReferencesAndRenameReachEveryScene) {
  const fs::path dir = fs::temp_directory_path() / ("mgfls_scenes_" + std::to_string(::getpid()));
  fs::create_directories(dir / "lib");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
  };
  write("lib/wood.mgf", "m OakWood =\n\trd .4\n");
  write("a.mgf", "i lib/wood.mgf\nm OakWood\n");
  write("b.mgf", "i lib/wood.mgf\nm OakWood\n");
  write("own.mgf", "m OakWood =\n\trd .2\nm OakWood\n");
  write("mixed.mgf", "i lib/wood.mgf\nm OakWood\nm OakWood =\n\trd .2\nm OakWood\n");
  const auto uri = [&](const std::string& name) {
    return analysis::path_to_uri((dir / name).string());
  };
  TestClient c;
  c.initialize(Json::object(), nullptr, analysis::path_to_uri(dir.string()));
  c.open(uri("a.mgf"), "i lib/wood.mgf\nm OakWood\n");
  c.flush();
  const Json at_use = {{"textDocument", {{"uri", uri("a.mgf")}}},
                       {"position", {{"line", 1}, {"character", 3}}},
                       {"context", {{"includeDeclaration", true}}}};
  std::vector<std::string> found;
  const Json refs = c.request("textDocument/references", at_use);
  ASSERT_TRUE(refs.contains("result")) << refs.dump();
  for (const Json& l : refs["result"])
    found.push_back(fs::path(uri_to_path(l["uri"].get<std::string>())).filename().string() + ":" +
                    std::to_string(l["range"]["start"]["line"].get<int>()));
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<std::string>{"a.mgf:1", "b.mgf:1", "mixed.mgf:1", "wood.mgf:0"}));
  Json rename = at_use;
  rename.erase("context");
  rename["newName"] = "Oak";
  const Json changes = c.request("textDocument/rename", rename)["result"]["changes"];
  std::vector<std::string> edited;
  for (const auto& [u, edits] : changes.items())
    for (const Json& e : edits)
      edited.push_back(fs::path(uri_to_path(u)).filename().string() + ":" +
                       std::to_string(e["range"]["start"]["line"].get<int>()));
  std::sort(edited.begin(), edited.end());
  EXPECT_EQ(edited, (std::vector<std::string>{"a.mgf:1", "b.mgf:1", "mixed.mgf:1", "wood.mgf:0"}))
      << "own.mgf's material, and mixed.mgf's own after its redefinition, keep their name";
  fs::remove_all(dir);
}

// A new name that another scene the rename edits already defines or uses is refused: that scene's
// uses of the old name would bind to its own (found by review).
TEST(Workspace, RenameRefusesANameAnotherSceneTakes) {
  const fs::path dir = fs::temp_directory_path() / ("mgfls_taken_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
  };
  const auto uri = [&](const std::string& name) {
    return analysis::path_to_uri((dir / name).string());
  };
  write("lib.mgf", "m paint =\n\trd .5\n");
  write("a.mgf", "i lib.mgf\nm paint\n");
  for (const char* z :
       {"i lib.mgf\nm coat =\n\trd .9\nm paint\n", "i lib.mgf\nm coat\nm paint\n"}) {
    write("z.mgf", z);
    TestClient c;
    c.initialize(Json::object(), nullptr, analysis::path_to_uri(dir.string()));
    c.open(uri("lib.mgf"), "m paint =\n\trd .5\n");
    c.flush();
    const Json r = c.request("textDocument/rename", {{"textDocument", {{"uri", uri("lib.mgf")}}},
                                                     {"position", {{"line", 0}, {"character", 2}}},
                                                     {"newName", "coat"}});
    ASSERT_TRUE(r.contains("error")) << z << ": " << r.dump();
    EXPECT_NE(r["error"]["message"].get<std::string>().find("already exists"), std::string::npos);
    // A name free everywhere is still renamed in every scene.
    const Json ok = c.request("textDocument/rename", {{"textDocument", {{"uri", uri("lib.mgf")}}},
                                                      {"position", {{"line", 0}, {"character", 2}}},
                                                      {"newName", "lacquer"}});
    ASSERT_TRUE(ok.contains("result")) << ok.dump();
    EXPECT_TRUE(ok["result"]["changes"].contains(uri("z.mgf"))) << ok.dump();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mgf::lsp::test
