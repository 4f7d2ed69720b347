// The context model on the real-world corpus: every error it reports is a real problem (the test
// says which and why), the known bugs of MANIFEST.md are found, the fragments that need another
// file loaded first are clean with the load order their READMEs give, and replaying include
// summaries changes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "grammar/model/model.hpp"
#include "lint/disk_file_source.hpp"
#include "tests/support/diagnostics_matchers.hpp"
#include "tests/support/reference_oracle.hpp"
#include "tests/support/scene.hpp"

namespace mgf {
namespace {

namespace fs = std::filesystem;
const fs::path kCorpus = MGF_CORPUS_DIR;

class CorpusModel : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kCorpus / "MANIFEST.json")) GTEST_SKIP() << "corpus not found at " << kCorpus;
  }

  model::Model analyze(const std::string& relative, std::vector<std::string> preload = {},
                       bool memoize = true, model::Options o = {}) {
    const std::string path = (kCorpus / relative).string();
    std::string error;
    const model::LoadedFile* main = disk_.load(path, error);
    EXPECT_NE(main, nullptr) << path << ": " << error;
    for (const std::string& p : preload) o.preload.push_back((kCorpus / p).string());
    o.memoize_includes = memoize;
    o.main_key = main->key;
    return model::analyze(path, main->text, disk_, o);
  }

  static nlohmann::json manifest() {
    return nlohmann::json::parse(test::read_file((kCorpus / "MANIFEST.json").string()));
  }

  lint::DiskFileSource disk_;
};

bool has(const model::Model& m, model::FileId f, RuleId rule, std::uint32_t line,
         std::string_view text = {}) {
  for (const Diagnostic& d : m.diagnostics[f])
    if (d.rule == rule && d.range.start.line + 1 == line &&
        d.message.find(text) != std::string::npos)
      return true;
  return false;
}

TEST_F(CorpusModel, FindsTheKnownBugs) {
  // MANIFEST.md §5: `m gold`, where only a colour gold exists.
  const model::Model caustic = analyze("akaliutau__phy-engine/scenes/caustic.mgf");
  EXPECT_TRUE(has(caustic, caustic.main_file, RuleId::UndefinedMaterial, 170,
                  "`gold` is not defined (a colour of that name exists"));
  // Materials that reflect more light than they receive.
  const model::Model blokken = analyze("OscarChavarro__rpkCpp/etc/hospital/blokken2.mgf");
  EXPECT_TRUE(has(blokken, 0, RuleId::ReflectanceExceedsOne, 49, "1.3"));
  const model::Model cube = analyze("OscarChavarro__rpkCpp/etc/cube.mgf");
  EXPECT_TRUE(has(cube, 0, RuleId::ReflectanceExceedsOne, 247, "1.1"));
  // realobj.mgf defines PineNeedles (and two more) twice: the first definitions are dead.
  const model::Model realobj = analyze("OscarChavarro__rpkCpp/etc/Materials/realobj.mgf");
  EXPECT_TRUE(has(realobj, 0, RuleId::RedefinedBeforeUse, 732, "`PineNeedles`"));
  // Context-dependent fragments, analysed alone (MANIFEST.md §5).
  EXPECT_TRUE(has(analyze("OscarChavarro__rpkCpp/etc/hospital/liftdeur.mgf"), 0,
                  RuleId::UndefinedMaterial, 3, "`rood`"));
  EXPECT_TRUE(has(analyze("OscarChavarro__rpkCpp/etc/hospital/chair.mgf"), 0,
                  RuleId::UndefinedColor, 4, "`Asphalt`"));
  // illums.mgf's CIE daylight basis functions S1 and S2 have negative values: legal, but only
  // in mixtures (MANIFEST.md §16; line 132 of the CR LF copy, 125 here).
  EXPECT_TRUE(has(analyze("OscarChavarro__rpkCpp/etc/Materials/illums.mgf"), 0,
                  RuleId::NegativeSpectrum, 125));
  // blokken2.mgf's degenerate chromaticities (MANIFEST.md §4).
  EXPECT_TRUE(has(blokken, 0, RuleId::DegenerateChromaticity, 4, "y = 0"));
  EXPECT_TRUE(has(blokken, 0, RuleId::DegenerateChromaticity, 19));
}

