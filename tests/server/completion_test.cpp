// Transcript tests of completion and signature help: what is offered where, the ranges the
// items replace, names visible at a line (and only there), paths, suppression comments, long
// lists, a document analysed through its includer, and the signature of the line being typed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "server/analysis/analysis.hpp"
#include "tests/server/lsp_test_client.hpp"

namespace mgf::lsp::test {
namespace {

namespace fs = std::filesystem;

class Completion : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mgfls_completion_" + std::to_string(::getpid()));
    fs::create_directories(dir_ / "sub");
    for (const char* f : {"walls.mgf", "lamp.ies", "notes.txt", "sub/chair.mgf", ".hidden.mgf"})
      std::ofstream(dir_ / f) << "# " << f << "\n";
    uri_ = analysis::path_to_uri((dir_ / "scene.mgf").string());
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The client with `text` open; `snippets`: the client takes snippet items.
  void open(TestClient& c, const std::string& text, bool snippets = false) {
    Json caps = Json::object();
    if (snippets)
      caps = Json::parse(R"({"textDocument":{"completion":{"completionItem":{
                 "snippetSupport":true,"documentationFormat":["markdown"]}}}})");
    c.initialize(caps);
    c.open(uri_, text);
    c.flush();
  }
  Json complete(TestClient& c, std::uint32_t line, std::uint32_t character) {
    const Json r = c.request("textDocument/completion",
                             {{"textDocument", {{"uri", uri_}}},
                              {"position", {{"line", line}, {"character", character}}}});
    EXPECT_FALSE(r.contains("error")) << r.dump();
    return r["result"];
  }
  static std::vector<std::string> labels(const Json& result) {
    std::vector<std::string> out;
    for (const Json& item : result["items"]) out.push_back(item["label"]);
    return out;
  }
  static const Json* item(const Json& result, const std::string& label) {
    for (const Json& i : result["items"])
      if (i["label"] == label) return &i;
    return nullptr;
  }

  fs::path dir_;
  std::string uri_;
};

TEST_F(Completion, CapabilitiesAreAdvertised) {
  TestClient c;
  const Json caps = c.initialize()["capabilities"];
  EXPECT_EQ(caps["completionProvider"]["resolveProvider"], false);
  EXPECT_EQ(caps["signatureHelpProvider"]["triggerCharacters"], Json::array({" "}));
}

TEST_F(Completion, KeywordsStartALine) {
  TestClient c;
  open(c, "sp\n\nf a b c\n", true);
  const Json r = complete(c, 0, 2);
  EXPECT_EQ(r["isIncomplete"], false);
  const std::vector<std::string> got = labels(r);
  EXPECT_EQ(got.size(), 28u);  // every entity but the comment
  for (const char* k : {"c", "cxy", "m", "rd", "v", "p", "n", "f", "fh", "sph", "xf", "i", "ies"})
    EXPECT_NE(std::find(got.begin(), got.end(), k), got.end()) << k;
  const Json* sph = item(r, "sph");
  ASSERT_NE(sph, nullptr);
  EXPECT_EQ((*sph)["kind"], 14);
  EXPECT_EQ((*sph)["detail"], "sph vc radius");
  EXPECT_EQ((*sph)["insertTextFormat"], 2);
  EXPECT_EQ((*sph)["textEdit"]["newText"], "sph ${1:vc} ${2:radius}");
  EXPECT_EQ((*sph)["textEdit"]["range"], range(0, 0, 0, 2)) << "replaces what was typed";
  EXPECT_EQ((*sph)["documentation"]["kind"], "markdown");
  // An empty line gets keywords too; a keyword already followed by arguments gets no
  // placeholders (they would repeat the arguments).
  EXPECT_EQ(labels(complete(c, 1, 0)).size(), 28u);
  const Json on_f = complete(c, 2, 1);
  const Json* f = item(on_f, "f");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ((*f)["textEdit"]["newText"], "f");
  EXPECT_FALSE(f->contains("insertTextFormat"));
}

TEST_F(Completion, WithoutSnippetsKeywordsArePlain) {
  TestClient c;
  open(c, "\n");
  const Json r = complete(c, 0, 0);
  const Json* cone = item(r, "cone");
  ASSERT_NE(cone, nullptr);
  EXPECT_EQ((*cone)["textEdit"]["newText"], "cone");
  EXPECT_EQ((*cone)["documentation"]["kind"], "plaintext");
}

