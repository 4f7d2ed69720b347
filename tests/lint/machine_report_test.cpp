// The JSON and SARIF reports, GitHub annotations and statistics, asserted on their structure.
#include "lint/machine_report.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "grammar/model/file_source.hpp"
#include "grammar/model/model.hpp"
#include "lint/model_dump.hpp"
#include "lint/report.hpp"

namespace mgf::lint {
namespace {

using nlohmann::json;

struct Sample {
  std::vector<ReportedFile> files;
  std::vector<std::string> checked{"a.mgf", "dir/é b.mgf"};
  std::vector<std::string> errors;
  std::string text = "# \xc3\xa9\xf0\x9f\x98\x80 Sph\n";

  Sample() {
    Diagnostic d =
        make_diagnostic(RuleId::UnknownEntity, {{0, 9, 9}, {0, 12, 12}}, "unknown `Sph`");
    d.related.push_back({"", {{0, 0, 0}, {0, 1, 1}}, "here"});
    d.fix.push_back({{{0, 9, 9}, {0, 10, 10}}, "s"});
    files.push_back({"dir/é b.mgf", text, {d}});
    files[0].diagnostics.push_back(
        make_diagnostic(RuleId::WrongArgumentCount, {{0, 0, 0}, {0, 1, 1}}, "x"));
  }
  MachineReportInput input(bool statistics = false) {
    return {&files, &checked, &errors, statistics, "/work/proj"};
  }
};

TEST(JsonReport, VersionedShape) {
  Sample s;
  const json j = json::parse(render_json(s.input(true)));
  EXPECT_EQ(j["version"], kJsonReportVersion);
  EXPECT_EQ(j["tool"]["name"], "mgflint");
  EXPECT_EQ(j["files_checked"].size(), 2u);
  ASSERT_EQ(j["diagnostics"].size(), 2u);
  const json& d = j["diagnostics"][0];
  EXPECT_EQ(d["file"], "dir/é b.mgf");
  EXPECT_EQ(d["code"], "MGF101");
  EXPECT_EQ(d["name"], "unknown-entity");
  EXPECT_EQ(d["family"], "syntax");
  EXPECT_EQ(d["severity"], "warning");
  EXPECT_EQ(d["start"], (json{{"line", 1}, {"column", 10}, {"offset", 9}}));
  EXPECT_EQ(d["end"]["column"], 13);
  EXPECT_EQ(d["related"][0]["file"], "dir/é b.mgf");
  EXPECT_EQ(d["fix"]["edits"][0]["text"], "s");
  EXPECT_TRUE(j["diagnostics"][1]["fix"].is_null());
  EXPECT_EQ(j["summary"]["errors"], 1);
  EXPECT_EQ(j["summary"]["warnings"], 1);
  EXPECT_EQ(j["statistics"].size(), 2u);
  EXPECT_FALSE(json::parse(render_json(s.input(false))).contains("statistics"));
}

TEST(JsonReport, InvalidUtf8InMessagesStillGivesValidJson) {
  Sample s;
  s.files[0].diagnostics[0].message = "bad \xff byte";
  const json j = json::parse(render_json(s.input()));
  EXPECT_EQ(j["diagnostics"][0]["message"], "bad \xef\xbf\xbd byte");
}

// A summary past its rule's cap carries the edits of every finding it counts: written one by
// one, not as one document (tens of gigabytes for millions), byte for byte as the document
// would have been written, at every count around where that starts, with text to escape.
TEST(JsonReport, LongFixesAreWrittenAsTheDocumentWouldBe) {
  for (const std::size_t n : {1u, 64u, 65u, 300u}) {
    Sample s;
    std::vector<TextEdit>& fix = s.files[0].diagnostics[0].fix;
    fix.clear();
    for (std::uint32_t i = 0; i < n; ++i)
      fix.push_back({{{i, 1, 3 * i + 1}, {i, 1, 3 * i + 1}}, i % 3 == 0 ? "\"\n\\" : " "});
    s.files[0].diagnostics[1].fix = fix;  // two long arrays in one report
    s.files[0].diagnostics[1].message = "bad \xff byte";
    // (Text that looks like a placeholder is text.)
    s.files[0].diagnostics[0].message = "\"\x01\x01-0\x01\" \x01array 0\x01";
    s.files[0].path = "\x01-1\x01";
    for (const bool sarif : {false, true}) {
      const std::string out = sarif ? render_sarif(s.input(true)) : render_json(s.input(true));
      const nlohmann::ordered_json j = nlohmann::ordered_json::parse(out);
      EXPECT_EQ(j.dump(2) + "\n", out) << n << (sarif ? " sarif" : " json");
      const auto& edits =
          sarif ? j["runs"][0]["results"][1]["fixes"][0]["artifactChanges"][0]["replacements"]
                : j["diagnostics"][1]["fix"]["edits"];
      ASSERT_EQ(edits.size(), n);
      EXPECT_EQ(sarif ? edits[n - 1]["insertedContent"]["text"] : edits[n - 1]["text"],
                (n - 1) % 3 == 0 ? "\"\n\\" : " ");
    }
  }
}

// The model dump writes its names, transforms and surfaces one by one as well: the same text.
TEST(ModelDump, LongListsAreWrittenAsTheDocumentWouldBe) {
  for (const int n : {3, 64, 65, 200}) {
    std::string text = "c red =\n\tcxy .6 .3\n";
    for (int i = 0; i < n; ++i)
      text += fmt::format("xf -t {} 0 0\nv v{} =\n\tp {} 0 0\nsph v{} 1\nxf\n", i, i, i, i);
    model::MemoryFileSource none;
    model::Options o;
    o.record_surfaces = true;
    const model::Model m = model::analyze("scene.mgf", text, none, o);
    const std::string out = dump_model(m);
    const nlohmann::ordered_json j = nlohmann::ordered_json::parse(out);
    EXPECT_EQ(j.dump(2) + "\n", out) << n;
    EXPECT_EQ(j["vertices"].size(), static_cast<std::size_t>(n));
    EXPECT_EQ(j["transforms"].size(), static_cast<std::size_t>(n));
    EXPECT_EQ(j["surfaces"].size(), static_cast<std::size_t>(n));
    EXPECT_EQ(j["colors"].size(), 1u);
    EXPECT_EQ(j["materials"].size(), 0u);
    EXPECT_EQ(j["vertices"][n - 1]["name"], fmt::format("v{}", n - 1));
  }
}

TEST(SarifReport, ToolRulesResultsAndUtf16Columns) {
  Sample s;
  const json j = json::parse(render_sarif(s.input()));
  EXPECT_EQ(j["version"], "2.1.0");
  const json& run = j["runs"][0];
  EXPECT_EQ(run["tool"]["driver"]["name"], "mgflint");
  EXPECT_EQ(run["tool"]["driver"]["rules"].size(), rule_catalog().size());
  EXPECT_EQ(run["tool"]["driver"]["rules"][0]["id"], "MGF101");
  EXPECT_EQ(run["originalUriBaseIds"]["%SRCROOT%"]["uri"], "file:///work/proj/");
  const json& r = run["results"][0];
  EXPECT_EQ(r["ruleId"], "MGF101");
  EXPECT_EQ(r["ruleIndex"], 0);
  EXPECT_EQ(r["level"], "warning");
  const json& loc = r["locations"][0]["physicalLocation"];
  EXPECT_EQ(loc["artifactLocation"]["uri"], "dir/%C3%A9%20b.mgf");
  EXPECT_EQ(loc["artifactLocation"]["uriBaseId"], "%SRCROOT%");
  // Byte column 9 is after "# " (2), é (2 bytes, 1 unit), the emoji (4 bytes, 2 units) and " ".
  EXPECT_EQ(loc["region"]["startColumn"], 7);
  EXPECT_EQ(loc["region"]["endColumn"], 10);
  EXPECT_EQ(r["relatedLocations"][0]["message"]["text"], "here");
  EXPECT_EQ(r["fixes"][0]["artifactChanges"][0]["replacements"][0]["deletedRegion"]["byteOffset"],
            9);
  EXPECT_EQ(run["results"][1]["level"], "error");
  EXPECT_TRUE(run["invocations"][0]["executionSuccessful"]);
}

TEST(SarifReport, ArtifactUris) {
  bool rel = false;
  EXPECT_EQ(artifact_uri("./a/../b c.mgf", "/w", rel), "b%20c.mgf");
  EXPECT_TRUE(rel);
  EXPECT_EQ(artifact_uri("/abs/x.mgf", "/w", rel), "file:///abs/x.mgf");
  EXPECT_FALSE(rel);
  EXPECT_EQ(artifact_uri("../up.mgf", "/w/sub", rel), "file:///w/up.mgf");
  EXPECT_FALSE(rel);
}

TEST(GithubAnnotations, EscapingAndSeverities) {
  Diagnostic d = make_diagnostic(RuleId::UnknownEntity, {{2, 4, 20}, {2, 7, 23}}, "50% a,b:c\nd");
  EXPECT_EQ(github_annotation("dir/a,b.mgf", d),
            "::warning file=dir/a%2Cb.mgf,line=3,col=5,endColumn=7,title=MGF101 "
            "unknown-entity::50%25 a,b:c%0Ad [MGF101]\n");
  d.severity = Severity::Info;
  d.range.end = {4, 1, 40};  // several lines: no columns
  EXPECT_EQ(github_annotation("a.mgf", d),
            "::notice file=a.mgf,line=3,endLine=5,title=MGF101 unknown-entity::50%25 a,b:c%0Ad "
            "[MGF101]\n");
  d.severity = Severity::Error;
  d.range.end = d.range.start;
  EXPECT_EQ(github_annotation("./a.mgf", d).substr(0, 30), "::error file=a.mgf,line=3,col=");
}

TEST(Statistics, CountsPerRuleMostFrequentFirst) {
  Sample s;
  s.files[0].diagnostics.push_back(s.files[0].diagnostics[1]);
  const auto counts = rule_statistics(s.files);
  ASSERT_EQ(counts.size(), 2u);
  EXPECT_EQ(counts[0].rule, RuleId::WrongArgumentCount);
  EXPECT_EQ(counts[0].count, 2u);
  EXPECT_EQ(counts[1].fixable, 1u);
  EXPECT_EQ(statistics_table(counts),
            "      2  MGF102  wrong-argument-count            error\n"
            "      1  MGF101  unknown-entity                  warning  1 fixable\n");
  // A summary past a cap stands for more findings, and its fix fixes them all.
  s.files[0].diagnostics[0].unlisted = 4;
  const auto summed = rule_statistics(s.files);
  ASSERT_EQ(summed.size(), 2u);
  EXPECT_EQ(summed[0].rule, RuleId::UnknownEntity);
  EXPECT_EQ(summed[0].count, 5u);
  EXPECT_EQ(summed[0].fixable, 5u);
  EXPECT_EQ(summed[1].count, 2u);
}

}  // namespace
}  // namespace mgf::lint
