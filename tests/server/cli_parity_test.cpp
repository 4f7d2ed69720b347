// ARCHITECTURE invariant 2, "one engine": for every bundled example and every corpus scene the
// server publishes exactly the findings `mgflint --format=gcc` prints (same lines, byte columns,
// severities, messages and codes). It guards the seam: when the context model replaces the body
// of analysis::analyze(), the CLI must follow, and this test says so if it does not.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/server/lsp_test_client.hpp"
#include "tests/support/diagnostics_matchers.hpp"

namespace mgf::lsp::test {
namespace {

namespace fs = std::filesystem;

// mgflint's findings for `path`, without the file name: "LINE:COL: SEVERITY: MESSAGE [CODE]".
std::vector<std::string> cli_findings(const std::string& path) {
  const std::string command =
      std::string("'") + MGFLINT_PATH + "' --format=gcc '" + path + "' 2>/dev/null";
  std::vector<std::string> out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "cannot run " << command;
    return out;
  }
  std::string all;
  char buffer[4096];
  for (std::size_t n; (n = fread(buffer, 1, sizeof buffer, pipe)) > 0;) all.append(buffer, n);
  pclose(pipe);
  // mgflint names an input without `.` and `dir/..` steps, as it names included files.
  const std::string shown = fs::path(path).lexically_normal().string();
  std::istringstream lines(all);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind(shown + ":", 0) == 0) out.push_back(line.substr(shown.size() + 1));
  return out;
}

std::vector<std::string> server_findings(const std::string& path) {
  TestClient c;
  // As editors do: related locations travel separately, so messages are the CLI's exactly.
  c.initialize(Json::parse(R"({"general":{"positionEncodings":["utf-8"]},
      "textDocument":{"publishDiagnostics":{"relatedInformation":true}}})"));
  const std::string uri = "file://" + path;
  c.open(uri, mgf::test::read_file(path));
  c.flush();
  std::vector<std::string> out;
  static const char* kSeverity[] = {"", "error", "warning", "note", "note"};
  const Json published = c.last_diagnostics(uri);  // a named copy: the loop below refers into it
  for (const Json& d : published["diagnostics"])
    out.push_back(std::to_string(d["range"]["start"]["line"].get<int>() + 1) + ":" +
                  std::to_string(d["range"]["start"]["character"].get<int>() + 1) + ": " +
                  kSeverity[d["severity"].get<int>()] + ": " + d["message"].get<std::string>() +
                  " [" + d["code"].get<std::string>() + "]");
  return out;
}

TEST(CliParity, ServerAndMgflintAgreeOnEveryExampleAndCorpusFile) {
  std::vector<std::string> files;
  for (const char* dir : {MGF_SOURCE_DIR "/tests/examples", MGF_CORPUS_DIR})
    if (fs::is_directory(dir))
      for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() == ".mgf")
          files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 7u) << "the examples at least";
  std::size_t findings = 0;
  for (const std::string& f : files) {
    const auto cli = cli_findings(f);
    EXPECT_EQ(server_findings(f), cli) << f;
    findings += cli.size();
  }
  EXPECT_GT(findings, 0u)
      << "the broken examples must produce findings, or the comparison is empty";
  std::printf("compared %zu files, %zu findings\n", files.size(), findings);
}

}  // namespace
}  // namespace mgf::lsp::test