TEST_F(Completion, VerticesVisibleAtTheLineNearestFirst) {
  TestClient c;
  const std::string text =
      "v a =\n\tp 0 0 0\n\tn 0 0 1\n"  // 0-2
      "v b =\n\tp 1 0 0\n"             // 3-4
      "f a b \n"                       // 5
      "v later =\n\tp 9 9 9\n"         // 6-7
      "sph b 1\n";                     // 8
  open(c, text);
  const Json r = complete(c, 5, 6);
  EXPECT_EQ(labels(r), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(r["items"][0]["detail"], "vertex p 1 0 0 · line 4");
  EXPECT_EQ(r["items"][1]["detail"], "vertex p 0 0 0 · n 0 0 1 · line 1");
  EXPECT_EQ(r["items"][0]["kind"], 6);
  EXPECT_EQ(r["items"][0]["textEdit"]["range"], range(5, 6, 5, 6));
  // In a word: the range covers the typed part; the vertex defined after it is visible below,
  // and the name typed in full comes first.
  const Json in_word = complete(c, 8, 5);
  EXPECT_EQ(labels(in_word), (std::vector<std::string>{"b", "later", "a"}));
  EXPECT_EQ(in_word["items"][0]["textEdit"]["range"], range(8, 4, 8, 5));
  // The radius of a sphere is a number, not a name.
  EXPECT_TRUE(complete(c, 8, 7)["items"].empty());
}

TEST_F(Completion, ColoursMaterialsTemplatesAndEquals) {
  TestClient c;
  const std::string text =
      "c red =\n\tcxy .64 .33\n"  // 0-1
      "c warm =\n\tcct 3000\n"    // 2-3
      "c mix =\n\tcmix 1 \n"      // 4-5
      "m paint =\n\tc \n"         // 6-7
      "\trd .5\n"                 // 8
      "m shiny = \n"              // 9
      "m \n"                      // 10
      "c red \n";                 // 11
  open(c, text);
  // A cmix operand: the colours made above, the nearest first (`mix` too: its version exists
  // from line 5 on), with a swatch.
  const Json cmix = complete(c, 5, 8);
  EXPECT_EQ(labels(cmix), (std::vector<std::string>{"mix", "warm", "red"}));
  const Json* red = item(cmix, "red");
  ASSERT_NE(red, nullptr);
  EXPECT_EQ((*red)["kind"], 16);
  EXPECT_EQ((*red)["detail"], "colour cxy 0.64 0.33 · line 1");
  EXPECT_EQ((*red)["documentation"].get<std::string>().size(), 7u);
  EXPECT_TRUE((*red)["documentation"].get<std::string>().starts_with("#"));
  // The weight before it is a number.
  EXPECT_TRUE(complete(c, 5, 6)["items"].empty());
  EXPECT_EQ(labels(complete(c, 7, 3)), (std::vector<std::string>{"mix", "warm", "red"}));
  const Json tmpl = complete(c, 9, 10);
  EXPECT_EQ(labels(tmpl), (std::vector<std::string>{"paint"}));
  EXPECT_EQ(tmpl["items"][0]["detail"], "material rd 0.5 td 0 rs 0 ts 0 · line 7");
  EXPECT_EQ(labels(complete(c, 10, 2)), (std::vector<std::string>{"shiny", "paint"}));
  TestClient lit;
  open(lit, "m lamp =\n\ted 100\nm \n");
  EXPECT_EQ(complete(lit, 2, 2)["items"][0]["detail"],
            "material rd 0 td 0 rs 0 ts 0 ed 100 · line 1")
      << "an emitter's detail says so";
  EXPECT_EQ(labels(complete(c, 11, 6)), (std::vector<std::string>{"="}));
}

// Each name's value is the one at the cursor: a vertex, material or colour changed further down
// (after a selection) shows what it holds at the cursor's line.
TEST_F(Completion, ValuesAreThoseAtTheCursor) {
  TestClient c;
  open(c,
       "v a =\n\tp 0 0 0\nm paint =\n\trd .5\nc red =\n\tcxy .6 .3\n"  // 0-5
       "f \nm \nc \n"                                                  // 6-8
       "v a\n\tp 9 9 9\nm paint\n\trd .1\nc red\n\tcxy .2 .2\n"        // 9-14
       "f \n");                                                        // 15
  EXPECT_EQ((*item(complete(c, 6, 2), "a"))["detail"], "vertex p 0 0 0 · line 1");
  EXPECT_EQ((*item(complete(c, 7, 2), "paint"))["detail"],
            "material rd 0.5 td 0 rs 0 ts 0 · line 3");
  EXPECT_EQ((*item(complete(c, 8, 2), "red"))["detail"], "colour cxy 0.6 0.3 · line 5");
  EXPECT_EQ((*item(complete(c, 15, 2), "a"))["detail"], "vertex p 9 9 9 · line 1");
  // Not for a scene too large to replay at each keystroke, its includes counted: the value as
  // finally set.
  {
    std::ofstream big(dir_ / "big.mgf");
    for (int i = 0; i < 40000; ++i) big << "# a comment line that only adds bytes to the scene\n";
  }
  TestClient large;
  open(large, "v a =\n\tp 0 0 0\ni big.mgf\nf \nv a\n\tp 9 9 9\n");
  EXPECT_EQ((*item(complete(large, 3, 2), "a"))["detail"], "vertex p 9 9 9 · line 1");
}

TEST_F(Completion, TransformOptions) {
  TestClient c;
  open(c, "xf \nxf -t 1 \nxf -t 1 2 3 \nies lamp.ies \ni walls.mgf -s 2 \n", true);
  const std::vector<std::string> options = labels(complete(c, 0, 3));
  EXPECT_EQ(options.size(), 10u) << "every option but -m";
  EXPECT_EQ(std::count(options.begin(), options.end(), "-m"), 0);
  const Json xf = complete(c, 0, 3);
  const Json* t = item(xf, "-t");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ((*t)["textEdit"]["newText"], "-t ${1:dx} ${2:dy} ${3:dz}");
  EXPECT_TRUE(complete(c, 1, 8)["items"].empty()) << "an operand";
  EXPECT_EQ(labels(complete(c, 2, 12)).size(), 10u);
  const std::vector<std::string> ies = labels(complete(c, 3, 13));
  EXPECT_EQ(std::count(ies.begin(), ies.end(), "-m"), 1) << "-m may come first on ies";
  EXPECT_EQ(labels(complete(c, 4, 17)).size(), 10u);
}

TEST_F(Completion, PathsRelativeToTheDocument) {
  TestClient c;
  std::ofstream(dir_ / "scene.mgf") << "i \nies \ni sub/ \n";  // the document itself, saved
  open(c, "i \nies \ni sub/ \n");
  EXPECT_EQ(labels(complete(c, 0, 2)), (std::vector<std::string>{"sub/", "walls.mgf"}))
      << "not the document itself";
  EXPECT_EQ(labels(complete(c, 1, 4)), (std::vector<std::string>{"lamp.ies", "sub/"}));
  const Json sub = complete(c, 2, 6);
  EXPECT_EQ(labels(sub), (std::vector<std::string>{"chair.mgf"}));
  EXPECT_EQ(sub["items"][0]["textEdit"]["newText"], "sub/chair.mgf");
  EXPECT_EQ(sub["items"][0]["textEdit"]["range"], range(2, 2, 2, 6));
  EXPECT_EQ(sub["items"][0]["kind"], 17);
}

// Kinds beyond LSP's first version (1 to 18) go only to clients that list them: a folder is a
// Folder (19) and `=` an Operator (24) there, a File and Text to the others (found by review).
TEST_F(Completion, KindsFromTheClientsValueSet) {
  std::ofstream(dir_ / "scene.mgf") << "i \nc red \n";
  for (const bool listed : {false, true}) {
    TestClient c;
    Json caps = Json::object();
    if (listed) {
      caps["textDocument"]["completion"]["completionItemKind"]["valueSet"] = Json::array();
      for (int k = 1; k <= 25; ++k)
        caps["textDocument"]["completion"]["completionItemKind"]["valueSet"].push_back(k);
    }
    c.initialize(caps);
    c.open(uri_, "i \nc red \n");
    c.flush();
    const Json paths = complete(c, 0, 2);
    const Json* folder = item(paths, "sub/");
    ASSERT_NE(folder, nullptr);
    EXPECT_EQ((*folder)["kind"], listed ? 19 : 17);
    const Json equals = complete(c, 1, 6);
    ASSERT_EQ(labels(equals), (std::vector<std::string>{"="}));
    EXPECT_EQ(equals["items"][0]["kind"], listed ? 24 : 1);
  }
}

TEST_F(Completion, SuppressionComments) {
  TestClient c;
  open(c,
       "# \n# mgflint: \n# mgflint: disable-next-line unused-\n# mgflint: disable MGF101,\n"
       "# mgflint: disable-next-line MGF101 -- because \n");
  EXPECT_EQ(labels(complete(c, 0, 2)), (std::vector<std::string>{"mgflint:"}));
  EXPECT_EQ(labels(complete(c, 1, 11)),
            (std::vector<std::string>{"disable-next-line", "disable", "enable", "disable-file"}));
  const Json rules = complete(c, 2, 36);
  EXPECT_GT(rules["items"].size(), 30u);
  const Json* unused = item(rules, "unused-suppression");
  ASSERT_NE(unused, nullptr);
  EXPECT_TRUE((*unused)["detail"].get<std::string>().starts_with("MGF"));
  EXPECT_EQ((*unused)["textEdit"]["range"], range(2, 29, 2, 36));
  // In a list, the part after the last comma is replaced.
  EXPECT_EQ(complete(c, 3, 26)["items"][0]["textEdit"]["range"], range(3, 26, 3, 26));
  // The reason after `--` is free text (found by review: every rule was offered there).
  const Json reason = complete(c, 4, 45);
  EXPECT_TRUE(reason.is_null() || reason["items"].empty()) << reason.dump();
}

TEST_F(Completion, LongListsAreFilteredByThePrefixAndIncomplete) {
  TestClient c;
  std::string text;
  for (int i = 0; i < 700; ++i)
    text += "v v" + std::to_string(i) + " =\n\tp 0 0 " + std::to_string(i) + "\n";
  text += "f v69";
  open(c, text);
  const Json r = complete(c, 1400, 5);
  EXPECT_EQ(r["isIncomplete"], true);
  std::set<std::string> got;
  for (const Json& i : r["items"]) got.insert(i["label"].get<std::string>());
  EXPECT_EQ(got, (std::set<std::string>{"v69", "v690", "v691", "v692", "v693", "v694", "v695",
                                        "v696", "v697", "v698", "v699"}));
  EXPECT_EQ(r["items"][0]["label"], "v69") << "the name typed in full first";
  EXPECT_EQ(r["items"][1]["label"], "v699") << "then the nearest definition";
}

TEST_F(Completion, ADocumentSeenThroughItsIncluder) {
  // part.mgf uses the vertices main.mgf defines before including it.
  std::ofstream(dir_ / "main.mgf") << "v a =\n\tp 0 0 0\nv b =\n\tp 1 0 0\ni part.mgf\nv z =\n";
  const std::string part = "v c =\n\tp 0 1 0\nf a b \n";
  std::ofstream(dir_ / "part.mgf") << part;
  TestClient c;
  c.initialize(Json::object(), nullptr, analysis::path_to_uri(dir_.string()));
  const std::string part_uri = analysis::path_to_uri((dir_ / "part.mgf").string());
  c.open(part_uri, part);
  c.flush();
  const Json r = c.request("textDocument/completion",
                           {{"textDocument", {{"uri", part_uri}}},
                            {"position", {{"line", 2}, {"character", 6}}}})["result"];
  std::vector<std::string> got = labels(r);
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, (std::vector<std::string>{"a", "b", "c"}));
}

