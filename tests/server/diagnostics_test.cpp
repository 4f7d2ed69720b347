#include "server/features/diagnostics.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "lint/disk_file_source.hpp"
#include "server/analysis/includers.hpp"

namespace mgf::lsp {
namespace {

using namespace std::chrono_literals;

TEST(DebouncePolicy, ScalesWithRecentAnalysisTimeWithinBounds) {
  DebouncePolicy p(30ms, 300ms);
  EXPECT_EQ(p.delay(), 30ms) << "no history: the minimum";
  p.record(5ms);
  EXPECT_EQ(p.delay(), 30ms);
  p.record(120ms);
  EXPECT_EQ(p.delay(), 120ms);
  p.record(2s);
  EXPECT_EQ(p.delay(), 300ms) << "capped";
  p.record(10ms);
  p.record(10ms);
  EXPECT_EQ(p.delay(), 300ms) << "the slow run is still among the last three";
  p.record(40ms);
  EXPECT_EQ(p.delay(), 40ms) << "and now it is not";
  p.set_bounds(0ms, 0ms);
  EXPECT_EQ(p.delay(), 0ms);
}

Diagnostic make(RuleId rule, std::uint32_t line, std::uint32_t col, std::string message) {
  Diagnostic d = make_diagnostic(rule, {{line, col, 0}, {line, col + 2, 0}}, std::move(message));
  return d;
}

// The publication is serialised without building a Json value: it must be byte for byte what the
// library writes for the same message, for every field and every kind of character.
TEST(DiagnosticsConversion, DirectSerialisationEqualsTheLibrarys) {
  const std::string nasty = std::string("quote \" backslash \\ tab \t nl \n cr \r bell \a ") +
                            "\x01 \x1f del \x7f \xc3\xa9 bad \xff\xfe end";
  std::vector<PublishDiagnosticsParams> cases;
  cases.push_back({"file:///a.mgf", std::nullopt, {}});
  cases.push_back({"file:///a%20b.mgf", 7, {}});
  LspDiagnostic plain;
  plain.range = {{3, 4}, {3, 9}};
  plain.severity = 2;
  plain.code = "MGF201";
  plain.source = "mgf";
  plain.message = "vertex `v1` is not defined";
  LspDiagnostic full = plain;
  full.severity = 1;
  full.codeDescriptionHref = "https://example.org/rules/MGF201?x=\"1\"";
  full.message = nasty;
  full.relatedInformation = std::vector<DiagnosticRelatedInformation>{
      {"file:///b.mgf", {{0, 0}, {0, 4}}, "also used here"},
      {"file:///c.mgf", {{9, 1}, {9, 2}}, nasty}};
  LspDiagnostic none_related = plain;
  none_related.relatedInformation = std::vector<DiagnosticRelatedInformation>{};
  cases.push_back({"file:///x.mgf", 12, {plain, full, none_related}});
  cases.push_back({nasty, -3, {full}});
  for (const PublishDiagnosticsParams& p : cases) {
    const Json message = {
        {"jsonrpc", "2.0"}, {"method", "textDocument/publishDiagnostics"}, {"params", to_json(p)}};
    EXPECT_EQ(publish_diagnostics_message(p), dump_compact(message)) << p.uri;
  }
}

// Related locations' files, as the publication gives them: a path's `file:` URI.
const std::function<std::string(const std::string&)> kUriOf = [](const std::string& path) {
  return "file://" + path;
};

TEST(DiagnosticsConversion, SeverityCodeSourceAndRanges) {
  std::vector<Diagnostic> in = {make(RuleId::UnknownEntity, 1, 0, "unknown"),
                                make(RuleId::WrongArgumentCount, 2, 4, "count"),
                                make(RuleId::NonAscii, 3, 1, "ascii")};
  in[2].severity = Severity::Hint;
  const auto convert = [](const std::string&, const Range& r) {
    return ClientRange{{r.start.line, r.start.column * 10}, {r.end.line, r.end.column * 10}};
  };
  const auto out = to_lsp_diagnostics(in, "file:///a.mgf", convert, kUriOf, ClientFeatures{}, "");
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].severity, 2);
  EXPECT_EQ(out[0].code, "MGF101");
  EXPECT_EQ(out[0].source, "mgf");
  EXPECT_EQ(out[1].severity, 1);
  EXPECT_EQ(out[1].range, (ClientRange{{2, 40}, {2, 60}}));
  EXPECT_EQ(out[2].severity, 4);
  EXPECT_FALSE(out[0].codeDescriptionHref);
  EXPECT_FALSE(out[0].relatedInformation);
  const Json j = to_json(out[0]);
  EXPECT_FALSE(j.contains("codeDescription")) << "absent, not null";
  EXPECT_FALSE(j.contains("relatedInformation"));
}

