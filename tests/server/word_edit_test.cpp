// The second tier of incremental analysis (server/analysis/word_edit.hpp): an edit of the words
// of one line recomputes only what those words reach. The oracle is a full analysis of the
// edited text: over random word edits (digits appended, removed or changed; vertex names swapped
// for others of the file; definitions renamed) of a generated mesh with transforms, curved
// surfaces, repeated, undefined, unused and redefined vertices, and of corpus scenes, whatever the
// tier accepts must give exactly the findings of the full analysis (rule, severity, range,
// message, related locations, fixes, order). Keystrokes typed one after another on one line chain
// on the same full analysis. The tier must also accept most edits of the mesh, or it would be
// tested on nothing.
#include "server/analysis/word_edit.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "grammar/model/page_warmer.hpp"
#include "grammar/rules.hpp"
#include "server/analysis/analysis.hpp"

namespace mgf::lsp::test {
namespace {

namespace fs = std::filesystem;
using analysis::AnalysisInput;
using analysis::AnalysisResult;
using analysis::Snapshot;
using analysis::TextChange;

std::string describe(const std::vector<Diagnostic>& ds) {
  std::string out;
  for (const Diagnostic& d : ds) {
    out += fmt::format("  {} {}:{}-{}:{} {}", rule_info(d.rule).code, d.range.start.line,
                       d.range.start.column, d.range.end.line, d.range.end.column, d.message);
    for (const RelatedLocation& r : d.related)
      out += fmt::format(" [{}:{} {}]", r.range.start.line, r.range.start.column, r.message);
    out += "\n";
  }
  return out;
}

// A converter-style mesh with everything the tier has to get right around it.
std::string generated_mesh(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::ostringstream s;
  s << "# generated for word_edit_test\nm grey =\n\tc\n\trd .5\n";
  int v = 0;
  for (int block = 0; block < 12; ++block) {
    if (block % 4 == 1) s << "xf -t " << block << " 0 0 -s 2\n";
    if (block % 4 == 2) s << "xf -s 1e-3\n";
    s << "o part" << block << "\n";
    const int first = v;
    for (int i = 0; i < 24; ++i, ++v) {
      s << "v v" << v << " =\n\tp " << (i % 6) * 0.5 + u(rng) * 1e-3 << " " << (i / 6) * 0.5 << " "
        << u(rng) * 0.1 << "\n";
      if (i % 3 == 0) s << "\tn 0 0 1\n";
    }
    for (int i = 0; i + 7 < 24; ++i) {
      const int a = first + i, b = a + 1, c = a + 7, d = a + 6;
      if (i % 5 == 4) continue;
      if (i % 2 == 0)
        s << "f v" << a << " v" << b << " v" << c << " v" << d << "\n";
      else
        s << "f v" << a << " v" << b << " v" << c << "\n";
    }
    s << "f v" << first << " v" << first << " v" << first + 1 << "\n";      // repeated
    s << "f v" << first << " v" << first + 1 << " v" << first + 2 << "\n";  // collinear start
    s << "sph v" << first + 3 << " 0.25\n";
    s << "cyl v" << first + 4 << " 0.1 v" << first + 5 << "\n";
    s << "ring v" << first + 3 << " 0 0.2\n";
    s << "f v" << first << " w" << block << " v" << first + 2 << "\n";  // undefined until later
    s << "v w" << block << " =\n\tp 0 0 " << block << "\n";
    s << "v unused" << block << " =\n\tp 1 1 1\n";
    if (block % 3 == 0) s << "v v" << first + 1 << " =\n\tp 9 9 9\n";  // redefined after use
    s << "o\n";
    if (block % 4 == 1 || block % 4 == 2) s << "xf\n";
  }
  return s.str();
}

// A warped grid: more non-planar quads than the model lists (it keeps the first 1000 per rule and
// file, and counts the rest in one summary finding).
std::string capped_mesh(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::ostringstream s;
  constexpr int kSide = 36;
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x)
      s << "v g" << y * kSide + x << " =\n\tp " << x << " " << y << " " << u(rng) * 0.3 << "\n";
  for (int y = 0; y + 1 < kSide; ++y)
    for (int x = 0; x + 1 < kSide; ++x) {
      const int a = y * kSide + x;
      s << "f g" << a << " g" << a + 1 << " g" << a + kSide + 1 << " g" << a + kSide << "\n";
    }
  return s.str();
}

AnalysisInput input_for(const std::string& path, const std::string& text, std::int64_t version,
                        std::optional<TextChange> changed = {}) {
  // (The input views its strings: `path` must outlive it, and the URI is kept here.)
  AnalysisInput in;
  static std::string uri_storage;
  uri_storage = "file://" + path;
  in.uri = uri_storage;
  in.path = path;
  in.text = text;
  in.version = version;
  in.changed = changed;
  return in;
}

std::uint32_t line_of(const std::string& text, std::size_t offset) {
  return static_cast<std::uint32_t>(std::count(text.begin(), text.begin() + offset, '\n'));
}

std::string line_text(const std::string& text, std::size_t line) {
  std::istringstream in(text);
  std::string l;
  for (std::size_t i = 0; i <= line && std::getline(in, l); ++i) {
  }
  return l;
}

// The record a document keeps of the edit from `before` to `after`: the smallest span that
// differs, with the line (of `after`) where it starts.
TextChange change_between(const std::string& before, const std::string& after) {
  std::size_t p = 0;
  while (p < before.size() && p < after.size() && before[p] == after[p]) ++p;
  std::size_t s = 0;
  while (s < before.size() - p && s < after.size() - p &&
         before[before.size() - 1 - s] == after[after.size() - 1 - s])
    ++s;
  return {static_cast<std::uint32_t>(p), static_cast<std::uint32_t>(after.size() - s),
          static_cast<std::int64_t>(after.size()) - static_cast<std::int64_t>(before.size()),
          line_of(after, p)};
}

struct Tally {
  int tried = 0, accepted = 0;
};

// One random word edit of `text`: the new text and its change record, or nullopt when the line
// picked has no word to edit.
std::optional<std::pair<std::string, TextChange>> word_edit(const std::string& text,
                                                            std::mt19937& rng,
                                                            std::optional<std::size_t> on_line,
                                                            const std::vector<std::string>& names) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n' && i + 1 < text.size()) starts.push_back(i + 1);
  const std::size_t line = on_line ? *on_line : rng() % starts.size();
  const std::size_t b = starts[line];
  const std::size_t e = text.find('\n', b) == std::string::npos ? text.size() : text.find('\n', b);
  const std::string l = text.substr(b, e - b);
  std::vector<std::pair<std::size_t, std::size_t>> words;  // [begin, end) in l
  for (std::size_t i = 0; i < l.size();) {
    while (i < l.size() && (l[i] == ' ' || l[i] == '\t')) ++i;
    const std::size_t w = i;
    while (i < l.size() && l[i] != ' ' && l[i] != '\t') ++i;
    if (i > w) words.emplace_back(w, i);
  }
  if (words.size() < 2 || l[words[0].first] == '#') return std::nullopt;
  const auto [wb, we] = words[1 + rng() % (words.size() - 1)];
  std::string word = l.substr(wb, we - wb);
  switch (rng() % 4) {
    case 0:
      word += static_cast<char>('0' + rng() % 10);
      break;
    case 1:
      if (word.size() > 1) word.pop_back();
      break;
    case 2: {
      const std::size_t digit = word.find_last_of("0123456789");
      if (digit != std::string::npos) word[digit] = static_cast<char>('0' + rng() % 10);
      break;
    }
    default:
      if (!names.empty() && word != "=") word = names[rng() % names.size()];
  }
  std::string out = text;
  out.replace(b + wb, we - wb, word);
  if (out == text) return std::nullopt;
  const TextChange c = change_between(text, out);
  return std::make_pair(std::move(out), c);
}

