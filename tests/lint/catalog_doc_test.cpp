// lint/RULES.md is generated from the catalog; this keeps the committed file in sync.
// Regenerate with: build/release/lint/mgflint --list-rules=markdown > lint/RULES.md
#include "lint/catalog_doc.hpp"

#include <gtest/gtest.h>

#include "tests/support/diagnostics_matchers.hpp"

namespace mgf::lint {
namespace {

TEST(CatalogDoc, RulesMarkdownIsUpToDate) {
  const std::string committed = test::read_file(std::string(MGF_SOURCE_DIR) + "/lint/RULES.md");
  EXPECT_EQ(committed, catalog_markdown())
      << "lint/RULES.md is stale: run `mgflint --list-rules=markdown > lint/RULES.md`";
}

// The README's rule tables are written by hand (they say more than the one-line summaries); this
// keeps them complete: every rule appears as `| CODE | name | severity |`.
TEST(CatalogDoc, ReadmeListsEveryRule) {
  const std::string readme = test::read_file(std::string(MGF_SOURCE_DIR) + "/README.md");
  for (const RuleInfo& r : rule_catalog()) {
    const std::string row = std::string("| ") + std::string(r.code) + " | " + std::string(r.name) +
                            " | " + std::string(severity_name(r.default_severity)) + " |";
    EXPECT_NE(readme.find(row), std::string::npos) << "README.md has no row " << row;
  }
}

TEST(CatalogDoc, TableHasOneLinePerRule) {
  const std::string t = catalog_table();
  EXPECT_EQ(static_cast<std::size_t>(std::count(t.begin(), t.end(), '\n')),
            rule_catalog().size() + 1);
  for (const RuleInfo& r : rule_catalog()) EXPECT_NE(t.find(r.code), std::string::npos);
  // The columns line up: every line's severity starts where the header's DEFAULT does.
  const std::size_t column = t.find("DEFAULT");
  for (const RuleInfo& r : rule_catalog()) {
    const std::size_t line = t.find(std::string(r.code) + " ");
    ASSERT_NE(line, std::string::npos);
    EXPECT_EQ(t.compare(line + column, severity_name(r.default_severity).size(),
                        severity_name(r.default_severity)),
              0)
        << r.code;
  }
}

TEST(CatalogDoc, ExplainShowsExamplesAndReference) {
  const std::string e = explain_rule(rule_info(RuleId::CommentNeedsSpace));
  EXPECT_TRUE(e.starts_with("MGF114 comment-needs-space: "));
  EXPECT_NE(e.find("    #reception area"), std::string::npos);
  EXPECT_NE(e.find("    # reception area"), std::string::npos);
  EXPECT_NE(e.find("Fixable automatically"), std::string::npos);
  EXPECT_NE(e.find("Radiance's parser: MG_EUNK"), std::string::npos);
}

}  // namespace
}  // namespace mgf::lint