TEST_F(Completion, NothingInNumbersAndComments) {
  TestClient c;
  open(c, "v a =\n\tp 0 0 \n# a comment about f \nzz \n");
  EXPECT_TRUE(complete(c, 1, 7)["items"].empty());
  EXPECT_TRUE(complete(c, 2, 20)["items"].empty());
  EXPECT_TRUE(complete(c, 3, 3)["items"].empty()) << "an unknown keyword's arguments";
  EXPECT_EQ(c.request("textDocument/completion",
                      {{"textDocument", {{"uri", "file:///not/open.mgf"}}},
                       {"position", {{"line", 0}, {"character", 0}}}})["error"]["code"],
            -32602);
}

class SignatureHelp : public Completion {
 protected:
  Json help(TestClient& c, std::uint32_t line, std::uint32_t character) {
    return c.request("textDocument/signatureHelp",
                     {{"textDocument", {{"uri", uri_}}},
                      {"position", {{"line", line}, {"character", character}}}})["result"];
  }
  static std::string active_label(const Json& h) {
    const Json& sig = h["signatures"][0];
    const std::size_t k = h["activeParameter"];
    if (k >= sig["parameters"].size()) return "";
    const Json& l = sig["parameters"][k]["label"];
    if (l.is_string()) return l;
    return sig["label"].get<std::string>().substr(
        l[0], l[1].get<std::size_t>() - l[0].get<std::size_t>());
  }
};