std::vector<std::string> vertex_names(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string k, n, eq;
    if (words >> k >> n >> eq && k == "v" && eq == "=") names.push_back(n);
  }
  names.push_back("nowhere");
  return names;
}

// Random edits of `text` (each from the full analysis of the text before it, or, `typing`
// keystrokes in a row, chained on one line), each accepted one compared with a full analysis.
void check_edits(const std::string& path, std::string text, int edits, unsigned seed, Tally& tally,
                 int typing = 1) {
  std::mt19937 rng(seed);
  const std::vector<std::string> names = vertex_names(text);
  std::int64_t version = 1;
  auto full = std::make_shared<std::string>(text);
  AnalysisInput in = input_for(path, *full, version);
  in.shared_text = full;
  std::shared_ptr<const Snapshot> previous = analysis::analyze(in, {}).snapshot;
  for (int k = 0; k < edits; ++k) {
    std::optional<std::size_t> line;
    for (int t = 0; t < typing; ++t) {
      auto edit = word_edit(text, rng, line, names);
      if (!edit) break;
      if (!line) line = edit->second.line;
      ++version;
      auto current = std::make_shared<std::string>(std::move(edit->first));
      AnalysisInput next = input_for(path, *current, version, edit->second);
      next.shared_text = current;
      ++tally.tried;
      std::optional<AnalysisResult> fast = analysis::reanalyze_words(previous, next);
      AnalysisResult slow = analysis::analyze(next, {});
      if (fast) {
        ++tally.accepted;
        ASSERT_TRUE(fast->snapshot->model_behind);
        ASSERT_EQ(fast->files.size(), 1u);
        const std::vector<Diagnostic>& got = fast->files[0].diagnostics;
        const std::vector<Diagnostic>& want = slow.files[0].diagnostics;
        ASSERT_TRUE(got == want) << path << " edit " << k << "." << t << " of line " << *line
                                 << ":\n"
                                 << "`" << line_text(text, *line) << "` -> `"
                                 << line_text(*current, *line) << "`\ntier:\n"
                                 << describe(got) << "full analysis:\n"
                                 << describe(want);
        previous = fast->snapshot;
      } else {
        previous = slow.snapshot;
      }
      text = *current;
    }
  }
}

