// .mgflint.json: parsing (with comments), errors at their exact place, layering, discovery.
#include "lint/config.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/lint/lint_fixture.hpp"

namespace mgf::lint {
namespace {

std::string error_of(const std::string& json) {
  const ConfigResult r = parse_config(json, "cfg/.mgflint.json");
  EXPECT_FALSE(r.config) << json;
  return r.error.to_string();
}

TEST(Config, EmptyObjectIsTheDefaults) {
  const Config c = test::config_from("{}");
  const FileSettings s = settings_for(c, "/project/a.mgf", {});
  EXPECT_EQ(s.rules.enabled, all_rules());
  EXPECT_EQ(s.rules.level(RuleId::UnknownEntity), Severity::Warning);
  EXPECT_TRUE(s.preload.empty());
  EXPECT_EQ(s.line_ends, LineEnds::Any);
  EXPECT_EQ(c.directory, "/project");
}

TEST(Config, CommentsAreAllowed) {
  const Config c = test::config_from(R"({
    // line comment
    "ignore": ["MGF504"], /* block
    comment */ "line-ends": "lf"
  })");
  const FileSettings s = settings_for(c, "/project/a.mgf", {});
  EXPECT_FALSE(s.rules.on(RuleId::NonAscii));
  EXPECT_EQ(s.line_ends, LineEnds::Lf);
}

TEST(Config, ErrorsNameTheExactPlace) {
  struct Case {
    const char* json;
    const char* error;
  };
  const Case cases[] = {
      {"{\n  \"rules\": {\"MGF603\": \"of\"}\n}",
       "cfg/.mgflint.json:2:23: the severity of \"MGF603\" must be \"off\", \"hint\", \"info\", "
       "\"warning\" or \"error\", not \"of\""},
      {"{\n  \"rules\": {\"MGF603\": \"off\",}\n}",
       "cfg/.mgflint.json:2:29: syntax error while parsing object key - unexpected '}'; expected "
       "string literal"},
      {"{\n  \"rulez\": {}\n}",
       "cfg/.mgflint.json:2:3: unknown key \"rulez\" (expected one of \"$schema\", \"select\", "
       "\"extend-select\", \"ignore\", \"rules\", \"preload\", \"include-path\", \"line-ends\", "
       "\"files\", \"exclude\", \"overrides\")"},
      {"{ \"ignore\": [\"MGF101\", \"unkown-entity\"] }",
       "cfg/.mgflint.json:1:24: unknown rule 'unkown-entity'; did you mean 'unknown-entity'?"},
      {"{ \"select\": \"MGF101\" }",
       "cfg/.mgflint.json:1:13: \"select\" must be an array of rule codes, names or families, not "
       "a string"},
      {"{ \"preload\": [\"a.mgf\", 3] }",
       "cfg/.mgflint.json:1:24: \"preload\" must contain only strings, not a number"},
      {"{ \"rules\": {\"MGF101\": true} }",
       "cfg/.mgflint.json:1:23: the severity of \"MGF101\" must be \"off\", \"hint\", \"info\", "
       "\"warning\" or \"error\", not a boolean"},
      {"{ \"rules\": {\"MGF1x\": \"off\"} }",
       "cfg/.mgflint.json:1:13: unknown rule 'MGF1x'; did you mean 'MGF101'?"},
      {"{ \"line-ends\": \"mac\" }",
       "cfg/.mgflint.json:1:16: \"line-ends\" must be \"lf\", \"crlf\" or \"any\""},
      {"[]", "cfg/.mgflint.json:1:1: the configuration must be a JSON object, not an array"},
      {"{\"$schema\": 5}", "cfg/.mgflint.json:1:13: \"$schema\" must be a string, not a number"},
      {"{\n  \"overrides\": [\n    {\"rules\": {}}\n  ]\n}",
       "cfg/.mgflint.json:3:5: an override needs a non-empty \"files\" list of path patterns"},
      {"{ \"overrides\": [ {\"files\": [\"*.inc\"], \"exclude\": []} ] }",
       "cfg/.mgflint.json:1:39: unknown key \"exclude\" (expected one of \"files\", \"select\", "
       "\"extend-select\", \"ignore\", \"rules\", \"preload\", \"include-path\", \"line-ends\")"},
      {"{ \"files\": [\"\"] }", "cfg/.mgflint.json:1:13: empty pattern in \"files\""},
      {"{\n  \"ignore\": [\"MGF101\"]\n",
       "cfg/.mgflint.json:3:1: syntax error while parsing object - "
       "unexpected end of input; expected '}'"},
      {"{ \"a\\\"b\": 1 }",
       "cfg/.mgflint.json:1:3: unknown key \"a\"b\" (expected one of \"$schema\", \"select\", "
       "\"extend-select\", \"ignore\", \"rules\", \"preload\", \"include-path\", \"line-ends\", "
       "\"files\", \"exclude\", \"overrides\")"},
      {"",
       "cfg/.mgflint.json:1:1: syntax error while parsing value - unexpected end of input; "
       "expected '[', '{', or a literal"},
      {"{ \"select\": [\"MGF101\"],\n  \"select\": [\"all\"] }",
       "cfg/.mgflint.json:2:3: duplicate key \"select\" (it is set earlier in the same object)"},
      {"{ \"rules\": { \"MGF101\": \"off\", \"MGF101\": \"error\" } }",
       "cfg/.mgflint.json:1:31: duplicate key \"MGF101\" (it is set earlier in the same object)"},
      {"{ \"rules\": { \"MGF201\": \"off\", \"undefined-vertex\": \"error\" } }",
       "cfg/.mgflint.json:1:31: \"undefined-vertex\" names the same rule as \"MGF201\", which is "
       "set earlier in the same object"},
      {"{ \"rules\": { \"syntax\": \"off\", \"mgf1\": \"error\" } }",
       "cfg/.mgflint.json:1:31: \"mgf1\" names the same rules as \"syntax\", which is set earlier "
       "in the same object"},
  };
  for (const Case& c : cases) EXPECT_EQ(error_of(c.json), c.error) << c.json;
}

TEST(Config, UnreadableFileIsAnError) {
  const ConfigResult r = load_config("/nonexistent/.mgflint.json");
  ASSERT_FALSE(r.config);
  EXPECT_EQ(r.error.to_string(),
            "/nonexistent/.mgflint.json: cannot open: No such file or directory");
}

TEST(Config, LayersApplySelectThenExtendThenIgnoreThenRules) {
  const Config c = test::config_from(R"({
    "select": ["syntax"],
    "extend-select": ["MGF205"],
    "ignore": ["MGF104"],
    "rules": {"MGF101": "error", "MGF102": "off", "MGF501": "info"}
  })");
  const RuleTable t = settings_for(c, "/project/a.mgf", {}).rules;
  EXPECT_TRUE(t.on(RuleId::UnknownEntity));
  EXPECT_EQ(t.level(RuleId::UnknownEntity), Severity::Error);
  EXPECT_FALSE(t.on(RuleId::WrongArgumentCount));  // off
  EXPECT_FALSE(t.on(RuleId::IllegalName));         // ignored
  EXPECT_TRUE(t.on(RuleId::UnusedDefinition));     // extended
  EXPECT_FALSE(t.on(RuleId::UndefinedVertex));     // not selected
  EXPECT_TRUE(t.on(RuleId::CrLineEnd));            // a severity enables the rule
  EXPECT_EQ(t.level(RuleId::CrLineEnd), Severity::Info);
}

