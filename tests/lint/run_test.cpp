// The engine under configuration, and runs over many inputs: findings in included files,
// per-path overrides, suppressions in shared includes, and output independent of the number of
// threads.
#include "lint/run.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "lint/disk_file_source.hpp"
#include "lint/inputs.hpp"
#include "lint/machine_report.hpp"
#include "tests/lint/lint_fixture.hpp"

namespace mgf::lint {
namespace {

namespace fs = std::filesystem;
using test::Findings;

TEST(Engine, ConfiguredSeveritiesReplaceTheDefaults) {
  model::MemoryFileSource files;
  const Config c = test::config_from(R"({"rules": {"MGF101": "error", "MGF102": "hint"}})");
  const auto l = test::lint(files, "/project/m.mgf", "Sph a 1\np 0 0\n", c);
  ASSERT_EQ(l.findings, (Findings{"MGF101@1:1", "MGF102@2:1"}));
  EXPECT_EQ(l.result.files[0].diagnostics[0].severity, Severity::Error);
  EXPECT_EQ(l.result.files[0].diagnostics[1].severity, Severity::Hint);
}

TEST(Engine, IncludedFilesGetTheirOwnOverridesAndSuppressions) {
  model::MemoryFileSource files;
  files.add("/project/lib/a.mgf", "Sph a 1\n# mgflint: disable-next-line MGF101\nSph a 2\np 0 0\n");
  const Config c =
      test::config_from(R"({"overrides": [{"files": ["lib/*"], "ignore": ["MGF102"]}]})");
  const auto l = test::lint(files, "/project/m.mgf", "i lib/a.mgf\np 0 0\n", c);
  // The include's MGF102 is ignored there, so the include has no errors left to report.
  EXPECT_EQ(l.findings, (Findings{"MGF102@2:1", "/project/lib/a.mgf|MGF101@1:1"}));
  // Without the override it does, and then the include line says so.
  const auto plain =
      test::lint(files, "/project/m.mgf", "i lib/a.mgf\n", default_config("/project"));
  EXPECT_EQ(plain.findings, (Findings{"MGF308@1:3", "/project/lib/a.mgf|MGF101@1:1",
                                      "/project/lib/a.mgf|MGF102@4:1"}));
}

TEST(Engine, NestedIncludesCountTheErrorsTheirFilesReport) {
  // main -> a -> b: b has two errors, one suppressed. a's include line counts the one b reports
  // (its finding names b's first error before a's own include chain).
  model::MemoryFileSource files;
  files.add("/project/b.mgf", "# mgflint: disable-next-line MGF102\nsph\nsph\n");
  files.add("/project/a.mgf", "i b.mgf\n");
  const auto l = test::lint(files, "/project/m.mgf", "i a.mgf\n", default_config("/project"));
  ASSERT_EQ(l.findings,
            (Findings{"MGF308@1:3", "/project/a.mgf|MGF308@1:3", "/project/b.mgf|MGF102@3:1"}));
  const Diagnostic& in_a = l.result.files[1].diagnostics[0];
  EXPECT_EQ(in_a.message, "included file `b.mgf` has 1 error");
  ASSERT_EQ(in_a.related.size(), 2u);
  EXPECT_EQ(in_a.related[0].range.start.line, 2u) << "b's first error it reports";
  EXPECT_EQ(in_a.related[1].message, "included from here");
  EXPECT_EQ(l.result.files[0].diagnostics[0].message, "included file `a.mgf` has 1 error");
}

TEST(Engine, AUseOfAnUndefinedNameHiddenWhereItIsHidesNoOther) {
  // Each use of an undefined name is a finding of its own: one in an included file whose rule is
  // turned off there, or in a preloaded file (whose findings are not shown), leaves the main
  // file's use of the same name reported.
  model::MemoryFileSource files;
  files.add("/project/legacy/old.inc", "m wood\n");
  const Config ignore_legacy =
      test::config_from(R"({"overrides": [{"files": ["legacy/**"], "ignore": ["MGF203"]}]})");
  EXPECT_EQ(
      test::lint(files, "/project/scene.mgf", "i legacy/old.inc\nm wood\n", ignore_legacy).findings,
      (Findings{"MGF203@2:3"}));
  files.add("/project/pre.mgf", "m foo\n");
  const Config preload = test::config_from(R"({"preload": ["pre.mgf"]})");
  EXPECT_EQ(test::lint(files, "/project/scene.mgf", "m foo\nm bar\n", preload).findings,
            (Findings{"MGF203@1:3", "MGF203@2:3"}));
  // Two includes with the same undefined name each have their error, and their include lines
  // say so (a name reported only once made the second say "has 0 errors").
  files.add("/project/a.inc", "m wood\n");
  files.add("/project/b.inc", "m wood\n");
  const auto both =
      test::lint(files, "/project/scene.mgf", "i a.inc\ni b.inc\n", default_config("/project"));
  ASSERT_EQ(both.findings, (Findings{"MGF308@1:3", "MGF308@2:3", "/project/a.inc|MGF203@1:3",
                                     "/project/b.inc|MGF203@1:3"}));
  EXPECT_EQ(both.result.files[0].diagnostics[1].message, "included file `b.inc` has 1 error");
}

TEST(Engine, IncludeSearchPath) {
  model::MemoryFileSource files;
  files.add("/project/shared/tile.mgf", "v a =\nv b =\n\tp 0 0 0\nsph b 1\n");
  const Config c = test::config_from(R"({"include-path": ["shared"]})");
  const auto found = test::lint(files, "/project/scenes/m.mgf", "i tile.mgf\n", c);
  EXPECT_EQ(found.findings, (Findings{"/project/shared/tile.mgf|MGF205@1:3"}));
  const auto missing = test::lint(files, "/project/scenes/m.mgf", "i other.mgf\n", c);
  ASSERT_EQ(missing.findings, (Findings{"MGF305@1:3"}));
  EXPECT_NE(
      missing.result.files[0].diagnostics[0].message.find("(also searched 1 include directory)"),
      std::string::npos)
      << missing.result.files[0].diagnostics[0].message;
}

// A large input's text rules and suppression comments are read on a second thread while the model
// is built. What it finds must be what the same analysis finds on one thread: for a scene that
// exercises every text rule and suppression form (with an include, whose rules stay inline), and
// for every corpus scene.
TEST(Engine, TextRulesOnASecondThreadFindTheSame) {
  const auto both = [](model::FileSource& files, const std::string& path, const std::string& text,
                       const Config& config) {
    LintOptions o;
    o.config = &config;
    o.main_key = path;
    o.text_rules_thread_bytes = SIZE_MAX;
    LintResult inline_result = lint_text(path, text, files, o);
    o.text_rules_thread_bytes = 0;
    LintResult threaded = lint_text(path, text, files, o);
    ASSERT_EQ(threaded.files.size(), inline_result.files.size()) << path;
    for (std::size_t i = 0; i < threaded.files.size(); ++i) {
      FileFindings& a = inline_result.files[i];
      FileFindings& b = threaded.files[i];
      finish_suppressions(a);
      finish_suppressions(b);
      EXPECT_EQ(b.key, a.key);
      EXPECT_TRUE(b.diagnostics == a.diagnostics) << path << " file " << i;
      ASSERT_EQ(b.suppressions.entries.size(), a.suppressions.entries.size()) << path;
      for (std::size_t k = 0; k < a.suppressions.entries.size(); ++k)
        EXPECT_EQ(b.suppressions.entries[k].used, a.suppressions.entries[k].used) << path;
    }
  };
  model::MemoryFileSource files;
  files.add("/project/part.mgf", "v a =  \r\n\tp 0 0 0\nsph a 1 \n");
  const std::string scene =
      "# mgflint: disable-next-line MGF102\n"
      "Sph a 1\t\r\n"
      "i part.mgf\n"
      "# mgflint: disable MGF503\n"
      "v b =   \n"
      "\tp 1 0 0\r\n"
      "# mgflint: enable MGF503\n"
      "# mgflint: disable-next-line MGF999 unused-variable\n"
      "#mgflint: disable MGF101\n"
      "sph b 2  \r\n"
      "# mgflint: disable-next-line MGF101\n"
      "c\n";
  both(files, "/project/m.mgf", scene, default_config("/project"));
  both(files, "/project/m.mgf", scene, test::config_from(R"({"line-ends": "lf"})"));
  both(files, "/project/m.mgf", scene, test::config_from(R"({"line-ends": "crlf"})"));

  const fs::path corpus = MGF_CORPUS_DIR;
  if (!fs::exists(corpus / "MANIFEST.json")) GTEST_SKIP() << "corpus not found at " << corpus;
  DiskFileSource disk;
  std::size_t scenes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(corpus)) {
    if (entry.path().extension() != ".mgf") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    both(disk, entry.path().string(), text, default_config(entry.path().parent_path().string()));
    ++scenes;
  }
  EXPECT_GT(scenes, 150u);
}

class RunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("mgflint-run-" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  void write(const std::string& relative, const std::string& text) {
    const fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
  }

  // Expands and lints `paths` (relative to the root) with `jobs` threads; findings as
  // "file|CODE@line:col" with files relative to the root.
  Findings run(std::vector<std::string> paths, unsigned jobs, InputOptions io = {}) {
    for (std::string& p : paths) p = (root_ / p).string();
    ConfigResolver configs(ConfigResolver::Mode::Discover);
    ExpandedInputs in = expand_inputs(paths, io, configs);
    EXPECT_FALSE(in.config_error) << in.config_error->to_string();
    DiskFileSource disk;
    RunOptions ro;
    ro.jobs = jobs;
    const RunResult r = lint_inputs(in.files, disk, ro);
    Findings out;
    for (const ReportedFile& f : r.files)
      for (const Diagnostic& d : f.diagnostics)
        out.push_back(
            fs::path(f.path).lexically_normal().lexically_relative(root_).generic_string() + "|" +
            std::string(rule_info(d.rule).code) + "@" + std::to_string(d.range.start.line + 1) +
            ":" + std::to_string(d.range.start.column + 1));
    checked_ = r.checked;
    return out;
  }

  fs::path root_;
  std::vector<std::string> checked_;
};

TEST_F(RunTest, SharedIncludeFindingsAreReportedOnceAtTheFirstInput) {
  write("lib.mgf", "Sph x 1\n");
  write("a.mgf", "i lib.mgf\n");
  write("b.mgf", "i lib.mgf\nSph b 1\n");
  EXPECT_EQ(run({"a.mgf", "b.mgf"}, 1), (Findings{"lib.mgf|MGF101@1:1", "b.mgf|MGF101@2:1"}));
  EXPECT_EQ(run({"b.mgf", "a.mgf"}, 2), (Findings{"b.mgf|MGF101@2:1", "lib.mgf|MGF101@1:1"}));
}

TEST_F(RunTest, AnInputIsNamedAsAnIncludeOfItWouldBe) {
  // `dir/./a.mgf` (what walking `dir/.` gives) and `dir/sub/../b.mgf` are named without their
  // `.` and `..` steps, in their findings, in the files checked and in the notes that point
  // at them, as an included file is named; the analysis keeps the path as given.
  write("a.mgf", "i b.mgf\nSph a 1\n");
  write("b.mgf", "Sph b 1\n");
  write("sub/keep.txt", "");
  ConfigResolver configs(ConfigResolver::Mode::Discover);
  const std::string root = root_.string();
  ExpandedInputs in = expand_inputs({root + "/.", root + "/sub/../b.mgf"}, {}, configs);
  ASSERT_EQ(in.files.size(), 3u);
  EXPECT_EQ(in.files[0].path, root + "/./a.mgf") << "opened as found";
  EXPECT_EQ(in.files[0].shown, root + "/a.mgf");
  EXPECT_EQ(in.files[2].shown, root + "/b.mgf");
  DiskFileSource disk;
  const RunResult r = lint_inputs(in.files, disk, RunOptions{});
  EXPECT_EQ(r.checked,
            (std::vector<std::string>{root + "/a.mgf", root + "/b.mgf", root + "/b.mgf"}));
  ASSERT_EQ(r.files.size(), 2u);
  EXPECT_EQ(r.files[0].path, root + "/a.mgf");
  EXPECT_EQ(r.files[1].path, root + "/b.mgf");
  ASSERT_FALSE(r.files[1].diagnostics.empty());
  ASSERT_FALSE(r.files[1].diagnostics[0].related.empty());
  EXPECT_EQ(r.files[1].diagnostics[0].related[0].file, root + "/a.mgf") << "included from here";
}

TEST_F(RunTest, ADotDotStepAfterASymbolicLinkIsNotTidiedAway) {
  // `link/../b.mgf` with `link` a symbolic link to `real/sub` is real/b.mgf, not the b.mgf beside
  // the link, for Radiance's parser as for the system: included or given as an input, it is
  // named by its canonical path, and its findings are its own. Without a link, or through a
  // link whose `..` lands where the tidied path does, the tidied path is kept.
  write("real/b.mgf", "v a =\n\tp 0 0 0\nsph a 0\n");
  write("real/sub/keep.txt", "");
  write("scene/b.mgf", "v a =\n\tp 0 0 0\nsph a 1\n");
  write("scene/main.mgf", "i link/../b.mgf\n");
  write("scene/plain.mgf", "i sub2/../b.mgf\n");
  write("scene/sub2/keep.txt", "");
  fs::create_directory_symlink("../real/sub", root_ / "scene/link");
  const std::string real = fs::canonical(root_ / "real/b.mgf").string();
  DiskFileSource disk;
  ConfigResolver configs(ConfigResolver::Mode::Discover);
  ExpandedInputs in = expand_inputs(
      {(root_ / "scene/main.mgf").string(), (root_ / "scene/plain.mgf").string(),
       (root_ / "scene/link/../b.mgf").string(), (root_ / "scene/sub2/../b.mgf").string()},
      {}, configs);
  ASSERT_EQ(in.files.size(), 4u);
  EXPECT_EQ(in.files[2].shown, real);
  EXPECT_EQ(in.files[3].shown, (root_ / "scene/b.mgf").string());
  const RunResult r = lint_inputs(in.files, disk, RunOptions{});
  std::vector<std::string> files;
  for (const ReportedFile& f : r.files)
    for (const Diagnostic& d : f.diagnostics)
      files.push_back(f.path + "|" + std::string(rule_info(d.rule).code));
  EXPECT_EQ(files, (std::vector<std::string>{(root_ / "scene/main.mgf").string() + "|MGF308",
                                             real + "|MGF301"}));
  // Telling the two apart reads neither the file beside the link nor anything else.
  DiskFileSource alone;
  ExpandedInputs main_only = expand_inputs({(root_ / "scene/main.mgf").string()}, {}, configs);
  lint_inputs(main_only.files, alone, RunOptions{});
  EXPECT_TRUE(alone.has_read(real));
  EXPECT_FALSE(alone.has_read((root_ / "scene/b.mgf").string()));
}

TEST_F(RunTest, ASuppressionInASharedIncludeIsUsedIfAnyInputUsesIt) {
  // The vertex is used by a.mgf only: in b.mgf's reading the suppression hides its MGF205 (the
  // library has a surface of its own, so its definitions are checked), in a.mgf's it hides
  // nothing.
  write("lib.mgf",
        "# mgflint: disable-next-line MGF205\nv spare =\n\tp 0 0 0\nv q =\n\tp 0 0 1\nsph q 1\n");
  write("a.mgf", "i lib.mgf\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nf spare b c\n");
  write("b.mgf", "i lib.mgf\nv b =\n\tp 1 0 0\nv c =\n\tp 0 1 0\nv d =\n\tp 1 1 0\nf d b c\n");
  EXPECT_EQ(run({"a.mgf", "b.mgf"}, 1), (Findings{}));
  EXPECT_EQ(run({"b.mgf"}, 1), (Findings{}));  // used in b's own reading
  EXPECT_EQ(run({"a.mgf"}, 1), (Findings{"lib.mgf|MGF601@1:30"}));
}

TEST_F(RunTest, DirectoriesUseTheNearestConfiguration) {
  write(".mgflint.json", R"({"exclude": ["build"], "files": ["*.mgf", "*.inc"]})");
  write("a.mgf", "Sph a 1\n");
  write("b.inc", "Sph b 1\n");
  write("build/c.mgf", "Sph c 1\n");
  write(".hidden/d.mgf", "Sph d 1\n");
  write("CVS/e.mgf", "Sph e 1\n");
  write("sub/.mgflint.json", R"({"ignore": ["MGF101"], "files": ["*.mgf"]})");
  write("sub/f.mgf", "Sph f 1\np 0 0\n");
  write("sub/g.inc", "Sph g 1\np 0 0\n");
  EXPECT_EQ(run({"."}, 2),
            (Findings{"a.mgf|MGF101@1:1", "b.inc|MGF101@1:1", "sub/f.mgf|MGF102@2:1"}));
  EXPECT_EQ(checked_.size(), 3u);
  // Named files are linted even when excluded, unless --force-exclude.
  EXPECT_EQ(run({"build/c.mgf"}, 1), (Findings{"build/c.mgf|MGF101@1:1"}));
  InputOptions force;
  force.force_exclude = true;
  EXPECT_EQ(run({"build/c.mgf"}, 1, force), (Findings{}));
  // Command-line patterns replace the configured ones.
  InputOptions only_inc;
  only_inc.files = std::vector<std::string>{"*.inc"};
  EXPECT_EQ(run({"."}, 1, only_inc), (Findings{"b.inc|MGF101@1:1", "sub/g.inc|MGF102@2:1"}));
}

TEST_F(RunTest, AnInvalidConfigurationStopsTheRun) {
  write(".mgflint.json", "{\n  \"ignore\": [\"MGF1O1\"]\n}\n");
  write("a.mgf", "p 0 0 0\n");
  ConfigResolver configs(ConfigResolver::Mode::Discover);
  const ExpandedInputs in = expand_inputs({(root_ / "a.mgf").string()}, {}, configs);
  ASSERT_TRUE(in.config_error);
  EXPECT_EQ(
      in.config_error->to_string(),
      (root_ / ".mgflint.json").string() + ":2:14: unknown rule 'MGF1O1'; did you mean 'MGF101'?");
}

TEST(Run, OutputIsIdenticalWhateverTheNumberOfThreads) {
  const std::string examples = std::string(MGF_SOURCE_DIR) + "/tests/examples";
  ConfigResolver configs(ConfigResolver::Mode::None);
  const ExpandedInputs in = expand_inputs({examples, examples + "/lib"}, {}, configs);
  ASSERT_GE(in.files.size(), 8u);
  std::string first;
  for (unsigned jobs : {1u, 2u, 3u, 8u}) {
    DiskFileSource disk;
    RunOptions ro;
    ro.jobs = jobs;
    const RunResult r = lint_inputs(in.files, disk, ro);
    MachineReportInput mi{&r.files, &r.checked, &r.errors, true, "/"};
    const std::string json = render_json(mi);
    if (first.empty())
      first = json;
    else
      EXPECT_EQ(json, first) << jobs << " jobs";
  }
  EXPECT_NE(first.find("MGF101"), std::string::npos);
}

TEST(Run, ParallelForRunsEveryIndexOnceAndRethrows) {
  std::vector<std::size_t> order(1000);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<std::atomic<int>> hits(order.size());
  parallel_for(order, 4, [&](std::size_t i) { ++hits[i]; });
  for (const auto& h : hits) EXPECT_EQ(h.load(), 1);
  EXPECT_THROW(parallel_for(order, 3,
                            [](std::size_t i) {
                              if (i == 500) throw std::runtime_error("boom");
                            }),
               std::runtime_error);
  EXPECT_EQ(effective_jobs(3), 3u);
  EXPECT_GE(effective_jobs(0), 1u);
}

}  // namespace
}  // namespace mgf::lint