std::string scratch_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / fmt::format("mgf_word_edit_{}", ::getpid());
  fs::create_directories(dir);
  return (dir / name).string();
}

TEST(WordEdit, EqualsAFullAnalysisOnAGeneratedMesh) {
  Tally tally;
  for (unsigned seed = 1; seed <= 3; ++seed)
    check_edits(scratch_path("mesh.mgf"), generated_mesh(seed), 120, seed, tally);
  // Most edits of a mesh are coordinates, vertex names and definitions: the tier takes them.
  EXPECT_GT(tally.accepted, tally.tried * 6 / 10) << tally.accepted << " of " << tally.tried;
}

TEST(WordEdit, EqualsAFullAnalysisPastTheCapOfAGeometryRule) {
  const std::string text = capped_mesh(3);
  {
    auto shared = std::make_shared<std::string>(text);
    const std::string path = scratch_path("capped.mgf");
    AnalysisInput in = input_for(path, *shared, 1);
    in.shared_text = shared;
    const std::vector<Diagnostic> ds = analysis::analyze(in, {}).files[0].diagnostics;
    ASSERT_TRUE(std::any_of(ds.begin(), ds.end(), [](const Diagnostic& d) {
      return d.message.find("more MGF316 findings") != std::string::npos;
    })) << "the mesh must take MGF316 past its cap";
  }
  Tally tally;
  check_edits(scratch_path("capped.mgf"), text, 150, 11, tally);
  // The summary moves when findings before it come or go; the tier follows it.
  EXPECT_GT(tally.accepted, tally.tried * 6 / 10) << tally.accepted << " of " << tally.tried;
}