TEST(Config, ARuleAfterItsFamilyInRulesSinglesItOut) {
  // Not two spellings of one key: the narrower, later setting wins for its rule alone.
  const RuleTable t = settings_for(test::config_from(R"({
    "rules": {"reference": "off", "undefined-vertex": "warning"}
  })"),
                                   "/project/a.mgf", {})
                          .rules;
  EXPECT_FALSE(t.on(RuleId::UndefinedColor));
  EXPECT_TRUE(t.on(RuleId::UndefinedVertex));
  EXPECT_EQ(t.level(RuleId::UndefinedVertex), Severity::Warning);
  // Also a block that holds that one rule alone (MGF41 holds MGF410 only, for now).
  const RuleTable block = settings_for(test::config_from(R"({
    "rules": {"MGF41": "off", "MGF410": "error"}
  })"),
                                       "/project/a.mgf", {})
                              .rules;
  EXPECT_EQ(block.level(RuleId::LuminaireMultiplier), Severity::Error);
}

TEST(Config, OverridesMatchPathsRelativeToTheConfigurationAndTheCommandLineComesLast) {
  const Config c = test::config_from(R"({
    "ignore": ["MGF205"],
    "preload": ["lib/materials.mgf"],
    "overrides": [
      {"files": ["lib/**"], "rules": {"MGF205": "warning"}, "preload": []},
      {"files": ["*.inc"], "select": ["MGF1"], "include-path": ["inc"]}
    ]
  })");
  const FileSettings top = settings_for(c, "/project/scene.mgf", {});
  EXPECT_FALSE(top.rules.on(RuleId::UnusedDefinition));
  EXPECT_EQ(top.preload, (std::vector<std::string>{"/project/lib/materials.mgf"}));
  const FileSettings lib = settings_for(c, "/project/lib/deep/x.mgf", {});
  EXPECT_TRUE(lib.rules.on(RuleId::UnusedDefinition));
  EXPECT_TRUE(lib.preload.empty());
  const FileSettings inc = settings_for(c, "/project/lib/x.inc", {});  // both overrides
  EXPECT_FALSE(inc.rules.on(RuleId::UnusedDefinition));                // the later select wins
  EXPECT_TRUE(inc.rules.on(RuleId::UnknownEntity));
  EXPECT_EQ(inc.include_path, (std::vector<std::string>{"/project/inc"}));
  const FileSettings outside = settings_for(c, "/elsewhere/lib/x.mgf", {});
  EXPECT_FALSE(outside.rules.on(RuleId::UnusedDefinition));

  CommandLineSettings cli;
  cli.rules.rules.emplace_back(*parse_selector("MGF205"), Severity::Error);
  cli.paths.preload = std::vector<std::string>{"mine.mgf"};
  const FileSettings overridden = settings_for(c, "/project/scene.mgf", cli);
  EXPECT_TRUE(overridden.rules.on(RuleId::UnusedDefinition));
  EXPECT_EQ(overridden.rules.level(RuleId::UnusedDefinition), Severity::Error);
  EXPECT_EQ(overridden.preload, (std::vector<std::string>{"mine.mgf"}));
}