// Parameter labels are offsets into the signature's label only for a client that reads them
// (labelOffsetSupport, LSP 3.14); others get the text (found by review).
TEST_F(SignatureHelp, LabelOffsetsOnlyForClientsThatReadThem) {
  for (const bool offsets : {false, true}) {
    TestClient c;
    c.initialize(offsets ? Json::parse(R"({"textDocument":{"signatureHelp":{"signatureInformation":
                               {"parameterInformation":{"labelOffsetSupport":true}}}}})")
                         : Json::object());
    c.open(uri_, "cone a 1 \n");
    c.flush();
    const Json params = help(c, 0, 9)["signatures"][0]["parameters"];
    ASSERT_EQ(params.size(), 4u) << params.dump();
    if (offsets)
      EXPECT_EQ(params[2]["label"], Json::parse("[13, 15]"));  // in "cone v1 rad1 v2 rad2"
    else
      EXPECT_EQ(params[2]["label"], "v2");
  }
}

// On an ies line's `-m`, the multiplier is the active parameter; `-m` elsewhere (on `i`, on
// `xf`, later on an ies line) is no option, so it gets no option signature (found by review).
TEST_F(SignatureHelp, TheMultiplierOnlyWhereItMayStand) {
  TestClient c;
  open(c, "ies lamp.ies -m 2 -t 1 0 0\ni x.mgf -m 2\nxf -m 2\nies lamp.ies -t 1 0 0 -m 2\n");
  Json h = help(c, 0, 14);  // just after `-m`
  EXPECT_EQ(h["signatures"][0]["label"], "ies pathname [-m f] [xform]");
  EXPECT_EQ(active_label(h), "[-m f]");
  EXPECT_EQ(active_label(help(c, 0, 13)), "[-m f]");  // on it
  EXPECT_EQ(help(c, 0, 16)["signatures"][0]["label"], "-m factor");
  EXPECT_EQ(help(c, 0, 21)["signatures"][0]["label"], "-t dx dy dz");
  h = help(c, 1, 11);
  EXPECT_EQ(h["signatures"][0]["label"], "i pathname [xform]") << h.dump();
  h = help(c, 2, 6);
  EXPECT_EQ(h["signatures"][0]["label"], "xf [xform]") << h.dump();
  h = help(c, 3, 25);
  EXPECT_EQ(h["signatures"][0]["label"], "ies pathname [-m f] [xform]") << h.dump();
  EXPECT_EQ(active_label(h), "[xform]");
}