// The edit from `before` to `after` (texts that differ inside one line) through the tier and
// through a full analysis: whether the tier took it, and the full analysis's findings. When the
// tier took it, its findings must be those (`name` says which edit in the failure).
struct EditOutcome {
  bool taken;
  std::vector<Diagnostic> want;
};
EditOutcome tier_and_full(const std::string& path, const std::string& before_text,
                          const std::string& after_text, const std::string& name = "") {
  auto before = std::make_shared<std::string>(before_text);
  AnalysisInput in = input_for(path, *before, 1);
  in.shared_text = before;
  const std::shared_ptr<const Snapshot> base = analysis::analyze(in, {}).snapshot;
  auto after = std::make_shared<std::string>(after_text);
  AnalysisInput next = input_for(path, *after, 2, change_between(*before, *after));
  next.shared_text = after;
  const std::optional<AnalysisResult> fast = analysis::reanalyze_words(base, next);
  std::vector<Diagnostic> want = analysis::analyze(next, {}).files[0].diagnostics;
  if (fast) {
    EXPECT_TRUE(fast->files[0].diagnostics == want)
        << name << "\ntier:\n"
        << describe(fast->files[0].diagnostics).substr(0, 3000) << "full analysis:\n"
        << describe(want).substr(0, 3000);
  }
  return {fast.has_value(), std::move(want)};
}

// A scene with `count` vertices no surface uses (or, `undefined`, `count` spheres on vertices
// nobody defines), and one sphere on a vertex of its own.
std::string scene_with_names(int count, bool undefined) {
  std::string s = "v g0 =\n\tp 0 0 0\n";
  for (int i = 0; i < count; ++i)
    s += undefined ? fmt::format("sph u{} 1\n", i) : fmt::format("v u{} =\n\tp {} 0 0\n", i, i);
  return s + "sph g0 1\n";
}

TEST(WordEdit, EqualsAFullAnalysisAtTheCapOfNameRules) {
  // The model lists the first 1000 undefined names (MGF201) and unused definitions (MGF205) of a
  // file and sums up the rest. An edit of the last sphere's vertex to `g01` leaves `g0` unused
  // and uses an undefined name: one more of each. Below the cap the tier takes the edit; past
  // it, where the summary would have to appear, only a full analysis can say which are listed.
  for (const bool undefined : {false, true})
    for (const int count : {998, 999, 1000, 1200}) {
      SCOPED_TRACE(fmt::format("{} {}", count, undefined ? "undefined" : "unused"));
      const RuleId rule = undefined ? RuleId::UndefinedVertex : RuleId::UnusedDefinition;
      const std::string base = scene_with_names(count, undefined);
      std::string edited = base;
      edited.replace(edited.rfind("g0"), 2, "g01");
      const EditOutcome e = tier_and_full(scratch_path("names.mgf"), base, edited);
      EXPECT_EQ(std::count_if(e.want.begin(), e.want.end(),
                              [&](const Diagnostic& d) { return d.rule == rule; }),
                std::min(count + 1, 1001));
      if (count + 1 <= 1000) {
        EXPECT_TRUE(e.taken) << "below the cap the tier takes the edit";
      }
    }
}

TEST(WordEdit, EqualsAFullAnalysisWhenAnEditRemovesAFindingPastTheCap) {
  // 1,200 spheres on undefined vertices: 1,000 listed, one summary. The fifth sphere's vertex
  // edited to the defined `g0` removes a listed finding, so the first name left out joins the
  // list and the summary moves: only a full analysis knows which that is.
  const std::string base = scene_with_names(1200, true);
  std::string edited = base;
  edited.replace(edited.find("sph u4 ") + 4, 2, "g0");
  tier_and_full(scratch_path("fewer.mgf"), base, edited);
}

