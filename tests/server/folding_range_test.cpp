// textDocument/foldingRange through the whole server: which blocks fold, from which line to
// which, and the client's limit.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "grammar/entities.hpp"
#include "server/features/definition_body.hpp"
#include "tests/server/lsp_test_client.hpp"

namespace mgf::lsp::test {
namespace {

constexpr const char* kUri = "file:///folds.mgf";

// Each range as "START-END KIND" (0-based lines; no kind: "-").
std::vector<std::string> folds(TestClient& c) {
  const Json r = c.request("textDocument/foldingRange", {{"textDocument", {{"uri", kUri}}}});
  std::vector<std::string> out;
  for (const Json& f : r["result"])
    out.push_back(std::to_string(f["startLine"].get<int>()) + "-" +
                  std::to_string(f["endLine"].get<int>()) + " " + f.value("kind", "-"));
  return out;
}

// What continues a definition's body, for every entity of the table.
TEST(DefinitionBody, TheFieldsOfEachKind) {
  using syntax::Entity;
  const std::set<Entity> vertex{Entity::Point, Entity::Normal};
  const std::set<Entity> color{Entity::Cxy, Entity::Cspec, Entity::Cct, Entity::Cmix};
  std::set<Entity> material{Entity::Sides, Entity::Rd, Entity::Td, Entity::Ed,
                            Entity::Rs,    Entity::Ts, Entity::Ir, Entity::Color};
  material.insert(color.begin(), color.end());
  for (const syntax::EntitySpec& s : syntax::entity_table()) {
    SCOPED_TRACE(std::string(s.keyword));
    EXPECT_EQ(continues_body(Entity::Vertex, s.entity), vertex.count(s.entity) > 0);
    EXPECT_EQ(continues_body(Entity::Color, s.entity), color.count(s.entity) > 0);
    EXPECT_EQ(continues_body(Entity::Material, s.entity), material.count(s.entity) > 0);
    EXPECT_FALSE(continues_body(Entity::Face, s.entity)) << "only definitions have bodies";
  }
}

TEST(FoldingRange, BlocksDefinitionsAndCommentRuns) {
  TestClient c;
  EXPECT_EQ(c.initialize()["capabilities"]["foldingRangeProvider"], true);
  c.open(kUri,
         "# A room.\n"      // 0  comment run 0-1
         "# Two lines.\n"   // 1
         "m wall =\n"       // 2  definition 2-7
         "\tc\n"            // 3
         "\t\tcxy .3 .3\n"  // 4
         "\trd .5\n"        // 5
         "\n"               // 6  (a blank line does not end the body)
         "\tsides 1\n"      // 7
         "o room\n"         // 8  object 8-16 (its close, line 17, stays in view)
         "\txf -t 1 0 0\n"  // 9  transform 9-14
         "\t\tv a =\n"      // 10 definition 10-12
         "\t\t\tp 0 0 0\n"  // 11
         "\t\t\tn 0 0 1\n"  // 12
         "\t\tsph a 1\n"    // 13
         "\t\tsph a 2\n"    // 14
         "\txf\n"           // 15
         "\tsph a 3\n"      // 16
         "o\n"              // 17
         "c red =\n"        // 18 one line: nothing to fold
         "m x =\n"          // 19 ends red's body (another definition)
         "\trd .1\n"        // 20
         "xf\n"             // 21 a close without an opening
         "o lone\n");       // 22 never closed
  c.flush();
  EXPECT_EQ(folds(c), (std::vector<std::string>{"0-1 comment", "2-7 -", "8-16 region",
                                                "9-14 region", "10-12 -", "19-20 -"}));
}

TEST(FoldingRange, FollowsTheTextWithoutWaitingForAnAnalysis) {
  TestClient c;
  c.initialize();
  c.open(kUri, "o a\nsph x 1\nsph y 1\no\n");
  // No flush: the request is answered from the text as it is now.
  EXPECT_EQ(folds(c), (std::vector<std::string>{"0-2 region"}));
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                                      {"contentChanges", {{{"text", "o a\nsph x 1\no\n"}}}}});
  EXPECT_EQ(folds(c), (std::vector<std::string>{"0-1 region"}));
  c.notify("textDocument/didChange", {{"textDocument", {{"uri", kUri}, {"version", 3}}},
                                      {"contentChanges", {{{"text", "o a\no\n"}}}}});
  EXPECT_EQ(folds(c), (std::vector<std::string>{})) << "an empty block has nothing to hide";
}

TEST(FoldingRange, TheClientsLimitIsKept) {
  TestClient c;
  c.initialize(Json::parse(R"({"textDocument":{"foldingRange":{"rangeLimit":2}}})"));
  std::string text;
  for (int i = 0; i < 10; ++i) text += "v v" + std::to_string(i) + " =\n\tp 0 0 0\n";
  c.open(kUri, text);
  EXPECT_EQ(folds(c), (std::vector<std::string>{"0-1 -", "2-3 -"}));
  const Json missing =
      c.request("textDocument/foldingRange", {{"textDocument", {{"uri", "file:///none.mgf"}}}});
  EXPECT_TRUE(missing.contains("error")) << "a document that is not open";
}

}  // namespace
}  // namespace mgf::lsp::test
