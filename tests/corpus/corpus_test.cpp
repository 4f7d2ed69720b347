// The real-world corpus (../shared/corpus, described by MANIFEST.json): every MGF file goes
// through the syntax layer; the findings must match what the manifest records about each file,
// and the known real problems must be found at their exact lines.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/diagnostics_matchers.hpp"

namespace mgf {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = MGF_CORPUS_DIR;

nlohmann::json manifest() {
  return nlohmann::json::parse(test::read_file((kCorpus / "MANIFEST.json").string()));
}

std::vector<Diagnostic> analyse(const std::string& relative) {
  return test::syntax_diagnostics(test::read_file((kCorpus / relative).string()));
}

class Corpus : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kCorpus / "MANIFEST.json"))
      GTEST_SKIP() << "corpus not found at " << kCorpus << " (set MGF_CORPUS_DIR)";
  }
};

// Per file: CR LF continuations (one finding per continued entity), `#word` comments and unknown
// entities, exactly as many as the manifest's independent scan counted; and no syntax errors,
// because none of the corpus files has one (its real problems are warnings at this level).
TEST_F(Corpus, FindingsMatchTheManifest) {
  std::size_t files = 0;
  for (const auto& entry : manifest()) {
    if (entry["kind"] != "mgf") continue;
    ++files;
    const std::string path = entry["corpus_path"];
    std::map<std::string, int> counts;
    for (const Diagnostic& d : analyse(path)) {
      ++counts[std::string(rule_info(d.rule).code)];
      EXPECT_NE(d.severity, Severity::Error) << path << ": " << d.message;
    }
    const int crlf_continued = entry["crlf"].get<int>() > 0 ? entry["continuations"].get<int>() : 0;
    int unknown = 0;
    for (const auto& [name, n] : entry["unknown"].items()) unknown += n.get<int>();
    EXPECT_EQ(counts["MGF502"], crlf_continued) << path;
    EXPECT_EQ(counts["MGF114"], entry["nospace_comment"].get<int>()) << path;
    EXPECT_EQ(counts["MGF101"], unknown) << path;
    counts.erase("MGF502");
    counts.erase("MGF114");
    counts.erase("MGF101");
    for (const auto& [code, n] : counts)
      ADD_FAILURE() << path << ": unexpected " << n << " x " << code;
  }
  EXPECT_EQ(files, 192u);
}

TEST_F(Corpus, GrazHasThreeStrayPathLines) {
  const auto d = analyse("OscarChavarro__rpkCpp/etc/office1/graz.mgf");
  EXPECT_EQ(test::findings(d),
            (std::vector<std::string>{"MGF101@53320:1", "MGF101@53637:1", "MGF101@53734:1"}));
  for (const Diagnostic& x : d) EXPECT_NE(x.message.find("file path"), std::string::npos);
}

TEST_F(Corpus, LightsMissTheirPKeyword) {
  for (const char* f : {"OscarChavarro__rpkCpp/etc/hospital/rectlight.mgf",
                        "OscarChavarro__rpkCpp/etc/hospital/squarelight.mgf"}) {
    const auto d = analyse(f);
    ASSERT_EQ(test::findings(d), (std::vector<std::string>{"MGF101@4:2"})) << f;
    EXPECT_NE(d[0].message.find("`p 0 0 0`"), std::string::npos) << d[0].message;
  }
}

TEST_F(Corpus, HashWordComments) {
  EXPECT_EQ(test::findings(analyse("OscarChavarro__rpkCpp/etc/hospital/main.mgf")),
            (std::vector<std::string>{"MGF114@971:1"}));
  EXPECT_EQ(test::findings(analyse("akaliutau__phy-engine/scenes/simple.mgf")),
            (std::vector<std::string>{"MGF114@18:1", "MGF114@19:1"}));
}

TEST_F(Corpus, CrlfLibrariesWarnAndTheirLfTwinsAreClean) {
  const auto crlf = analyse("RichardBruce__data/mgf_scenes/dupont.mgf");
  EXPECT_EQ(crlf.size(), 120u);
  for (const Diagnostic& d : crlf) EXPECT_EQ(d.rule, RuleId::CrlfContinuation);
  EXPECT_TRUE(analyse("OscarChavarro__rpkCpp/etc/Materials/dupont.mgf").empty());
}

}  // namespace
}  // namespace mgf