TEST(WordEdit, EqualsAFullAnalysisPastTheCapOfTrailingBlanks) {
  // 1,200 `p` lines end in a blank: the linter lists 1,000 and counts the rest in one finding,
  // whose fix covers them. The tier would give the last line, past the cap, a finding of its own
  // when its coordinate is edited, so it declines; below the cap it takes the edit.
  for (const int count : {900, 1200}) {
    SCOPED_TRACE(count);
    std::string text;
    for (int i = 0; i < count; ++i)
      text += fmt::format("v u{} =\n\tp {} 0 0 \nsph u{} 1\n", i, i, i);
    std::string edited = text;
    edited.insert(edited.rfind("\tp ") + 3, "1");  // the last vertex's x
    const EditOutcome e = tier_and_full(scratch_path("blanks.mgf"), text, edited);
    if (count < 1000) {
      EXPECT_TRUE(e.taken) << "below the cap the tier takes the edit";
    }
  }
}

TEST(WordEdit, EqualsAFullAnalysisAroundTheCapOfEveryRule) {
  // Every rule of the model lists at most 1,000 findings per file: here a sphere of radius 1,
  // then `count` of radius 1e-7 (MGF509, which Radiance reads as 0). Editing the first radius
  // adds a finding, and editing the fifth tiny one removes one; past the cap either moves the
  // summary, which only a full analysis can place. Below it the tier takes both edits.
  for (const int count : {900, 999, 1000, 1200}) {
    SCOPED_TRACE(count);
    std::string text = "v g0 =\n\tp 0 0 0\nsph g0 1\n";
    for (int i = 0; i < count; ++i) text += "sph g0 1e-7\n";
    std::string more = text;
    more.replace(more.find("g0 1") + 3, 1, "2e-7");
    const EditOutcome added = tier_and_full(scratch_path("radii.mgf"), text, more, "added");
    EXPECT_EQ(std::count_if(added.want.begin(), added.want.end(),
                            [](const Diagnostic& d) { return d.rule == RuleId::TinyDimension; }),
              std::min(count + 1, 1001));
    std::string fewer = text;
    std::size_t fifth = 0;
    for (int i = 0; i < 5; ++i) fifth = fewer.find("1e-7", fifth) + 1;
    fewer.replace(fifth - 1, 4, "3");
    const EditOutcome removed = tier_and_full(scratch_path("radii.mgf"), text, fewer, "removed");
    EXPECT_EQ(std::count_if(removed.want.begin(), removed.want.end(),
                            [](const Diagnostic& d) { return d.rule == RuleId::TinyDimension; }),
              std::min(count - 1, 1001));
    if (count + 1 <= 1000) {
      EXPECT_TRUE(added.taken) << "below the cap the tier takes the edit";
    }
    if (count <= 1000) {
      EXPECT_TRUE(removed.taken) << "below the cap the tier takes the edit";
    }
  }
}

TEST(WordEdit, KeystrokesOnOneLineChainOnOneFullAnalysis) {
  Tally tally;
  check_edits(scratch_path("typing.mgf"), generated_mesh(7), 40, 7, tally, 5);
  EXPECT_GT(tally.accepted, tally.tried / 2) << tally.accepted << " of " << tally.tried;
}

TEST(WordEdit, EqualsAFullAnalysisOnCorpusScenes) {
  const fs::path corpus = fs::path(MGF_CORPUS_DIR);
  if (!fs::exists(corpus)) GTEST_SKIP() << "no corpus at " << corpus;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(corpus))
    if (e.is_regular_file() && e.path().extension() == ".mgf" && e.file_size() < 400'000)
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  Tally tally;
  for (std::size_t i = 0; i < files.size(); i += 3) {
    std::ifstream f(files[i], std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(f)), {});
    // Analysed under a scratch path: the scene alone, without its includes' folder.
    check_edits(scratch_path(files[i].filename().string()), text, 12, static_cast<unsigned>(i),
                tally);
  }
  EXPECT_GT(tally.accepted, 0);
}