TEST_F(SignatureHelp, TheLineAsTyped) {
  TestClient c;
  open(c,
       "cone a 1 \nf a b c d\nc red = \nxf -t 1 \nies lamp.ies -m \nfh a b c - d \n# f a\n"
       "sph a 1 2\n");
  Json h = help(c, 0, 9);
  EXPECT_EQ(h["signatures"][0]["label"], "cone v1 rad1 v2 rad2");
  EXPECT_EQ(active_label(h), "v2");
  EXPECT_EQ(h["signatures"][0]["parameters"][2]["documentation"]["value"].is_string(), true);
  h = help(c, 1, 9);
  EXPECT_EQ(h["signatures"][0]["label"], "f v1 v2 v3 v4");
  EXPECT_EQ(active_label(h), "v4");
  h = help(c, 2, 8);
  EXPECT_EQ(h["signatures"][0]["label"], "c id = template");
  EXPECT_EQ(active_label(h), "template");
  h = help(c, 3, 8);
  EXPECT_EQ(h["signatures"][0]["label"], "-t dx dy dz");
  EXPECT_EQ(active_label(h), "dy");
  h = help(c, 4, 16);
  EXPECT_EQ(h["signatures"][0]["label"], "-m factor");
  EXPECT_EQ(active_label(h), "factor");
  h = help(c, 5, 13);
  EXPECT_EQ(active_label(h), "h2");
  h = help(c, 5, 10);  // on the `-`: the separator that starts a hole, as hover says
  EXPECT_EQ(h["signatures"][0]["label"], "fh v1 v2 v3 - ...");
  EXPECT_EQ(active_label(h), "-");
  EXPECT_TRUE(help(c, 6, 5).is_null());
  EXPECT_TRUE(help(c, 0, 0).is_null()) << "the keyword itself";
  EXPECT_TRUE(help(c, 7, 9).is_null()) << "a surplus argument has no parameter";
}

}  // namespace
}  // namespace mgf::lsp::test
