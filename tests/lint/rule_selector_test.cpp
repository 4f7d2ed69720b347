// Rule selectors: one syntax for configuration, command line and suppressions.
#include "lint/rule_selector.hpp"

#include <gtest/gtest.h>

namespace mgf::lint {
namespace {

TEST(RuleSelector, TheCatalogFitsTheRuleSet) {
  EXPECT_LE(rule_catalog().size(), kMaxRules);
}

TEST(RuleSelector, CodesAndNamesNameOneRule) {
  for (const char* word : {"MGF101", "mgf101", "unknown-entity"}) {
    const auto s = parse_selector(word);
    ASSERT_TRUE(s) << word;
    EXPECT_EQ(s->text, "MGF101");
    EXPECT_EQ(s->rules.count(), 1u);
    EXPECT_TRUE(s->rules.test(rule_index(RuleId::UnknownEntity)));
  }
  EXPECT_FALSE(parse_selector("Unknown-Entity"));  // names are exact
}

TEST(RuleSelector, FamiliesPrefixesAndAll) {
  const auto style = parse_selector("Style");
  ASSERT_TRUE(style);
  EXPECT_EQ(style->text, "style");
  for (const RuleInfo& r : rule_catalog())
    EXPECT_EQ(style->rules.test(rule_index(r.id)), r.family == RuleFamily::Style) << r.code;
  const auto mgf5 = parse_selector("mgf5");
  ASSERT_TRUE(mgf5);
  EXPECT_EQ(mgf5->text, "MGF5");
  EXPECT_TRUE(mgf5->rules.test(rule_index(RuleId::CrLineEnd)));
  EXPECT_FALSE(mgf5->rules.test(rule_index(RuleId::UnknownEntity)));
  const auto mgf11 = parse_selector("MGF11");  // MGF110 to MGF118
  ASSERT_TRUE(mgf11);
  EXPECT_EQ(mgf11->rules.count(), 9u);
  EXPECT_EQ(parse_selector("all")->rules, all_rules());
  EXPECT_EQ(all_rules().count(), rule_catalog().size());
}

TEST(RuleSelector, RejectsWhatNamesNoRule) {
  for (const char* word : {"", "MGF", "MGF9", "MGF99", "MGF999", "MGF1011", "syntaxes", "1", "*"})
    EXPECT_FALSE(parse_selector(word)) << word;
}

TEST(RuleSelector, SuggestsTheClosestRule) {
  EXPECT_EQ(unknown_selector_message("unknown-entitiy"),
            "unknown rule 'unknown-entitiy'; did you mean 'unknown-entity'?");
  EXPECT_EQ(unknown_selector_message("MGF1O1"), "unknown rule 'MGF1O1'; did you mean 'MGF101'?");
  EXPECT_EQ(unknown_selector_message("portabilty"),
            "unknown rule 'portabilty'; did you mean 'portability'?");
  EXPECT_EQ(unknown_selector_message("xyzzy-plugh-frobnicate"),
            "unknown rule 'xyzzy-plugh-frobnicate' (see mgflint --list-rules)");
}

}  // namespace
}  // namespace mgf::lint