// An edit from `before` to `after` (texts that differ inside one line): the tier must take it and
// give the full analysis's findings.
void expect_accepted_and_equal(const std::string& path, const std::string& name,
                               const std::string& before_text, const std::string& after_text) {
  EXPECT_TRUE(tier_and_full(path, before_text, after_text, name).taken) << name;
}

TEST(WordEdit, TargetedEditsEqualAFullAnalysis) {
  const std::string path = scratch_path("targeted.mgf");
  const std::string after_face =
      "v a =\np 0 0 0\nv c =\np 0 1 0\nf a a c\nv b =\np 1 1 1\nn 0 0 1\nf a b c\n";
  struct Case {
    const char* name;
    std::string before, after;
  };
  const std::vector<Case> cases = {
      {"a definition broken after a surface: its field lines set the vertex before it", after_face,
       "v a =\np 0 0 0\nv c =\np 0 1 0\nf a a c\nv b =7\np 1 1 1\nn 0 0 1\nf a b c\n"},
      {"and mended again",
       "v a =\np 0 0 0\nv c =\np 0 1 0\nf a a c\nv b =7\np 1 1 1\nn 0 0 1\nf a b c\n", after_face},
      {"a coordinate that makes a face degenerate", after_face,
       "v a =\np 0 0 0\nv c =\np 0 1 0\nf a a c\nv b =\np 0 2 0\nn 0 0 1\nf a b c\n"},
      {"a vertex renamed: its uses become undefined", after_face,
       "v a =\np 0 0 0\nv c =\np 0 1 0\nf a a c\nv b2 =\np 1 1 1\nn 0 0 1\nf a b c\n"},
      {"a use renamed to a later name", after_face,
       "v a =\np 0 0 0\nv c =\np 0 1 0\nf a a b\nv b =\np 1 1 1\nn 0 0 1\nf a b c\n"},
      {"a radius", "v a =\np 0 0 0\nsph a 1\n", "v a =\np 0 0 0\nsph a 0\n"},
      {"an object renamed", "o a\nv x =\np 0 0 0\nsph x 1\no\n",
       "o a7\nv x =\np 0 0 0\nsph x 1\no\n"},
      // (Found by review: a finding kept on the edited line follows its word even when the change
      // record spans more than the changed word.)
      {"an indent and a digit in one change, after a surface", "v a =\np 0 0 0\nsph a 1\np 1 1 1\n",
       "v a =\np 0 0 0\nsph a 1\n\tp 1 1 2\n"},
      {"an object given a reserved name", "o a\nv x =\np 0 0 0\nsph x 1\no\n",
       "o _a\nv x =\np 0 0 0\nsph x 1\no\n"},
      // A library (no surface): its definitions are not unused, before or after a rename; in a
      // scene, a vertex renamed away from its uses is.
      {"a vertex of a library renamed", "v a =\np 0 0 0\nv b =\np 1 0 0\n",
       "v a =\np 0 0 0\nv b7 =\np 1 0 0\n"},
      {"a vertex of a scene renamed away from its use", "v a =\np 0 0 0\nv b =\np 1 0 0\nsph b 1\n",
       "v a =\np 0 0 0\nv b7 =\np 1 0 0\nsph b 1\n"},
  };
  for (const Case& c : cases) expect_accepted_and_equal(path, c.name, c.before, c.after);
}

// The first face of the capped mesh made planar (one finding fewer before the summary: the first
// it left out is listed now, and it moves to the next) and back (one more: the last listed one is
// left out, and the summary moves back to it).
TEST(WordEdit, TheCapSummaryMovesWithFindingsBeforeIt) {
  const std::string text = capped_mesh(3);
  const auto z_of = [&](const std::string& vertex) {
    const std::size_t at = text.find("v " + vertex + " =\n\tp ");
    std::istringstream in(text.substr(at + vertex.size() + 7, 80));
    double x, y, z;
    in >> x >> y >> z;
    return z;
  };
  const std::size_t line = text.find("\tp 0 0 ");
  const std::size_t end = text.find('\n', line);
  const std::string planar =
      text.substr(0, line) +
      fmt::format("\tp 0 0 {:.17g}", z_of("g1") + z_of("g36") - z_of("g37")) + text.substr(end);
  const std::string path = scratch_path("capped_targeted.mgf");
  expect_accepted_and_equal(path, "one finding fewer before the summary", text, planar);
  expect_accepted_and_equal(path, "one finding more before the summary", planar, text);
}