TEST(Config, RelativePathsAreResolvedAgainstTheConfigurationDirectory) {
  const Config c = test::config_from(R"({"preload": ["a.mgf", "/abs/b.mgf", "../c.mgf"],
                                        "include-path": ["lib/./x"]})",
                                     "/project/sub/.mgflint.json");
  const FileSettings s = settings_for(c, "/project/sub/s.mgf", {});
  EXPECT_EQ(s.preload,
            (std::vector<std::string>{"/project/sub/a.mgf", "/abs/b.mgf", "/project/c.mgf"}));
  EXPECT_EQ(s.include_path, (std::vector<std::string>{"/project/sub/lib/x"}));
}

TEST(Config, FoundByWalkingUp) {
  namespace fs = std::filesystem;
  const fs::path root =
      fs::temp_directory_path() / ("mgflint-config-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root / "a" / "b" / "c");
  std::ofstream(root / "a" / ".mgflint.json") << "{}";
  EXPECT_EQ(find_config((root / "a" / "b" / "c").string()),
            (root / "a" / ".mgflint.json").string());
  EXPECT_EQ(find_config((root / "a").string()), (root / "a" / ".mgflint.json").string());
  std::ofstream(root / "a" / "b" / ".mgflint.json") << "{}";
  EXPECT_EQ(find_config((root / "a" / "b" / "c").string()),
            (root / "a" / "b" / ".mgflint.json").string());  // the nearest wins
  // A dangling symbolic link of that name is the nearest configuration too (it is an error to
  // load), not a reason to take the one further up (found by review).
  fs::create_symlink("../nowhere.json", root / "a" / "b" / "c" / ".mgflint.json");
  EXPECT_EQ(find_config((root / "a" / "b" / "c").string()),
            (root / "a" / "b" / "c" / ".mgflint.json").string());
  fs::remove_all(root);
}

}  // namespace
}  // namespace mgf::lint