// The load orders the READMEs give (MANIFEST.md §5): with them, nothing is undefined.
TEST_F(CorpusModel, FragmentsAreCleanWithTheirLoadOrder) {
  struct Order {
    std::string preload;
    std::vector<std::string> files;
  };
  const std::string rb = "RichardBruce__data/mgf_scenes/";
  const std::string hospital = "OscarChavarro__rpkCpp/etc/hospital/";
  const Order orders[] = {
      {rb + "nrcoff/material.mgf",
       {"room", "furn", "design1", "design2", "design3", "design4", "design5", "design6", "design7",
        "design8", "design9"}},
      {rb + "cruiser/materials.mgf", {"shipfull", "shipemer", "shipbatl"}},
      {rb + "model/materials.mgf", {"basic", "df", "dif", "if", "dl", "dl0", "f0", "ww", "ww0"}},
  };
  for (const Order& o : orders) {
    const std::string dir = fs::path(o.preload).parent_path().string() + "/";
    for (const std::string& f : o.files) {
      const model::Model m = analyze(dir + f + ".mgf", {o.preload});
      for (model::FileId id = 0; id < m.files.size(); ++id)
        for (const Diagnostic& d : m.diagnostics[id]) {
          if (m.files[id].preloaded) continue;
          EXPECT_FALSE(d.rule == RuleId::UndefinedVertex || d.rule == RuleId::UndefinedColor ||
                       d.rule == RuleId::UndefinedMaterial)
              << f << ": " << m.files[id].path << ": " << d.message;
          EXPECT_NE(d.severity, Severity::Error)
              << f << ": " << m.files[id].path << ": " << d.message;
        }
    }
  }
  // The hospital's furniture fragments, with the material libraries hosp.mgf loads first.
  const std::vector<std::string> libraries = {"OscarChavarro__rpkCpp/etc/Materials/dupont.mgf",
                                              "OscarChavarro__rpkCpp/etc/Materials/realobj.mgf",
                                              "OscarChavarro__rpkCpp/etc/Materials/custommats.mgf"};
  for (const char* f : {"chair.mgf", "shade.mgf", "stoeltje.mgf"}) {
    const model::Model m = analyze(hospital + f, libraries);
    EXPECT_EQ(m.error_count(m.main_file), 0u) << f;
  }
}

// Every error the model reports on the corpus, file by file, is a real problem. Allowed:
//  - undefined names in files the manifest itself finds undefined names in (fragments meant to be
//    loaded after a library, checked above with their load order);
//  - include-has-errors at includes of files that have errors;
//  - the two materials that reflect more than they receive.
TEST_F(CorpusModel, EveryErrorIsExplained) {
  std::set<std::string> fragments;
  for (const auto& e : manifest())
    if (e["kind"] == "mgf" && e["undefined_refs_standalone"]["n_undef"].get<int>() > 0)
      fragments.insert(e["corpus_path"].get<std::string>());
  const std::set<std::pair<std::string, int>> energy = {
      {"OscarChavarro__rpkCpp/etc/hospital/blokken2.mgf", 49},
      {"OscarChavarro__rpkCpp/etc/cube.mgf", 247},
      {"akaliutau__phy-engine/scenes/cube.mgf", 247}};
  std::size_t files = 0;
  for (const auto& e : manifest()) {
    if (e["kind"] != "mgf") continue;
    ++files;
    const std::string rel = e["corpus_path"];
    const model::Model m = analyze(rel);
    for (model::FileId f = 0; f < m.files.size(); ++f) {
      const std::string frel =
          fs::relative(fs::path(m.files[f].path).lexically_normal(), kCorpus).generic_string();
      for (const Diagnostic& d : m.diagnostics[f]) {
        if (d.severity != Severity::Error) continue;
        const bool undefined = d.rule == RuleId::UndefinedVertex ||
                               d.rule == RuleId::UndefinedColor ||
                               d.rule == RuleId::UndefinedMaterial;
        if (undefined && (fragments.count(frel) || fragments.count(rel))) continue;
        if (d.rule == RuleId::IncludeHasErrors) continue;
        if (d.rule == RuleId::ReflectanceExceedsOne &&
            energy.count({frel, static_cast<int>(d.range.start.line + 1)}))
          continue;
        ADD_FAILURE() << rel << ": " << frel << ":" << d.range.start.line + 1 << ": ["
                      << rule_info(d.rule).code << "] " << d.message;
      }
    }
  }
  EXPECT_EQ(files, 192u);
}