TEST(WordEdit, ArrayBodiesReadOnceForEachInstance) {
  // A body that uses a name and then redefines it uses its own version from the second instance
  // on (tests/model/model_test.cpp): an edit of what the body uses changes which versions are
  // used at all.
  const std::string path = scratch_path("arrays.mgf");
  const std::string before =
      "v a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nv d =\np 1 1 0\nxf -a 3 -t 1 0 0\n"
      "f a b d c\nv d =\np 2 2 0\nxf\nv e =\np 2 2 0\nf a b e c\n";
  const std::vector<std::string> afters = {
      "v a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nv d =\np 1 1 0\nxf -a 3 -t 1 0 0\n"
      "f a b e c\nv d =\np 2 2 0\nxf\nv e =\np 2 2 0\nf a b e c\n",
      "v a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nv d =\np 1 1 0\nxf -a 3 -t 1 0 0\n"
      "f a b c c\nv d =\np 2 2 0\nxf\nv e =\np 2 2 0\nf a b e c\n",
      "v a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nv d =\np 1 1 0\nxf -a 3 -t 1 0 0\n"
      "f a b d c\nv d =\np 2 2 0\nxf\nv e =\np 2 2 0\nf a b d c\n",
      "v a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nv d =\np 1 1 0\nxf -a 3 -t 1 0 0\n"
      "f a b d c\nv d7 =\np 2 2 0\nxf\nv e =\np 2 2 0\nf a b e c\n",
      "v a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nv d =\np 1 1 0\nxf -a 1 -t 1 0 0\n"
      "f a b d c\nv d =\np 2 2 0\nxf\nv e =\np 2 2 0\nf a b e c\n",
  };
  // The tier does not follow such bodies: a file with an array is analysed in full (and where
  // an edit makes one, whatever the tier takes equals a full analysis).
  for (const std::string& after : afters) {
    EXPECT_FALSE(tier_and_full(path, before, after, after).taken) << after;
    tier_and_full(path, after, before, after + " (and back)");
  }
}

