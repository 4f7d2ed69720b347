// The rule catalog: codes are unique, well formed, grouped by family, and documented.
#include "grammar/rules.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace mgf {
namespace {

TEST(RuleCatalog, CodesAndNamesAreUniqueAndWellFormed) {
  std::set<std::string_view> codes, names;
  for (const RuleInfo& r : rule_catalog()) {
    EXPECT_TRUE(codes.insert(r.code).second) << r.code;
    EXPECT_TRUE(names.insert(r.name).second) << r.name;
    ASSERT_EQ(r.code.size(), 6u) << r.code;
    EXPECT_TRUE(r.code.starts_with("MGF")) << r.code;
    for (char c : r.name)
      EXPECT_TRUE((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-') << r.name;
    EXPECT_EQ(&rule_info(r.id), &r);
  }
}

TEST(RuleCatalog, HundredsGiveTheFamily) {
  for (const RuleInfo& r : rule_catalog()) {
    const int hundreds = r.code[3] - '0';
    EXPECT_EQ(hundreds, static_cast<int>(r.family) + 1) << r.code;
  }
}

TEST(RuleCatalog, EveryRuleIsDocumented) {
  for (const RuleInfo& r : rule_catalog()) {
    EXPECT_FALSE(r.summary.empty()) << r.code;
    EXPECT_NE(r.summary.back(), '.') << r.code;
    EXPECT_GT(r.explanation.size(), 100u) << r.code;
    EXPECT_FALSE(r.bad.empty()) << r.code;
    EXPECT_FALSE(r.good.empty()) << r.code;
    EXPECT_NE(r.bad, r.good) << r.code;
  }
}

TEST(RuleCatalog, LookupByCodeOrName) {
  EXPECT_EQ(find_rule("MGF101"), RuleId::UnknownEntity);
  EXPECT_EQ(find_rule("mgf101"), RuleId::UnknownEntity);
  EXPECT_EQ(find_rule("unknown-entity"), RuleId::UnknownEntity);
  EXPECT_EQ(find_rule("crlf-continuation"), RuleId::CrlfContinuation);
  EXPECT_FALSE(find_rule("MGF999"));
  EXPECT_FALSE(find_rule(""));
}

}  // namespace
}  // namespace mgf