// The undefined names the manifest found by its own scan (it lists up to six per file) are
// among those the model reports, in the file or in what it includes.
TEST_F(CorpusModel, UndefinedNamesIncludeTheManifests) {
  static const std::map<std::string, std::string> kKind = {
      {"v", "vertex"}, {"c", "colour"}, {"m", "material"}};
  for (const auto& e : manifest()) {
    if (e["kind"] != "mgf") continue;
    const model::Model m = analyze(e["corpus_path"]);
    std::set<std::string> reported;
    for (const auto& list : m.diagnostics)
      for (const Diagnostic& d : list) reported.insert(d.message);
    for (const auto& n : e["undefined_refs_standalone"]["names"]) {
      const std::string s = n;
      const std::string expect = kKind.at(s.substr(0, 1)) + " `" + s.substr(2) + "` is not defined";
      EXPECT_TRUE(std::any_of(reported.begin(), reported.end(),
                              [&](const std::string& msg) { return msg.starts_with(expect); }))
          << e["corpus_path"] << ": " << expect;
    }
  }
}

// Eager evaluation (every colour, every world transform, the full analysis of every face) and
// the default on-demand evaluation give the same diagnostics, message for message.
TEST_F(CorpusModel, EagerAndDeferredEvaluationAgree) {
  auto all = [](const model::Model& m) {
    std::vector<std::string> out;
    for (model::FileId f = 0; f < m.files.size(); ++f)
      for (const Diagnostic& d : m.diagnostics[f])
        out.push_back(m.files[f].path + ":" + std::to_string(d.range.start.offset) + ":" +
                      std::string(rule_info(d.rule).code) + ":" + d.message);
    return out;
  };
  std::size_t compared = 0;
  for (const auto& e : manifest()) {
    if (e["kind"] != "mgf") continue;
    const std::string rel = e["corpus_path"];
    model::Options eager;
    eager.eager_numerics = true;
    const model::Model a = analyze(rel), b = analyze(rel, {}, true, eager);
    EXPECT_EQ(all(a), all(b)) << rel;
    compared += all(a).size();
  }
  EXPECT_GT(compared, 1000u);
}

TEST_F(CorpusModel, ReplayingIncludesChangesNothing) {
  std::size_t replayed = 0;
  for (const auto& e : manifest()) {
    if (e["kind"] != "mgf") continue;
    const std::string rel = e["corpus_path"];
    const model::Model a = analyze(rel, {}, true), b = analyze(rel, {}, false);
    replayed += a.stats.includes_replayed;
    const test::Findings fa = test::findings_of(a), fb = test::findings_of(b);
    if (fa != fb) {
      // Only the differences: these lists run to thousands of entries.
      std::multiset<std::string> only_a(fa.begin(), fa.end()), only_b(fb.begin(), fb.end());
      for (const std::string& x : fb)
        if (auto it = only_a.find(x); it != only_a.end()) only_a.erase(it);
      for (const std::string& x : fa)
        if (auto it = only_b.find(x); it != only_b.end()) only_b.erase(it);
      ADD_FAILURE() << rel << ": with replay only " << ::testing::PrintToString(only_a)
                    << "; reading again only " << ::testing::PrintToString(only_b)
                    << (only_a.empty() && only_b.empty() ? " (same findings, other order)" : "");
    }
    EXPECT_EQ(a.stats.logical_lines, b.stats.logical_lines) << rel;
    EXPECT_EQ(a.stats.surface_instances, b.stats.surface_instances) << rel;
    EXPECT_EQ(a.symbols.size(), b.symbols.size()) << rel;
  }
  EXPECT_GT(replayed, 100u) << "landscape.mgf alone replays its needles";
}

// The main file's geometry vertex uses, which the model does not record, are found from the text
// exactly as the fold records them when asked to (sampled in the large files).
TEST_F(CorpusModel, UnrecordedUsesAreFoundAsTheFoldRecordsThem) {
  std::size_t compared = 0, visible = 0;
  for (const auto& e : manifest()) {
    if (e["kind"] != "mgf") continue;
    const std::string rel = e["corpus_path"];
    model::Options recorded;
    recorded.record_main_geometry = true;
    const model::Model a = analyze(rel), b = analyze(rel, {}, true, recorded);
    compared += test::expect_unrecorded_uses_found(a, b, rel, 600, 12);
    // Names visible at sampled lines, against models stopped there; not where the stopped models
    // replay includes hundreds of thousands of times (land/landscape.mgf: 20 s each).
    if (a.rebindings.size() > 10000) continue;
    model::Options stop;
    stop.stop_file = (kCorpus / rel).string();
    visible += test::expect_visible_names_as_stopped(
        a,
        [&](std::uint32_t at) {
          stop.stop_offset = at;
          return analyze(rel, {}, true, stop);
        },
        rel, a.files[a.main_file].text.size() < (64u << 10) ? 6 : 1);
  }
  EXPECT_GT(compared, 10000u);
  EXPECT_GT(visible, 1000u);
}

}  // namespace
}  // namespace mgf