TEST(WordEdit, RefusesWhatItCannotFollow) {
  const std::string path = scratch_path("refuse.mgf");
  struct Case {
    const char* name;
    const char* before;
    const char* after;
  };
  const Case cases[] = {
      {"a select", "v a =\np 0 0 0\nv b =\np 1 0 0\nv a\n",
       "v a =\np 0 0 0\nv b =\np 1 0 0\nv b\n"},
      {"a template", "v a =\np 0 0 0\nv b = a\n", "v a =\np 0 0 0\nv b = b\n"},
      {"a colour", "c red =\ncxy .3 .3\n", "c red =\ncxy .3 .4\n"},
      {"a syntax error", "v a =\np 0 0 0\n", "v a =\np 0 0 0x\n"},
      // (Found by review.) A definition renamed while another name's undefined finding suggests
      // it ("did you mean"), and names that are also colours or materials.
      {"a rename that a did-you-mean names",
       "v a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nf A b c\n",
       "v x =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nf A b c\n"},
      {"a vertex that is also a colour",
       "c b =\ncxy .3 .3\nv a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nf a b c\n",
       "c b =\ncxy .3 .3\nv a =\np 0 0 0\nv x =\np 1 0 0\nv c =\np 0 1 0\nf a b c\n"},
      {"a use that is also an undefined colour",
       "v red =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nf red b c\nc red\n",
       "v red =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nf x b c\nc red\n"},
      {"a transform line that continues",
       "xf -t 1 0 \\\n 0\nv a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 0 1 0\nf a b c\nxf\n",
       "xf -t 1 0 \\\n 0\nv a =\np 0 0 0\nv b =\np 1 0 0\nv c =\np 2 0 0\nf a b c\nxf\n"},
      {"an object renamed in a file with an open block", "o a\nv x =\np 0 0 0\n",
       "o b\nv x =\np 0 0 0\n"},
      {"an include", "i other.mgf\nv a =\np 0 0 0\n", "i other.mgf\nv a =\np 0 0 1\n"},
      // (Found by review.) A surface the syntax layer rejects still mentions its names, so that
      // a definition renamed to one of them is not unused, nor one renamed away from it.
      {"a rename to a name a rejected face mentions", "v v29 =\n  p 0 0 0\nf v4 vx 1\n",
       "v vx =\n  p 0 0 0\nf v4 vx 1\n"},
      {"a rename away from a name a rejected face mentions", "v vx =\n  p 0 0 0\nf v4 vx 1\n",
       "v v29 =\n  p 0 0 0\nf v4 vx 1\n"},
      {"a rename to a name a rejected sphere mentions",
       "v v4 =\n  p 0 0 0\nv v29 =\n  p 1 0 0\nsph vx x\n",
       "v v4 =\n  p 0 0 0\nv vx =\n  p 1 0 0\nsph vx x\n"},
      {"a use renamed away from a name a rejected face also mentions",
       "v a =\np 0 0 0\nf a b 1\nsph a 1\n", "v a =\np 0 0 0\nf a b 1\nsph c 1\n"},
      {"an undefined name with a case variant",
       "v A =\np 0 0 0\nv b =\np 0 0 1\nv c =\np 1 0 0\nf A b c\n",
       "v A =\np 0 0 0\nv b =\np 0 0 1\nv c =\np 1 0 0\nf a b c\n"},
  };
  for (const Case& c : cases) {
    auto before = std::make_shared<std::string>(c.before);
    AnalysisInput in = input_for(path, *before, 1);
    in.shared_text = before;
    std::shared_ptr<const Snapshot> base = analysis::analyze(in, {}).snapshot;
    auto after = std::make_shared<std::string>(c.after);
    AnalysisInput next = input_for(path, *after, 2, change_between(*before, *after));
    next.shared_text = after;
    EXPECT_FALSE(analysis::reanalyze_words(base, next)) << c.name;
  }
}

}  // namespace
}  // namespace mgf::lsp::test

namespace mgf::lsp::test {
namespace {

// The server's own analysis of a large document has a second core fault the model's arrays in
// ahead of the fold (lint::LintOptions::warm_pages, on for the server only), where the machine
// can; its findings are the engine's either way (tests/model/page_warmer_test.cpp).
TEST(Analysis, ALargeDocumentIsWarmedWhereTheMachineCan) {
  std::string text;
  for (int i = 0; text.size() < (9u << 20); ++i)
    text += fmt::format("v v{} =\n\tp {} {} 0\n", i, i % 101, i % 103);
  auto shared = std::make_shared<std::string>(text);
  const std::string path = scratch_path("warmed.mgf");
  AnalysisInput in = input_for(path, *shared, 1);
  in.shared_text = shared;
  std::uint64_t warmed = 0;
  // Three tries: the thread must be scheduled during a fold of ~0.1 s.
  for (int attempt = 0; attempt < 3 && warmed == 0; ++attempt) {
    const AnalysisResult r = analysis::analyze(in, {});
    ASSERT_TRUE(r.snapshot && r.snapshot->model);
    warmed = r.snapshot->model->warmed_bytes;
  }
  if (model::PageWarmer::supported())
    EXPECT_GT(warmed, 0u);
  else
    EXPECT_EQ(warmed, 0u);
}

}  // namespace
}  // namespace mgf::lsp::test