TEST(DiagnosticsConversion, RelatedInformationAndCodeDescription) {
  Diagnostic d = make(RuleId::WrongArgumentType, 5, 0, "bad");
  d.related.push_back({"", {{1, 0, 0}, {1, 3, 0}}, "defined here"});
  d.related.push_back({"/work/other.mgf", {{0, 0, 0}, {0, 1, 0}}, "included from here"});
  // Positions are converted in the file of the related location's URI.
  const auto convert = [](const std::string& uri, const Range& r) {
    const std::uint32_t shift = uri == "file:///work/other.mgf" ? 100 : 0;
    return ClientRange{{r.start.line, r.start.column + shift}, {r.end.line, r.end.column + shift}};
  };
  ClientFeatures rich;
  rich.related_information = true;
  rich.code_description = true;
  auto out = to_lsp_diagnostics({d}, "file:///a.mgf", convert, kUriOf, rich,
                                "https://x.org/rules#{code}-{name}");
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].codeDescriptionHref, "https://x.org/rules#MGF103-wrong-argument-type");
  ASSERT_TRUE(out[0].relatedInformation);
  ASSERT_EQ(out[0].relatedInformation->size(), 2u);
  EXPECT_EQ((*out[0].relatedInformation)[0].uri, "file:///a.mgf");
  EXPECT_EQ((*out[0].relatedInformation)[1].uri, "file:///work/other.mgf")
      << "a path as the model names files becomes a URI";
  EXPECT_EQ(to_json(out[0])["relatedInformation"][1]["location"]["range"]["end"]["character"], 101);

  // A client without relatedInformation still gets the explanation, in the message.
  out = to_lsp_diagnostics({d}, "file:///a.mgf", convert, kUriOf, ClientFeatures{},
                           "https://x.org/{code}");
  EXPECT_EQ(out[0].message, "bad\ndefined here\nincluded from here");
  EXPECT_FALSE(out[0].codeDescriptionHref) << "the client did not offer codeDescriptionSupport";
}

}  // namespace
}  // namespace mgf::lsp

namespace mgf::lsp {
namespace {

TEST(UriToPath, FileUrisArePercentDecodedOthersAreNotPaths) {
  EXPECT_EQ(uri_to_path("file:///home/me/scene.mgf"), "/home/me/scene.mgf");
  EXPECT_EQ(uri_to_path("file:///home/me/my%20scene%2Bv2.mgf"), "/home/me/my scene+v2.mgf");
  EXPECT_EQ(uri_to_path("file://localhost/tmp/a.mgf"), "/tmp/a.mgf");
  EXPECT_EQ(uri_to_path("file:///bad%zzescape%4"), "/bad%zzescape%4") << "malformed escapes stay";
  EXPECT_EQ(uri_to_path("file://otherhost/tmp/a.mgf"), "") << "another machine's file";
  EXPECT_EQ(uri_to_path("untitled:Untitled-1"), "");
  EXPECT_EQ(uri_to_path(""), "");
}

// A relative path (what an `untitled:` buffer's includes resolve to) becomes an absolute URI;
// `file://bad8.mgf` names a host (found by review).
TEST(PathToUri, RelativePathsAreMadeAbsolute) {
  EXPECT_EQ(analysis::path_to_uri("/tmp/a b.mgf"), "file:///tmp/a%20b.mgf");
  const std::string cwd = std::filesystem::current_path().string();
  EXPECT_EQ(analysis::path_to_uri("bad8.mgf"), analysis::path_to_uri(cwd + "/bad8.mgf"));
  EXPECT_EQ(uri_to_path(analysis::path_to_uri("sub/../x.mgf")), cwd + "/x.mgf");
}

}  // namespace
}  // namespace mgf::lsp

namespace mgf::lsp::analysis {
namespace {

// What an open buffer includes, found line by line without scanning every line: `i` lines at any
// indentation and after any line end, but not a word `i` that a backslash joins to the line
// before (it is an argument there).
TEST(IncluderIndex, IncludedKeysOfABuffer) {
  const IncluderIndex index;
  const std::string text =
      "i a.mgf\n  i b.mgf\r\nv x =\\\ni c.mgf\r\ti d.mgf\rf p q r\ni a.mgf\nincluded e.mgf\ni";
  const auto key = [](const char* name) { return lint::DiskFileSource::key_for(name); };
  EXPECT_EQ(
      index.included_keys("/scenes/top.mgf", text),
      (std::vector<std::string>{key("/scenes/a.mgf"), key("/scenes/b.mgf"), key("/scenes/d.mgf")}));
  EXPECT_TRUE(index.included_keys("/scenes/top.mgf", "").empty());
}

}  // namespace
}  // namespace mgf::lsp::analysis
